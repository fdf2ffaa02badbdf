// Optimisation speed. Targets (issue 14): minimum time for 6 joints through 2 via points < 100 ms, 10 < 300 ms, 50 < 5 s
// (the NLP, then the exact via-state search), each with the gap to the grid bound (grid_bound.h, computed once, not
// timed). NLopt's SLSQP works on dense matrices (its time grows with the cube of ~60 variables per via point): 1 and 2
// via points only.

#include <benchmark/benchmark.h>

#include <random>
#include <utility>

#include "trajan/optimise/grid_bound.h"
#include "trajan/optimise/optimiser.h"

namespace {

using namespace trajan;

// A seeded 6-joint problem: waypoints uniform in [-2, 2] rad, limits of a mid-size arm.
Problem six_joints(int vias) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Problem p;
  p.limits.velocity = Eigen::VectorXd::Constant(6, 2.0);
  p.limits.acceleration = Eigen::VectorXd::Constant(6, 4.0);
  p.limits.jerk = Eigen::VectorXd::Constant(6, 20.0);
  for (int k = 0; k < vias + 2; ++k) {
    p.waypoints.push_back({Eigen::VectorXd::NullaryExpr(6, [&] { return u(rng); }), std::nullopt, std::nullopt,
                           std::nullopt});
  }
  return p;
}

// Times optimise() on p; returns the last result (a failed one marks the benchmark).
optimise::OptimisationResult timed_optimise(benchmark::State& state, const Problem& p,
                                            const optimise::NlpOptions& options) {
  optimise::OptimisationResult r = optimise::optimise(p, options);
  for (auto _ : state) {
    r = optimise::optimise(p, options);
    // Through a const reference: GCC 12 miscompiles the non-const overload's "+m" operand on a double
    // (google/benchmark #903, GCC bug 92597), and the objective read after the loop was garbage (7e-304).
    benchmark::DoNotOptimize(std::as_const(r.solver.objective));
  }
  if (r.solver.termination != Termination::kSuccess) state.SkipWithError(r.solver.status.c_str());
  return r;
}

void run(benchmark::State& state, const char* solver) {
  const Problem p = six_joints(static_cast<int>(state.range(0)));
  const optimise::NlpOptions options = optimise::solver_options(solver);
  const optimise::OptimisationResult r = timed_optimise(state, p, options);
  state.counters["iterations"] = r.solver.iterations;
  state.counters["duration_s"] = r.trajectory.duration();
  state.counters["seed_s"] = r.seed_objective;
  if (r.start_duration) state.counters["start_s"] = *r.start_duration;
  state.counters["evaluations"] = r.search_evaluations;
  // The 50-via grid (30,600 steps) takes about 50 s.
  const optimise::GridBound bound = optimise::grid_bound(p, optimise::kDefaultGridSteps, options, r.trajectory);
  if (bound.feasible) state.counters["gap_to_bound_pct"] = 100.0 * (r.trajectory.duration() / bound.duration - 1.0);
}

void BM_MinTime_6Joints_Ipopt(benchmark::State& state) { run(state, "ipopt"); }
BENCHMARK(BM_MinTime_6Joints_Ipopt)->Arg(2)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_MinTime_6Joints_Nlopt(benchmark::State& state) { run(state, "nlopt"); }
BENCHMARK(BM_MinTime_6Joints_Nlopt)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

// time-jerk (w_t = 1, w_j = 0.01) through 2 via points: the quintic transcription, then the piecewise-constant-jerk
// grid from the min-time optimum (optimiser.cc, lower_by_grid); its duration against min-time's.
void BM_TimeJerk_6Joints_Ipopt(benchmark::State& state) {
  Problem p = six_joints(2);
  const optimise::NlpOptions options = optimise::solver_options("ipopt");
  const double fastest = optimise::optimise(p, options).trajectory.duration();
  p.optimise.objective = "time-jerk";
  p.optimise.weight_jerk = 0.01;
  const optimise::OptimisationResult r = timed_optimise(state, p, options);
  state.counters["time_jerk_objective"] = r.solver.objective;
  state.counters["duration_s"] = r.trajectory.duration();
  state.counters["above_min_time_pct"] = 100.0 * (r.trajectory.duration() / fastest - 1.0);
}
BENCHMARK(BM_TimeJerk_6Joints_Ipopt)->Unit(benchmark::kMillisecond);

}  // namespace
