"""The Python module against the library's own figures: the same IK, goal sets, checks and
plans as the C++ tests and the command line, on explicit seeds and iteration budgets."""
import math
import os
import pathlib

import numpy as np
import pytest

import multigoal as mg

FIXTURES = pathlib.Path(__file__).resolve().parents[1] / "fixtures"


def rotation_z(angle, position):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0, position[0]], [s, c, 0, position[1]], [0, 0, 1, position[2]],
                     [0, 0, 0, 1.0]])


def test_ik_solutions_reach_the_pose_both_ways_of_giving_it():
    q = np.array([0.3, -1.2, 1.4, -0.4, 1.1, 0.5])
    flange = mg.forward_kinematics("ur5", q)
    solutions = mg.ik("ur5", flange)
    assert len(solutions) == 8
    assert {branch for _, branch in solutions} == set(range(8))
    for s, _ in solutions:
        np.testing.assert_allclose(mg.forward_kinematics("ur5", s), flange, atol=1e-9)
    # One of them is q itself (the joints are within [-pi, pi) already).
    assert min(np.abs(s - q).max() for s, _ in solutions) < 1e-9
    # (position, quaternion w x y z) for the same pose: a rotation about z by 0.7 rad. A
    # quaternion whose norm overflows a double is the same rotation.
    pose = rotation_z(0.7, [0.3, 0.2, 0.4]) @ np.diag([1.0, -1, -1, 1])  # tool pointing down
    quaternion = [0.0, math.cos(0.35), math.sin(0.35), 0.0]  # Rz(0.7) * Rx(pi)
    by_matrix = mg.ik("ur5", pose)
    assert [b for _, b in mg.ik("ur5", pose.tolist())] == [b for _, b in by_matrix]  # rows
    by_pair = mg.ik("ur5", ([0.3, 0.2, 0.4], quaternion))
    by_huge = mg.ik("ur5", ([0.3, 0.2, 0.4], [1e300 * c for c in quaternion]))
    for (a, _), (b, _) in zip(by_pair, by_huge):
        np.testing.assert_allclose(a, b, atol=1e-12)
    assert len(by_matrix) == len(by_pair) > 0
    for (a, ba), (b, bb) in zip(by_matrix, by_pair):
        assert ba == bb
        np.testing.assert_allclose(a, b, atol=1e-9)


def test_bad_input_raises_with_the_library_s_words(tmp_path):
    with pytest.raises(ValueError, match="quaternion"):
        mg.ik("ur5", ([0.3, 0.2, 0.4], [0, 0, 0, 0]))
    # A file's bytes that are not UTF-8, quoted in a message, do not empty it.
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(b"\x00\xff\xfe garbage: [[[{\n")
    with pytest.raises(ValueError, match="garbage.yaml:1:"):
        mg.Scene.load(str(garbage))
    with pytest.raises(ValueError, match="not a rigid transform"):
        mg.ik("ur5", np.eye(4) * 2)
    with pytest.raises(ValueError, match="4x4"):
        mg.ik("ur5", np.zeros((3, 3)))
    with pytest.raises(ValueError, match="unknown"):
        mg.ik("ur6", np.eye(4))
    task = mg.Task("cubicle")
    with pytest.raises(ValueError, match="6 joint values"):
        task.check(0, [0, 0, 0])
    with pytest.raises(ValueError, match="joint 2 is not a finite number"):
        task.check(0, [0, float("nan"), 0, 0, 0, 0])
    with pytest.raises(ValueError, match="None"):
        task.check(0, None)
    with pytest.raises(ValueError, match="start: joint 1 is beyond 100 rad"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), [1e300, 0, 0, 0, 0, 0],
                      [([0.3, 0.2, 0.4], [0, 1, 0, 0])])
    with pytest.raises(ValueError, match="q6_hint"):
        mg.ik("ur5", np.eye(4), float("nan"))
    with pytest.raises(ValueError, match="query 100: the task has 100 queries"):
        task.start(100)
    with pytest.raises(ValueError, match="unknown planner 'RRT\\*\\*'"):
        mg.plan(task, 0, planner="RRT**", iterations=10)
    with pytest.raises(ValueError, match="more than the longest budget"):
        mg.plan(task, 0, time=1e10)
    with pytest.raises(ValueError, match="is a directory"):
        mg.Scene.load(str(FIXTURES))
    with pytest.raises(ValueError, match="give one budget"):
        mg.plan(task, 0, time=1.0, iterations=10)
    with pytest.raises(ValueError, match="goals: '0'"):
        mg.plan(task, 0, goals="0", iterations=10)
    with pytest.raises(ValueError, match="shape \\(N, 6\\)"):
        mg.time_parameterise(np.zeros((3, 5)))
    scene = mg.Scene()
    with pytest.raises(ValueError, match="box 'b': sizes must be positive and at most 1000 m"):
        scene.add_box("b", [0.1, -1, 0.1], np.eye(4))
    with pytest.raises(ValueError, match="box 'b': sizes must be positive and at most 1000 m"):
        scene.add_box("b", [1e200, 1, 1], np.eye(4))
    with pytest.raises(ValueError, match="sphere 's' pose: position 1 is not a finite number within 1000 m"):
        scene.add_sphere("s", 0.1, ([1e155, 0, 0], [1, 0, 0, 0]))
    scene.add_box("b", [0.1, 0.1, 0.1], np.eye(4))
    with pytest.raises(ValueError, match="'b': id already used"):
        scene.add_sphere("b", 0.1, np.eye(4))


def test_goal_sets_are_the_task_s_ranked_from_the_start():
    task = mg.Task("cubicle")
    assert len(task) == 100
    everything = task.goal_set(12)
    closest = task.goal_set(12, goals="5")
    assert len(closest) == 5
    assert [g["rank"] for g in closest] == [1, 2, 3, 4, 5]
    start = task.start(12)
    distances = sorted(np.linalg.norm(g["q"] - start) for g in everything)
    np.testing.assert_allclose([np.linalg.norm(g["q"] - start) for g in closest], distances[:5])
    drawn = task.goal_set(12, goals="5", select="random", seed=3)
    assert [g["q"].tolist() for g in drawn] == [
        g["q"].tolist() for g in task.goal_set(12, goals="5", select="random", seed=3)]


def test_plans_a_cubicle_query_as_the_command_line_does():
    task = mg.Task("cubicle")
    r = mg.plan(task, 12, planner="RRTConnect*+S", goals="3", iterations=3000, seed=1)
    assert r["solved"], r["reason"]
    path = r["path"]
    assert path.shape[1] == 6
    np.testing.assert_array_equal(path[0], task.start(12))
    np.testing.assert_array_equal(path[-1], r["goal"]["q"])
    assert abs(np.linalg.norm(np.diff(path, axis=0), axis=1).sum() - r["path_length"]) < 1e-9
    assert r["length"] == r["path_length"]  # the name before 2026-12-24, kept for one release
    assert 1 <= r["goal"]["rank"] <= 3
    # The sphere checker plans, the exact referee passed the path (FCL, unpadded; waypoints that
    # short-cuts put between checked states may lie inside the 5 mm padding that task.check
    # reports), and the run repeats for its seed.
    duration, *_ = mg.time_parameterise(path, task=task, query=12)  # raises if in collision
    assert duration > 0.0
    again = mg.plan(task, 12, planner="RRTConnect*+S", goals="3", iterations=3000, seed=1)
    np.testing.assert_array_equal(again["path"], path)
    # The optimiser runs through the same call, and by its own name.
    o = mg.plan(task, 12, planner="optimiser-discrete-nlopt-auglag", goals="3", iterations=600)
    assert o["solved"], o["reason"]
    same = mg.optimise(task, 12, backend="nlopt-auglag", goals="3", iterations=600)
    assert same["planner"] == o["planner"] and same["length"] == o["length"]
    with pytest.raises(ValueError, match="backend: 'snopt' is not one of ipopt, nlopt"):
        mg.optimise(task, 12, backend="snopt", iterations=10)
    duration, times, samples, velocities, accelerations = mg.time_parameterise(path)
    assert duration > 0 and times[-1] == pytest.approx(duration)
    np.testing.assert_allclose(samples[-1], path[-1], atol=1e-9)
    # Velocities and accelerations beside the positions: at rest at both ends, within the
    # robot's limits (the UR5's pi rad/s and 1.4 rad/s^2; 1% on a blend's acceleration, as
    # tests/trajectory/test_time_optimal.cpp allows), and the velocities the
    # positions' slopes (central differences at 100 Hz, within 1.4 * 0.01 rad/s).
    assert velocities.shape == accelerations.shape == samples.shape
    np.testing.assert_allclose(velocities[[0, -1]], 0.0, atol=1e-6)
    assert np.abs(velocities).max() <= np.pi + 1e-6
    assert np.abs(accelerations).max() <= 1.4 * 1.01  # within a blend, as the C++ tests allow
    slopes = (samples[2:] - samples[:-2]) / (times[2:] - times[:-2])[:, None]
    np.testing.assert_allclose(slopes[:-1], velocities[1:-2], atol=1.4 * 0.01)
    # Scaled limits, as a request's factors: half the speed and acceleration, never faster.
    slow, *_ = mg.time_parameterise(path, velocity_scale=0.5, acceleration_scale=0.5)
    assert slow > duration * 1.4
    # The task's robot; naming another beside it is refused.
    with pytest.raises(ValueError, match="robot: 'ur10' is not the task's robot 'ur5'"):
        mg.time_parameterise(path, robot="ur10", task=task, query=12)
    # With the task, the motion is checked in the query's world by the exact referee (the C++
    # tests sample it at 500 Hz); a blend is only ever shrunk, so it is never faster.
    checked, _, clear, *_ = mg.time_parameterise(path, task=task, query=12, rate=500.0)
    assert checked >= duration * (1 - 1e-9)
    np.testing.assert_allclose(clear[-1], path[-1], atol=1e-9)
    into_shelf = np.array([[0.0] * 6, [3.14, 0, 0, 0, 0, 0]])
    with pytest.raises(ValueError, match="in collision in query 0 of cubicle: waypoint 1: "):
        mg.time_parameterise(into_shelf, task=task, query=0)


def test_plans_without_a_task_file_in_a_scene_built_here():
    # A wall across the straight line from the start to the closest goal: the plan goes round
    # it, longer than the same query's plan in free space, every waypoint clear of it.
    start = np.array([0.9, -1.6, 1.6, -1.57, -1.57, 0.0])
    goal = ([0.35, -0.35, 0.25], [0.0, 1.0, 0.0, 0.0])  # the tool pointing down
    scene = mg.Scene("wall")
    scene.add_box("wall", [0.04, 0.3, 0.3], ([0.08, -0.48, 0.45], [1, 0, 0, 0]))
    scene.add_capsule("rail", 0.02, 0.5, ([0.0, 0.6, 0.8], [1, 0, 0, 0]))  # out of the way
    assert scene.objects == ["wall", "rail"]
    task = mg.Task.build("ur5", "gripper", "full", scene, start, [goal])
    free = mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [goal])
    assert len(task) == 1
    # 8 IK solutions x 64 equivalents in the full profile; plan() draws from the 384 of them that
    # the sphere checker finds clear of the table, the wall and the arm itself.
    assert len(task.goal_set(0, collision_free=False)) == 512
    clear = task.goal_set(0)
    assert len(clear) == 384
    assert all(task.check(0, g["q"])[0] for g in clear)
    closest = task.goal_set(0, goals="1")[0]["q"]
    blocked = [task.check(0, start + s * (closest - start)) for s in np.linspace(0, 1, 11)]
    assert any("wall" in why for valid, why, _ in blocked if not valid)
    r = mg.plan(task, 0, goals="8", iterations=3000, seed=2)
    f = mg.plan(free, 0, goals="8", iterations=3000, seed=2)
    assert r["solved"] and f["solved"], (r["reason"], f["reason"])
    mg.time_parameterise(r["path"], task=task, query=0)  # the exact referee: raises if not clear
    assert r["path_length"] > f["path_length"] + 0.1
    with pytest.raises(ValueError, match="no goal pose given"):
        mg.Task.build("ur5", "gripper", "full", scene, start, [])
    with pytest.raises(ValueError, match="branches: 2 for 1 goal poses"):
        mg.Task.build("ur5", "gripper", "full", scene, start, [goal], branches=[0, 1])


def test_a_goal_region_built_here_is_sampled_and_optimised_onto():
    # The tool pointing down at one point, free to turn about its own y axis (the world's -y
    # here): 6 sampled poses, each goal configuration's tool centre point at that point and its
    # y axis along the free axis.
    start = np.array([0.9, -1.6, 1.6, -1.57, -1.57, 0.0])
    nominal = ([0.35, -0.35, 0.25], [0.0, 1.0, 0.0, 0.0])
    task = mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [],
                         region=(nominal, [0, -2, 0]), region_samples=6, seed=3)
    pose, axis = task.region(0)
    assert np.allclose(pose[:3, 3], nominal[0]) and np.allclose(axis, [0, -1, 0])
    goals = task.goal_set(0)
    assert sorted({g["pose"] for g in goals}) == list(range(6))
    tcp = lambda q: mg.forward_kinematics("ur5", q) @ np.array([0, 0, 0.17, 1.0])
    y_axis = lambda q: mg.forward_kinematics("ur5", q)[:3, 1]
    for g in goals:
        assert np.allclose(tcp(g["q"])[:3], nominal[0], atol=1e-6)
        assert np.allclose(y_axis(g["q"]), [0, -1, 0], atol=1e-6)
    # The continuous optimiser may end anywhere on the region, not only at the samples.
    r = mg.optimise(task, 0, mode="continuous", goals="8", iterations=200, seed=1)
    assert r["solved"], r["reason"]
    end = r["path"][-1]
    assert np.allclose(tcp(end)[:3], nominal[0], atol=1e-3)
    assert abs(abs(y_axis(end)[1]) - 1) < 1e-3
    assert mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [nominal]).region(0) is None
    with pytest.raises(ValueError, match="region: the free axis is zero or not finite"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [], region=(nominal, [0, 0, 0]),
                      region_samples=2)
    with pytest.raises(ValueError, match="region: the free axis is not the nominal pose's tool y"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [], region=(nominal, [0, 0, 1]),
                      region_samples=2)
    with pytest.raises(ValueError, match="region_samples: 151 is not 0..150"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [], region=(nominal, [0, 1, 0]),
                      region_samples=151)
    with pytest.raises(ValueError, match="region_samples: 3 without a region"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [nominal], region_samples=3)
    with pytest.raises(ValueError, match="allowed_contacts: no scene object 'cane'"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [nominal],
                      allowed_contacts=[("gripper_palm", "cane")])
    with pytest.raises(ValueError, match="region: expected"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [nominal], region=5)
    # Issue 32: a goal pose beside its region (here, a region 5 m away) was a goal the continuous
    # optimiser ended at, "solved" off the region. Poses given with a region lie on it.
    far = ([5.35, -0.35, 0.25], [0.0, 1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="goal pose 0 is not on the goal region \\(5 m from its"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [nominal], region=(far, [0, -1, 0]))
    turned = ([0.35, -0.35, 0.25], [0.0, 0.0, 1.0, 0.0])  # about another axis than the free one
    with pytest.raises(ValueError, match="goal pose 0 is not on the goal region \\(turned about"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [turned],
                      region=(nominal, [0, -1, 0]))
    # All on a region 5 m away: unreachable, said when its goal set is asked for.
    with pytest.raises(Exception, match="none of its 2 goal poses is reachable"):
        mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [], region=(far, [0, -1, 0]),
                      region_samples=2).goal_set(0)


def test_scenes_load_from_every_format_the_library_reads():
    # MoveIt's planning scene in YAML and its .scene text: the same objects.
    yaml = mg.Scene.load(str(FIXTURES / "two_boxes.yaml"))
    text = mg.Scene.load(str(FIXTURES / "two_boxes.scene"))
    assert yaml.objects == text.objects == ["table", "post", "post/1"]
    with pytest.raises(ValueError, match="cannot open|No such file|does not exist"):
        mg.Scene.load(str(FIXTURES / "no_such.yaml"))


@pytest.mark.skipif(os.environ.get("MULTIGOAL_VIEWER_BUILT") == "0",
                    reason="configured with -DMULTIGOAL_VIEWER=OFF")
def test_view_writes_the_page_of_a_planned_query(tmp_path):
    task = mg.Task("cubicle")
    r = mg.plan(task, 0, planner="RRTConnect", goals="1", iterations=3000, seed=1)
    assert r["solved"], r["reason"]
    page = tmp_path / "page.html"
    assert mg.view(task, 0, [r["path"]], str(page), labels=["RRTConnect"]) == []
    html = page.read_text()
    assert html.count("</script") == 2 and '"label":"RRTConnect"' in html
    # A path elsewhere is drawn with a warning; a wrong shape or label count is refused.
    moved = r["path"].copy()
    moved[0, 0] += 0.5
    warnings = mg.view(task, 0, [moved], str(page))
    assert any("does not start at the query's start" in w for w in warnings)
    # Moved, it may also be in collision: then the page says its motion is not checked.
    assert all("does not start" in w or "its motion is not checked" in w for w in warnings)
    with pytest.raises(ValueError):
        mg.view(task, 0, [np.zeros((3, 5))], str(page))
    with pytest.raises(ValueError, match="labels"):
        mg.view(task, 0, [r["path"]], str(page), labels=["a", "b"])
    with pytest.raises(ValueError):
        mg.view(task, 100, [r["path"]], str(page))


def test_a_moveit_request_plans_to_its_pose_s_whole_goal_set():
    fixtures = FIXTURES / "motion_bench_maker"
    base = ([0, 0, 0.5], [0.7071067811865476, 0, 0, 0.7071067811865476])
    task = mg.Task.from_request("ur5", "gripper", "full",
                                mg.Scene.load(str(fixtures / "scene0002.yaml")),
                                str(fixtures / "request0002.yaml"), base=base,
                                base_frame="base_link")
    # As `plan --request` (CliPlan.PlansAMoveItRequestAndImportsADirectory): the joint goal is
    # one of its pose's goal configurations, and the plan ends there (up to whole turns).
    goal = np.array([0.3, -1.2, 1.4, -1.8, -1.57, 0.2])
    r = mg.plan(task, 0, goals="8", iterations=2000)
    assert r["solved"], r["reason"]
    turns = np.remainder(r["path"][-1] - goal + math.pi, 2 * math.pi) - math.pi
    assert np.abs(turns).max() < 1e-6
    # MoveIt's frame is the default for a request (issue 32): base_link, not the DH base.
    default = mg.Task.from_request("ur5", "gripper", "full",
                                   mg.Scene.load(str(fixtures / "scene0002.yaml")),
                                   str(fixtures / "request0002.yaml"), base=base)
    np.testing.assert_array_equal(default.start(0), task.start(0))
    assert [g["q"].tolist() for g in default.goal_set(0)] == \
        [g["q"].tolist() for g in task.goal_set(0)]
    # The scene as a file name: the same task.
    named = mg.Task.from_request("ur5", "gripper", "full", str(fixtures / "scene0002.yaml"),
                                 str(fixtures / "request0002.yaml"), base=base)
    np.testing.assert_array_equal(named.start(0), task.start(0))
    with pytest.raises(ValueError, match="scene: 5 is neither a Scene nor a file name"):
        mg.Task.from_request("ur5", "gripper", "full", 5, str(fixtures / "request0002.yaml"))
    # Task.build takes the same base and base_frame (its default: the DH base at the origin).
    start = np.array([0.9, -1.6, 1.6, -1.57, -1.57, 0.0])
    pose = ([0.35, -0.35, 0.25], [0.0, 1.0, 0.0, 0.0])
    plain = mg.Task.build("ur5", "gripper", "full", mg.Scene(), start, [pose])
    placed = mg.Task.build("ur5", "gripper", "full", mg.Scene(), start,
                           [([-0.35, 0.35, 0.25], [0.0, 0.0, 1.0, 0.0])], base=([0, 0, 0], [1, 0, 0, 0]),
                           base_frame="base_link")
    def configurations(t):
        return sorted(tuple(np.round(g["q"], 6)) for g in t.goal_set(0))
    assert configurations(plain) == configurations(placed)
    with pytest.raises(ValueError, match="base_frame"):
        mg.Task.from_request("ur5", "gripper", "full", mg.Scene("empty"),
                             str(fixtures / "request0002.yaml"), base_frame="tool0")
    with pytest.raises(ValueError, match="request0002.yaml.missing: cannot open file"):
        mg.Task.from_request("ur5", "gripper", "full", mg.Scene("empty"),
                             str(fixtures / "request0002.yaml") + ".missing")


def test_bad_arguments_are_one_line_value_errors():
    # Issue 32: a wrong type or a value out of range was a TypeError listing every signature
    # (4-7 lines); each is one ValueError naming the argument, with the command line's limits.
    task = mg.Task("cubicle")
    path = np.zeros((2, 6))
    path[1, 0] = 0.5
    cases = [
        (lambda: mg.plan(task, 12, iterations=10, seed=-1), "seed: -1 is not an integer"),
        (lambda: mg.plan(task, 12, iterations=10, seed=2**64), "seed: 18446744073709551616"),
        (lambda: mg.plan(task, 12, iterations=2**63), "iterations: 9223372036854775808"),
        (lambda: mg.plan(task, 1.5, iterations=10), "query: 1.5 is not an integer"),
        (lambda: mg.plan(task, 12, time="1"), "time: '1' is not a number"),
        (lambda: mg.plan(task, 12, goals=[5], iterations=10), "goals: [5] is not a count"),
        (lambda: mg.Scene().add_box("b", [0.1, 0.2], ([0, 0, 0], [1, 0, 0, 0])),
         "size [0.1, 0.2] is not 3 numbers"),
        (lambda: mg.Task.build("ur5", "gripper", "full", mg.Scene(), np.zeros(6), [],
                               region_samples=2**40), "region_samples: 1099511627776 without a region"),
        (lambda: mg.view(task, 0, (path,), "x.html"), "paths: "),
        (lambda: mg.view(task, 0, [path], "x.html", labels=[5]), "labels: 5 is not a string"),
        (lambda: mg.time_parameterise(path * 1e6), "has a joint beyond 100 rad"),
        (lambda: mg.time_parameterise(path, velocity_scale=1.5), "velocity_scale: 1.5 is not in"),
        (lambda: mg.ik("ur5", ([1e308, 0, 0], [1, 0, 0, 0])), "position 1 is not a finite number within 1000 m"),
        (lambda: mg.Task.from_request("ur5", "gripper", "full", mg.Scene(),
                                      str(FIXTURES / "motion_bench_maker" / "request0002.yaml"),
                                      base=([5000, 0, 0], [1, 0, 0, 0])), "not a finite number within 1000 m"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError) as e:
            call()
        assert message in str(e.value), str(e.value)
        assert "\n" not in str(e.value), str(e.value)
    # An int is a goal count too, and numpy's integers are integers.
    assert len(task.goal_set(12, goals=5)) == 5
    assert len(task.goal_set(np.int64(12), goals=np.int64(5), seed=np.uint64(3))) == 5


@pytest.mark.parametrize("planner", ["RRTConnect*+S", "optimiser-discrete", "hybrid-discrete"])
def test_plan_gives_the_command_lines_path_for_the_same_inputs(planner, tmp_path):
    # One query builder and one plan() under both: the same goals (the collision-free pool, the
    # run's seed mixed from seed and query), the same checker, the same path to the bit.
    exe = os.environ.get("MULTIGOAL_EXE")
    if not exe:
        pytest.skip("MULTIGOAL_EXE not set: run through ctest")
    import subprocess
    out = tmp_path / "run"
    subprocess.run([exe, "plan", "--task", "cubicle", "--query", "3", "--planner", planner,
                    "--goals", "8", "--select", "random", "--seed", "2", "--iterations", "1200",
                    "--out", str(out)], check=True, capture_output=True)
    cli = np.loadtxt(out / "path.csv", delimiter=",", skiprows=1)
    r = mg.plan(mg.Task("cubicle"), 3, planner=planner, goals="8", select="random",
                iterations=1200, seed=2)
    assert r["solved"], r["reason"]
    np.testing.assert_array_equal(r["path"], cli)


def test_a_goal_set_all_in_contact_says_what_touches():
    scene = mg.Scene("blocked")
    scene.add_box("blocker", [0.12, 0.12, 0.12], ([0.35, -0.35, 0.25], [1, 0, 0, 0]))
    task = mg.Task.build("ur5", "gripper", "full", scene,
                         np.array([0.9, -1.6, 1.6, -1.57, -1.57, 0.0]),
                         [([0.35, -0.35, 0.25], [0, 1, 0, 0])])
    with pytest.raises(ValueError, match="every one of the 512 goal configurations is in contact "
                                         r"\(the closest: gripper_finger_left - blocker"):
        mg.plan(task, 0, iterations=100)
