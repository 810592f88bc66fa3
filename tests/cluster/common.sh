# shellcheck shell=bash
# Shared by the cluster tests (slurm_test.sh, parallel_test.sh); sourced, not run. The sourcing
# script first sets test_name (its ctest name) and limit (its deadline in seconds).
: "${test_name:?set by the script that sources common.sh}" "${limit:?set by the script that sources common.sh}"
#
# The sweep both tests shard: small, deterministic (fixed seeds, an iteration budget), and with
# runs long enough (about 0.5 s each here) that a shard can be caught and cancelled between two
# of its runs. 2 queries x 1 planner x 2 N x 2 selections x 2 seeds = 16 runs, 4 checkpoints each.
SWEEP_TASK=cubicle
SWEEP_QUERY_LIST=3,12
SWEEP_PLANNERS='RRTConnect*+S'
SWEEP_GOALS=1,3
SWEEP_SELECT=closest,random
SWEEP_SEEDS=1-2
SWEEP_BUDGET='--iterations 20000'
SWEEP_RUNS=16
SWEEP_CHECKPOINTS=4
# The same sweep as multigoal compare options (the budget split into its two words).
read -r -a sweep_budget <<<"$SWEEP_BUDGET"
sweep_args=(--task "$SWEEP_TASK" --query-list "$SWEEP_QUERY_LIST" --planners "$SWEEP_PLANNERS"
            --goals "$SWEEP_GOALS" --select "$SWEEP_SELECT" --seeds "$SWEEP_SEEDS"
            "${sweep_budget[@]}")
# runs.csv's header: 19 columns, the 15th and 16th (time_to_first_solution, planning_time) measured in seconds,
# the last the task's content digest (every shard's the same).
RUNS_HEADER='task,query,planner,select,goals,goal_count,seed,budget,checkpoint,solved,path_length,execution_time,goal_rank,iterations,time_to_first_solution,planning_time,lower_bound,lower_bound_all,task_digest'

# How many shard processes run at once: one per core unless MULTIGOAL_CLUSTER_SLOTS says
# otherwise (set it to 1 to keep the tests to one busy core). Each shard runs one worker.
slots="${MULTIGOAL_CLUSTER_SLOTS:-$(nproc)}"
[[ "$slots" =~ ^[1-9][0-9]*$ ]] || { echo "MULTIGOAL_CLUSTER_SLOTS='$slots' is not a count" >&2; exit 2; }

say() { printf '%s: %s\n' "$test_name" "$*"; }
die() { printf '%s: FAIL: %s\n' "$test_name" "$*" >&2; exit 1; }
skip() { printf '%s: SKIP: %s\n' "$test_name" "$*"; exit 77; }  # ctest SKIP_RETURN_CODE

# remaining: seconds left of the script's $limit (its internal deadline, below ctest's TIMEOUT so
# that its cleanup always runs); heavy commands run under `timeout "$(remaining)"`.
remaining() {
  local r=$((limit - SECONDS))
  [ "$r" -gt 0 ] || die "out of time: over $limit s"
  echo "$r"
}

# now: seconds since the epoch, to the microsecond; elapsed T0: seconds since T0, two decimals.
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

# deterministic RUNS_CSV: its rows less the two measured-seconds columns, sorted (the header
# first, checked). Fails on a row without 19 fields, so the columns dropped are the right ones.
deterministic() {
  local file="$1"
  [ "$(head -n 1 "$file")" = "$RUNS_HEADER" ] || die "$file: unexpected header"
  awk -F, -v f="$file" '
    NF != 19 { printf "%s:%d: %d fields, not 19\n", f, NR, NF > "/dev/stderr"; exit 1 }
    NR > 1 {
      line = ""
      for (i = 1; i <= NF; i++) if (i != 15 && i != 16) line = line (line == "" ? "" : ",") $i
      print line
    }' "$file" | LC_ALL=C sort
}

# same_sweep REFERENCE_DIR MERGED_DIR WHAT: the merged sweep holds every run of the reference,
# bit for bit but for the measured seconds and the row order, and the same sweep.txt.
same_sweep() {
  local ref="$1" got="$2" what="$3" a b
  [ -f "$got/runs.csv" ] || die "$what: no $got/runs.csv"
  cmp -s "$ref/sweep.txt" "$got/sweep.txt" || die "$what: sweep.txt differs from the reference"
  a="$(deterministic "$ref/runs.csv")" || die "$what: bad reference runs.csv"
  b="$(deterministic "$got/runs.csv")" || die "$what: bad merged runs.csv"
  local rows; rows="$(printf '%s\n' "$b" | grep -c .)"
  [ "$rows" -eq $((SWEEP_RUNS * SWEEP_CHECKPOINTS)) ] ||
    die "$what: $rows rows, expected $((SWEEP_RUNS * SWEEP_CHECKPOINTS)) ($SWEEP_RUNS runs x $SWEEP_CHECKPOINTS checkpoints)"
  if [ "$a" != "$b" ]; then
    diff <(printf '%s\n' "$a") <(printf '%s\n' "$b") | head -n 20 >&2
    die "$what: merged runs differ from the one-process sweep"
  fi
  say "$what: merged runs.csv = the one-process sweep ($rows rows; all columns but time_to_first_solution and planning_time, rows sorted)"
}

# whole_runs RUNS_CSV: how many whole runs the file holds (0 when it does not exist yet).
whole_runs() {
  local lines=0
  [ -f "$1" ] && lines="$(wc -l <"$1")"
  [ "$lines" -gt 0 ] && lines=$((lines - 1))
  echo $((lines / SWEEP_CHECKPOINTS))
}

# reference_sweep MULTIGOAL DIR: the sweep in one multigoal process (not sharded), timed.
reference_sweep() {
  local t0; t0="$(now)"
  timeout "$(remaining)" "$1" compare "${sweep_args[@]}" --jobs "$slots" --no-report \
    --out "$2" >"$2.log" 2>&1 ||
    { cat "$2.log" >&2; die "the one-process reference sweep failed"; }
  say "one-process sweep ($SWEEP_RUNS runs, --jobs $slots): $(elapsed "$t0") s"
}
