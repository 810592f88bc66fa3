"""Python's plan against `multigoal plan` on the same inputs: the planner's own clock
(planning_time) and the path length, median of 21 alternating runs.

    cd build && PYTHONPATH=python /usr/bin/python3 ../benchmarks/python_vs_cli.py cli/multigoal
"""
import json
import statistics
import subprocess
import sys
import tempfile
import time

import multigoal as mg

exe = sys.argv[1] if len(sys.argv) > 1 else "cli/multigoal"
out = tempfile.mkdtemp()
for task, q, it in [("cubicle", 12, 1000), ("cubicle", 40, 3000), ("vine", 10, 3000)]:
    t = mg.Task(task)
    py, call, cli = [], [], []
    for _ in range(21):
        begin = time.perf_counter()
        r = mg.plan(t, q, goals="32", iterations=it, seed=1)
        call.append(time.perf_counter() - begin)
        py.append(r["planning_time"])
        subprocess.run([exe, "plan", "--task", task, "--query", str(q), "--goals", "32",
                        "--iterations", str(it), "--seed", "1", "--out", out],
                       check=True, capture_output=True)
        with open(f"{out}/summary.json") as f:
            summary = json.load(f)
        cli.append(summary["planning_time"])
    p, c = statistics.median(py), statistics.median(cli)
    print(f"{task} query {q}, {it} iterations: python {p * 1e3:.2f} ms "
          f"(the call {statistics.median(call) * 1e3:.1f} ms), cli {c * 1e3:.2f} ms, "
          f"python/cli {p / c:.3f}, lengths {r['path_length']:.4f} {summary['path_length']:.4f}")
