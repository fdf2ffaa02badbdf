// trajan as a library: a problem file's analytic profile and its optimum (the file's `optimise:` section), printed
// with full precision (tests/install/consumer_test.cmake compares them with the CLI's summary CSVs).

#include <cstdio>
#include <exception>
#include <variant>

#include "trajan/core/trajectory_summary.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/optimise/optimiser.h"
#include "trajan/profiles/profile_registry.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: trajan_consumer PROBLEM.yaml\n");
    return 2;
  }
  try {
    const trajan::io::ProblemFile file = trajan::io::load_problem(argv[1]);
    const auto* problem = std::get_if<trajan::Problem>(&file);
    if (!problem) {
      std::fprintf(stderr, "%s: a task-space (pose) problem; this example takes joint-space problems\n", argv[1]);
      return 2;
    }
    const trajan::PiecewisePolynomial generated = trajan::generate(*problem);
    const trajan::TrajectorySummary summary = trajan::summarise(
        generated, problem->limits, problem->start_acceleration(), problem->goal_acceleration());
    std::printf("%s %.17g %.17g\n", problem->profile.c_str(), summary.duration, summary.max_violation);
    const trajan::optimise::OptimisationResult r =
        trajan::optimise::optimise(*problem, trajan::optimise::solver_options(problem->optimise.solver));
    std::printf("%s %.17g %s\n", problem->optimise.objective.c_str(), r.trajectory.duration(),
                r.solver.status.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
