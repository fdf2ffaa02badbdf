#!/usr/bin/env python3
"""Compare trajan's profiles on one problem: durations, peaks against the limits, and velocity plots (matplotlib).

    PYTHONPATH=build/python python3 examples/compare_profiles.py problems/default.yaml profiles.png
"""

import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np

import trajan


def main(problem_file, image):
    problem = trajan.load_problem(problem_file)
    trajectories = {}
    for name, _ in trajan.profiles():
        try:
            trajectories[name] = trajan.generate(problem, profile=name)
        except trajan.InvalidInput as e:  # the problem does not suit the profile (e.g. LFPB without times)
            print(f"{name:16} skipped: {e}")
    result = trajan.optimise(problem, objective="min-time")
    if result.succeeded:
        trajectories["min-time"] = result.trajectory

    print(f"{'profile':16} {'duration [s]':>12} {'worst v %':>10} {'worst a %':>10} {'worst j %':>10}")
    for name, t in sorted(trajectories.items(), key=lambda item: item[1].duration):
        s = t.summary(problem)
        print(f"{name:16} {s.duration:12.4f} {100 * s.ratio_velocity.max():10.1f} "
              f"{100 * s.ratio_acceleration.max():10.1f} {100 * s.ratio_jerk.max():10.1f}")

    joints = problem.num_joints
    figure, axes = plt.subplots(joints, 1, sharex=True, figsize=(9, 1.8 * joints), squeeze=False)
    for name, t in trajectories.items():
        samples = t.sample(200.0)
        for i in range(joints):
            axes[i, 0].plot(samples.t, samples.qd[:, i], label=name)
    for i in range(joints):
        limit = problem.limits.velocity[i]
        if np.isfinite(limit):
            for sign in (1, -1):
                axes[i, 0].axhline(sign * limit, color="grey", linestyle="--", linewidth=0.8)
        axes[i, 0].set_ylabel(f"qd{i + 1} [rad/s]")
    axes[-1, 0].set_xlabel("t [s]")
    axes[0, 0].legend(fontsize="small", ncol=3)
    figure.tight_layout()
    figure.savefig(image, dpi=100)
    print(f"plot: {image}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
