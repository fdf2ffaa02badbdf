"""The Python module against the CLI on the shipped problems (issue 17): the same code, so the same digits.

Run by CTest (PYTHONPATH=build/python, TRAJAN_CLI, TRAJAN_SOURCE_DIR), or by hand:
    PYTHONPATH=build/python TRAJAN_CLI=build/trajan python3 -m pytest python/tests
"""

import csv
import glob
import os
import subprocess

import numpy as np
import pytest

import trajan

SOURCE = os.environ.get("TRAJAN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("TRAJAN_CLI", os.path.join(SOURCE, "build", "trajan"))
PUMA = os.path.join(SOURCE, "data", "robots", "puma560.yaml")
PANDA = os.path.join(SOURCE, "data", "robots", "panda.urdf")


def problem_path(name):
    return os.path.join(SOURCE, "problems", name)


def cli(*args):
    subprocess.run([CLI, *args], check=True, capture_output=True, text=True)


def summary_row(path, profile):
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["profile"] == profile:
                return {k: float(v) for k, v in row.items() if k != "profile"}
    raise AssertionError(f"{path}: no row {profile}")


def joint_problems():
    """The shipped joint-space problems the module generates (pose and G-code problems are not)."""
    for path in sorted(glob.glob(problem_path("*.yaml"))):
        if isinstance(trajan.load_problem(path), trajan.Problem) and "gcode" not in open(path).read():
            yield path


@pytest.mark.parametrize("path", list(joint_problems()), ids=os.path.basename)
def test_generate_equals_the_cli(path, tmp_path):
    cli("generate", path, "--output", str(tmp_path / "t.csv"), "--summary", str(tmp_path / "s.csv"))
    p = trajan.load_problem(path)
    t = trajan.generate(p)
    expected = summary_row(tmp_path / "s.csv", p.profile)
    s = t.summary(p)
    assert s.duration == expected["duration"]
    assert s.max_violation == expected["max_violation"]
    for i in range(p.num_joints):
        assert s.peak_velocity[i] == expected[f"peak_v{i + 1}"]
        assert s.ratio_acceleration[i] == expected[f"ratio_a{i + 1}"]
        assert s.peak_jerk[i] == expected[f"peak_j{i + 1}"]
    # The samples are the trajectory CSV's rows, to the last bit.
    written = np.loadtxt(tmp_path / "t.csv", delimiter=",", skiprows=1, ndmin=2)
    samples = t.sample(p.sample_rate)
    n = p.num_joints
    assert np.array_equal(samples.t, written[:, 0])
    assert np.array_equal(samples.q, written[:, 1 : 1 + n])
    assert np.array_equal(samples.qdd, written[:, 1 + 2 * n : 1 + 3 * n])
    assert np.allclose(t.value(t.duration), p.waypoints[-1], atol=1e-9)
    if p.profile != "linear-circular":
        assert np.array_equal(t.peaks()["velocity"], s.peak_velocity)


@pytest.mark.parametrize("name", ["default.yaml", "biagiotti_ex_3_12.yaml"])
def test_optimise_equals_the_cli(name, tmp_path):
    path = problem_path(name)
    cli("optimise", path, "--output", str(tmp_path / "t.csv"), "--summary", str(tmp_path / "s.csv"), "--quiet")
    p = trajan.load_problem(path)
    r = trajan.optimise(p)
    assert r.succeeded, r.status
    assert r.trajectory.duration == summary_row(tmp_path / "s.csv", p.objective)["duration"]
    assert r.seed.duration == summary_row(tmp_path / "s.csv", r.seed_profile)["duration"]


@pytest.mark.parametrize("profile", ["se3-cubic", "se3-quintic", "se3-screw"])
def test_pose_problems_equal_the_cli(profile, tmp_path):
    path = problem_path("so3_cubic_notes.yaml")
    cli("generate", path, "--profile", profile, "--output", str(tmp_path / "poses.csv"))
    p = trajan.load_problem(path)
    assert isinstance(p, trajan.PoseProblem)
    g = trajan.generate_poses(p, profile=profile)
    written = np.loadtxt(tmp_path / "poses.csv", delimiter=",", skiprows=1)
    assert np.array_equal(g.samples.t, written[:, 0])
    assert np.array_equal(g.samples.position, written[:, 1:4])
    assert np.array_equal(g.samples.quaternion, written[:, 4:8])
    assert (g.position_summary is None) == (profile == "se3-screw")


def test_a_problem_from_arrays_equals_its_yaml():
    y = trajan.load_problem(problem_path("default.yaml"))
    a = trajan.Problem(y.waypoints, velocity=y.limits.velocity, acceleration=y.limits.acceleration,
                       jerk=y.limits.jerk, profile="double-s")
    assert trajan.generate(a).duration == trajan.generate(y).duration
    # Waypoints as dicts, with boundary velocities, and an optimise section.
    d = trajan.Problem([{"q": [0.0], "qd": [0.5]}, {"q": [1.0], "qd": [0.0]}], velocity=1.0, acceleration=2.0,
                       jerk=10.0, optimise={"objective": "min-time"})
    r = trajan.optimise(d)
    assert r.analytic and r.succeeded
    assert np.isclose(r.trajectory.derivative(0.0, 1)[0], 0.5)
    assert trajan.generate(d, profile="double-s").duration == pytest.approx(r.trajectory.duration, rel=1e-9)


def test_errors_are_exceptions_with_the_libraries_messages():
    with pytest.raises(trajan.InvalidInput, match="cannot open") as e:
        trajan.load_problem("/nonexistent/problem.yaml")
    assert isinstance(e.value, ValueError)
    with pytest.raises(trajan.InvalidInput, match="jerk limit -3 of joint 2 must be positive"):
        trajan.Problem(np.zeros((2, 2)) + [[0, 0], [1, 1]], velocity=1, acceleration=1, jerk=[1, -3])
    with pytest.raises(trajan.InvalidInput, match="velocity has 3 entries"):
        trajan.Problem(np.array([[0.0, 0.0], [1.0, 1.0]]), velocity=[1, 2, 3])
    with pytest.raises(trajan.InvalidInput, match="unknown field 'q_dot'"):
        trajan.Problem([{"q": [0.0], "q_dot": [1.0]}, {"q": [1.0]}])
    with pytest.raises(trajan.InvalidInput, match="names a G-code program"):
        trajan.generate(trajan.load_problem(problem_path("puma560_gcode.yaml")))
    robot = trajan.load_robot(PUMA)
    with pytest.raises(trajan.InvalidInput, match="q has 2 entries; robot puma560 has 6 joints"):
        robot.mass_matrix(np.zeros(2))


def test_inverse_dynamics_equals_the_cli_torques(tmp_path):
    path = problem_path("puma560_simulate.yaml")
    cli("generate", path, "--output", str(tmp_path / "t.csv"))
    cli("torques", str(tmp_path / "t.csv"), "--robot", PUMA, "--output", str(tmp_path / "tau.csv"))
    samples = np.loadtxt(tmp_path / "t.csv", delimiter=",", skiprows=1)
    tau = np.loadtxt(tmp_path / "tau.csv", delimiter=",", skiprows=1)
    robot = trajan.load_robot(PUMA)
    for row, expected in zip(samples[::97], tau[::97]):
        q, qd, qdd = row[1:7], row[7:13], row[13:19]
        assert np.array_equal(robot.inverse_dynamics(q, qd, qdd), expected[1:])


@pytest.mark.parametrize("path", [PUMA, PANDA], ids=os.path.basename)
def test_robot_kinematics_and_dynamics_agree_with_each_other(path):
    robot = trajan.load_robot(path)
    rng = np.random.default_rng(7)
    n = robot.num_joints
    q, qd, qdd = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    M = robot.mass_matrix(q)
    assert np.allclose(M, M.T, atol=1e-12) and np.all(np.linalg.eigvalsh(M) > 0)
    tau = robot.inverse_dynamics(q, qd, qdd)
    assert np.allclose(robot.forward_dynamics(q, qd, tau), qdd, atol=1e-9)
    assert np.allclose(robot.regressor(q, qd, qdd) @ robot.parameters, tau, atol=1e-9)
    # The Jacobian's linear rows against central differences of the tool position.
    J, h = robot.jacobian(q), 1e-6
    for i in range(n):
        dq = np.zeros(n)
        dq[i] = h
        slope = (robot.forward_kinematics(q + dq)[:3, 3] - robot.forward_kinematics(q - dq)[:3, 3]) / (2 * h)
        assert np.allclose(J[:3, i], slope, atol=1e-7)


def test_path_min_time_equals_the_cli(tmp_path):
    """TOPP-RA along the Panda's joint path under its URDF's torque limits: the module's trajectory is the CLI's."""
    path = problem_path("panda_path.yaml")
    cli("optimise", path, "--output", str(tmp_path / "p.csv"))
    problem = trajan.load_problem(path)
    robot = trajan.load_robot(os.path.join(SOURCE, "data", "robots", "panda.urdf"))
    trajectory = trajan.path_min_time(problem, robot)
    samples = trajectory.sample(problem.sample_rate)
    written = np.loadtxt(tmp_path / "p.csv", delimiter=",", skiprows=1)
    assert np.array_equal(samples.t, written[:, 0]) and np.array_equal(samples.q, written[:, 1:8])
    free = trajan.path_min_time(problem)  # kinematic limits only: never slower
    assert free.duration <= trajectory.duration


def test_force_control_equals_the_cli(tmp_path):
    """A compliant wall under hybrid-selection: the module's contact log and figures are the CLI's."""
    robot = os.path.join(SOURCE, "data", "robots", "twolink.yaml")
    path = tmp_path / "wall.yaml"
    path.write_text(f"""robot: {robot}
limits: {{velocity: 2, acceleration: 5, jerk: 50}}
waypoints: [{{q: [-0.5, 1.5]}}, {{q: [-0.3, 1.4]}}]
sample_rate: 200
simulate:
  controller: hybrid-selection
  task_axes: [x, y]
  kp: 2000
  kv: 100
  kf: 1
  ki: 20
  environment: {{type: compliant-plane, point: [1.418, 0, 0], normal: [-1, 0, 0], stiffness: 2.0e4, damping: 50,
                friction: 0.2, desired_force: 8, force_ramp: 0.1}}
""")
    cli("generate", str(path), "--output", str(tmp_path / "t.csv"))
    cli("simulate", str(path), "--trajectory", str(tmp_path / "t.csv"), "--log", str(tmp_path / "log.csv"),
        "--summary", str(tmp_path / "sim.csv"))
    result = trajan.simulate(str(path), trajan.read_trajectory_csv(str(tmp_path / "t.csv")))
    s = result.summary
    assert s.succeeded and s.has_environment, s.message
    with open(tmp_path / "sim.csv", newline="") as f:
        expected = next(csv.DictReader(f))
    for name in ("force_rms_error", "force_max_error", "free_rms_error", "free_max_error"):
        assert getattr(s, name) == float(expected[name])
    assert s.contact_losses == int(expected["contact_losses"])
    with open(tmp_path / "log.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert np.array_equal(result.force, np.array([[float(r[c]) for c in ("fx", "fy", "fz")] for r in rows]))
    assert np.array_equal(result.force_error, np.array([float(r["force_error"]) for r in rows]))
    assert result.force[-1, 0] < -5.0  # the wall pushes back along its normal -x: the tool presses on it


def test_simulate_and_identify_equal_the_cli(tmp_path):
    path = problem_path("puma560_simulate.yaml")
    cli("generate", path, "--output", str(tmp_path / "t.csv"))
    cli("simulate", path, "--trajectory", str(tmp_path / "t.csv"), "--log", str(tmp_path / "log.csv"),
        "--summary", str(tmp_path / "sim.csv"))
    result = trajan.simulate(path, trajan.read_trajectory_csv(str(tmp_path / "t.csv")))
    s = result.summary
    assert s.succeeded, s.message
    with open(tmp_path / "sim.csv", newline="") as f:
        expected = next(csv.DictReader(f))
    for i in range(6):
        assert s.rms_error[i] == float(expected[f"rms_error{i + 1}"])
        assert s.max_torque[i] == float(expected[f"max_torque{i + 1}"])
    assert s.energy == float(expected["energy"])
    # The 1 kHz hold runs RK4 per period, split at the friction near rest (the PUMA's Coulomb friction).
    assert s.integrator == expected["integrator"] == "RK4 per control period"
    assert s.steps == int(expected["steps"]) and s.split_periods > 0
    log = np.loadtxt(tmp_path / "log.csv", delimiter=",", skiprows=1)
    assert np.array_equal(result.t, log[:, 0]) and np.array_equal(result.tau, log[:, 19:25])
    # The simulated log identified: the CLI's report and the module's estimate, parameter by parameter.
    cli("identify", "--robot", PUMA, "--log", str(tmp_path / "log.csv"), "--report", str(tmp_path / "report.csv"))
    robot = trajan.load_robot(PUMA)
    r = trajan.identify(robot, result.q, result.qd, result.qdd, result.tau)
    assert r.summary.succeeded, r.summary.message
    with open(tmp_path / "report.csv", newline="") as f:
        report = list(csv.DictReader(f))
    assert [row["parameter"] for row in report] == r.names
    assert np.array_equal(np.array([float(row["estimate"]) for row in report]), r.beta)
    predicted = trajan.predicted_torques(robot, r, result.q, result.qd, result.qdd)
    assert np.sqrt(np.mean((predicted - result.tau) ** 2)) < 1e-6 * np.sqrt(np.mean(result.tau**2)) + 1e-9


def test_the_long_calls_release_the_gil():
    import threading
    import time

    p = trajan.load_problem(problem_path("default.yaml"))
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    thread = threading.Thread(target=tick)
    thread.start()
    started = time.monotonic()
    trajan.optimise(p)
    took = time.monotonic() - started
    done.set()
    thread.join()
    # A thread holding the GIL for the whole optimisation would leave no tick inside it.
    inside = [t for t in ticks if started + 0.1 * took < t < started + 0.9 * took]
    assert len(inside) > 3
