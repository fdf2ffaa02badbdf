// Problems, trajectories, generators and the optimiser.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

#include "bindings.h"
#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/io/pose_generation.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/optimise/optimiser.h"
#include "trajan/path/problem_path.h"
#include "trajan/profiles/linear_circular.h"
#include "trajan/profiles/linear_circular_summary.h"
#include "trajan/profiles/profile_registry.h"

namespace trajan::python {
namespace {

namespace py = pybind11;
using Vector = Eigen::VectorXd;

// Per joint, one number for all or an array; +inf (the default) is no limit.
Vector per_joint(const py::object& value, int joints, const char* name) {
  if (value.is_none()) return Vector::Constant(joints, INFINITY);
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
    return Vector::Constant(joints, value.cast<double>());
  }
  const Vector v = value.cast<Vector>();
  if (v.size() != joints) {
    throw InvalidInput(std::string(name) + " has " + std::to_string(v.size()) + " entries; the waypoints have " +
                       std::to_string(joints) + " joints");
  }
  return v;
}

// Waypoints as a (waypoints x joints) array of positions, or a list of dicts {q, qd, qdd, t} as in the YAML.
std::vector<Waypoint> waypoints_of(const py::object& value) {
  std::vector<Waypoint> w;
  if (py::isinstance<py::list>(value) && py::len(value) > 0 && py::isinstance<py::dict>(value.cast<py::list>()[0])) {
    for (const py::handle item : value.cast<py::list>()) {
      const py::dict d = item.cast<py::dict>();
      for (const auto& [key, _] : d) {
        const std::string k = key.cast<std::string>();
        if (k != "q" && k != "qd" && k != "qdd" && k != "t") {
          throw InvalidInput("waypoints[" + std::to_string(w.size()) + "]: unknown field '" + k + "' (q, qd, qdd, t)");
        }
      }
      if (!d.contains("q")) throw InvalidInput("waypoints[" + std::to_string(w.size()) + "].q is missing");
      Waypoint p{d["q"].cast<Vector>(), std::nullopt, std::nullopt, std::nullopt};
      if (d.contains("qd")) p.qd = d["qd"].cast<Vector>();
      if (d.contains("qdd")) p.qdd = d["qdd"].cast<Vector>();
      if (d.contains("t")) p.t = d["t"].cast<double>();
      w.push_back(std::move(p));
    }
    return w;
  }
  const Eigen::MatrixXd q = value.cast<Eigen::MatrixXd>();
  for (Eigen::Index k = 0; k < q.rows(); ++k) w.push_back({q.row(k).transpose(), std::nullopt, std::nullopt, std::nullopt});
  return w;
}

Problem make_problem(const py::object& waypoints, const py::object& velocity, const py::object& acceleration,
                     const py::object& jerk, const py::object& times, const std::string& profile,
                     const std::string& name, double sample_rate, const py::dict& optimise) {
  Problem p;
  p.name = name;
  p.profile = profile;
  p.sample_rate = sample_rate;
  p.waypoints = waypoints_of(waypoints);
  if (!times.is_none()) {
    const Vector t = times.cast<Vector>();
    if (t.size() != static_cast<Eigen::Index>(p.waypoints.size())) {
      throw InvalidInput("times has " + std::to_string(t.size()) + " entries for " +
                         std::to_string(p.waypoints.size()) + " waypoints");
    }
    for (std::size_t k = 0; k < p.waypoints.size(); ++k) p.waypoints[k].t = t[static_cast<Eigen::Index>(k)];
  }
  const int n = p.num_joints();
  p.limits = {per_joint(velocity, n, "velocity"), per_joint(acceleration, n, "acceleration"),
              per_joint(jerk, n, "jerk")};
  for (const auto& [key, value] : optimise) {
    const std::string k = key.cast<std::string>();
    OptimiseSpec& o = p.optimise;
    if (k == "objective") o.objective = value.cast<std::string>();
    else if (k == "duration") o.duration = value.cast<double>();
    else if (k == "weight_time") o.weight_time = value.cast<double>();
    else if (k == "weight_jerk") o.weight_jerk = value.cast<double>();
    else if (k == "seed") o.seed = value.cast<std::string>();
    else if (k == "solver") o.solver = value.cast<std::string>();
    else throw InvalidInput("optimise: unknown field '" + k + "' (objective, duration, weight_time, weight_jerk, seed, solver)");
  }
  p.validate();
  return p;
}

// The CLI replaces a G-code problem's waypoints by the inverse kinematics of its program; the module does not, and
// says so rather than generate from the placeholder waypoints.
void refuse_gcode(const Problem& p) {
  if (!p.gcode_program.empty()) {
    throw InvalidInput("problem " + p.name + " names a G-code program (gcode: " + p.gcode_program +
                       "): its waypoints come from the program's inverse kinematics, which trajan generate and "
                       "trajan optimise run; the Python module does not");
  }
}

py::dict peaks_of(const PiecewisePolynomial& t) {
  py::dict d;
  const char* names[3] = {"velocity", "acceleration", "jerk"};
  for (int order = 1; order <= 3; ++order) {
    const std::vector<PeakValue> peaks = t.peak_abs(order);
    Vector value(static_cast<Eigen::Index>(peaks.size())), time(value.size());
    for (std::size_t i = 0; i < peaks.size(); ++i) {
      value[static_cast<Eigen::Index>(i)] = peaks[i].value;
      time[static_cast<Eigen::Index>(i)] = peaks[i].time;
    }
    d[names[order - 1]] = value;
    d[(std::string(names[order - 1]) + "_time").c_str()] = time;
  }
  return d;
}

}  // namespace

void bind_trajectories(py::module_& m) {
  py::class_<JointLimits>(m, "JointLimits", "Per-joint |qd|, |qdd|, |qddd| limits [SI]; inf: none")
      .def_readonly("velocity", &JointLimits::velocity)
      .def_readonly("acceleration", &JointLimits::acceleration)
      .def_readonly("jerk", &JointLimits::jerk);

  py::class_<Problem>(m, "Problem",
                      "A joint-space problem, in SI units (rad): waypoints, limits, the profile, the optimise section")
      .def(py::init(&make_problem), py::arg("waypoints"), py::arg("velocity") = py::none(),
           py::arg("acceleration") = py::none(), py::arg("jerk") = py::none(), py::arg("times") = py::none(),
           py::arg("profile") = "double-s", py::arg("name") = "", py::arg("sample_rate") = 1000.0,
           py::arg("optimise") = py::dict(),
           "waypoints: a (waypoints x joints) array of positions, or a list of dicts {q, qd, qdd, t} as in the YAML; "
           "limits: one number for all joints or one per joint; optimise: the YAML's optimise section as a dict")
      .def_readonly("name", &Problem::name)
      .def_readwrite("profile", &Problem::profile)
      .def_readonly("sample_rate", &Problem::sample_rate)
      .def_readonly("limits", &Problem::limits)
      .def_property_readonly("num_joints", &Problem::num_joints)
      .def_property_readonly("waypoints", &Problem::positions, "(waypoints x joints) positions [rad]")
      .def_property_readonly("times", [](const Problem& p) -> py::object {
        return p.has_times() ? py::cast(p.times()) : py::none();
      })
      .def_property_readonly("objective", [](const Problem& p) { return p.optimise.objective; })
      .def("__repr__", [](const Problem& p) {
        return "<trajan.Problem '" + p.name + "', " + std::to_string(p.num_joints()) + " joints, " +
               std::to_string(p.waypoints.size()) + " waypoints, profile " + p.profile + ">";
      });

  py::class_<io::PoseProblem>(m, "PoseProblem", "A task-space problem: poses (position [m], orientation) at times")
      .def_readonly("name", &io::PoseProblem::name)
      .def_readwrite("profile", &io::PoseProblem::profile)
      .def_readonly("sample_rate", &io::PoseProblem::sample_rate)
      .def_readonly("times", &io::PoseProblem::times)
      .def_readonly("positions", &io::PoseProblem::positions)
      .def("__repr__", [](const io::PoseProblem& p) {
        return "<trajan.PoseProblem '" + p.name + "', " + std::to_string(p.times.size()) + " poses, profile " +
               p.profile + ">";
      });
  py::class_<PoseSamples>(m, "PoseSamples",
                          "t, position (n x 3), quaternion (n x 4, w first), body_velocity and body_acceleration (n x 3)")
      .def_readonly("t", &PoseSamples::t)
      .def_readonly("position", &PoseSamples::position)
      .def_readonly("quaternion", &PoseSamples::quaternion)
      .def_readonly("body_velocity", &PoseSamples::body_velocity)
      .def_readonly("body_acceleration", &PoseSamples::body_acceleration);
  py::class_<io::GeneratedPoses>(m, "PoseTrajectory", "A pose problem's trajectory, sampled at its rate")
      .def_readonly("samples", &io::GeneratedPoses::samples)
      .def_readonly("position_summary", &io::GeneratedPoses::position_summary,
                    "The position's summary from exact extrema (None for se3-screw)")
      .def_readonly("orientation", &io::GeneratedPoses::orientation);
  m.def(
      "load_problem",
      [](const std::string& path) -> py::object {
        const io::ProblemFile file = io::load_problem(path);
        if (std::holds_alternative<io::PoseProblem>(file)) return py::cast(std::get<io::PoseProblem>(file));
        return py::cast(std::get<Problem>(file));
      },
      py::arg("path"), "A problem YAML (DESIGN.md), in SI units: a Problem, or a PoseProblem (poses:)");

  py::class_<TrajectorySummary>(m, "Summary", "Duration and per-joint peaks at exact extrema, ratios to the limits")
      .def_readonly("duration", &TrajectorySummary::duration)
      .def_readonly("peak_velocity", &TrajectorySummary::peak_velocity)
      .def_readonly("peak_acceleration", &TrajectorySummary::peak_acceleration)
      .def_readonly("peak_jerk", &TrajectorySummary::peak_jerk)
      .def_readonly("ratio_velocity", &TrajectorySummary::ratio_velocity)
      .def_readonly("ratio_acceleration", &TrajectorySummary::ratio_acceleration)
      .def_readonly("ratio_jerk", &TrajectorySummary::ratio_jerk)
      .def_readonly("jerk_integral", &TrajectorySummary::jerk_integral)
      .def_readonly("rms_acceleration", &TrajectorySummary::rms_acceleration)
      .def_readonly("max_violation", &TrajectorySummary::max_violation);

  py::class_<TrajectorySamples>(m, "Samples", "A trajectory sampled at a rate: t and q, qd, qdd, qddd (samples x joints)")
      .def_readonly("t", &TrajectorySamples::t)
      .def_property_readonly("q", [](const TrajectorySamples& s) { return s.derivative[0]; })
      .def_property_readonly("qd", [](const TrajectorySamples& s) { return s.derivative[1]; })
      .def_property_readonly("qdd", [](const TrajectorySamples& s) { return s.derivative[2]; })
      .def_property_readonly("qddd", [](const TrajectorySamples& s) { return s.derivative[3]; });

  py::class_<PiecewisePolynomial>(m, "Trajectory", "A joint trajectory: a vector-valued piecewise polynomial")
      .def_property_readonly("duration", &PiecewisePolynomial::duration)
      .def_property_readonly("start_time", &PiecewisePolynomial::start_time)
      .def_property_readonly("end_time", &PiecewisePolynomial::end_time)
      .def_property_readonly("num_joints", &PiecewisePolynomial::num_joints)
      .def_property_readonly("breaks", &PiecewisePolynomial::breaks)
      .def("value", &PiecewisePolynomial::value, py::arg("t"), "q(t)")
      .def("derivative", &PiecewisePolynomial::derivative, py::arg("t"), py::arg("order"), "d^order q / dt^order at t")
      .def("sample", &PiecewisePolynomial::sample, py::arg("rate"),
           "Samples at k / rate and at the exact end, as the trajectory CSV holds them")
      .def("peaks", &peaks_of, "Per joint, the exact max |qd|, |qdd|, |qddd| and the times they are reached")
      .def(
          "summary",
          [](const PiecewisePolynomial& t, const Problem& p) {
            return summarise(t, p.limits, p.start_acceleration(), p.goal_acceleration());
          },
          py::arg("problem"), "The summary row against the problem's limits (as --summary writes it)");

  m.def(
      "profiles",
      [] {
        std::vector<std::pair<std::string, std::string>> list;
        for (const ProfileInfo& p : joint_profiles()) list.emplace_back(p.name, p.description);
        return list;
      },
      "The joint profiles generate takes: (name, description)");
  py::class_<LinearCircularTrajectory>(m, "LinearCircularTrajectory",
                                       "Lines joined by circular arcs in R^n at a speed profile (profile linear-circular)")
      .def_property_readonly("duration", &LinearCircularTrajectory::duration)
      .def_property_readonly("path_length", [](const LinearCircularTrajectory& t) { return t.path().length(); })
      .def("value", [](const LinearCircularTrajectory& t, double time) { return t.derivative(time, 0); }, py::arg("t"))
      .def("derivative", &LinearCircularTrajectory::derivative, py::arg("t"), py::arg("order"))
      .def("sample", &LinearCircularTrajectory::sample, py::arg("rate"))
      .def(
          "summary",
          [](const LinearCircularTrajectory& t, const Problem& p) { return summarise(t, p.limits); },
          py::arg("problem"), "The summary row from the exact extrema of its lines and arcs");
  m.def(
      "generate",
      [](Problem problem, const std::string& profile) -> py::object {
        refuse_gcode(problem);
        if (!profile.empty()) problem.profile = profile;
        if (problem.profile == "linear-circular") return py::cast(linear_circular(problem));
        return py::cast(generate(problem));
      },
      py::arg("problem"), py::arg("profile") = "",
      "The problem's profile (or the one named), as trajan generate: a Trajectory, or a LinearCircularTrajectory");

  m.def(
      "generate_poses",
      [](io::PoseProblem problem, const std::string& profile) {
        if (!profile.empty()) problem.profile = profile;
        return io::generate_poses(problem);
      },
      py::arg("problem"), py::arg("profile") = "",
      "A pose problem's trajectory (se3-cubic, se3-quintic, se3-screw, frenet, tool-axis), as trajan generate");

  py::class_<optimise::OptimisationResult>(m, "OptimisationResult")
      .def_readonly("trajectory", &optimise::OptimisationResult::trajectory)
      .def_readonly("seed", &optimise::OptimisationResult::seed)
      .def_readonly("seed_profile", &optimise::OptimisationResult::seed_profile)
      .def_readonly("seed_objective", &optimise::OptimisationResult::seed_objective)
      .def_property_readonly("status", [](const optimise::OptimisationResult& r) { return r.solver.status; })
      .def_property_readonly("succeeded",
                             [](const optimise::OptimisationResult& r) { return r.solver.termination == Termination::kSuccess; })
      .def_property_readonly("iterations", [](const optimise::OptimisationResult& r) { return r.solver.iterations; })
      .def_property_readonly("seconds", [](const optimise::OptimisationResult& r) { return r.solver.seconds; })
      .def_property_readonly("objective", [](const optimise::OptimisationResult& r) { return r.solver.objective; })
      .def_readonly("solved_by", &optimise::OptimisationResult::solved_by)
      .def_readonly("start", &optimise::OptimisationResult::start)
      .def_readonly("start_duration", &optimise::OptimisationResult::start_duration)
      .def_readonly("search_evaluations", &optimise::OptimisationResult::search_evaluations)
      .def_readonly("edge_restart", &optimise::OptimisationResult::edge_restart)
      .def_readonly("analytic", &optimise::OptimisationResult::analytic);
  m.def(
      "path_min_time",
      [](const Problem& problem, const std::optional<Robot>& robot, int grid_intervals) {
        refuse_gcode(problem);
        const bool torque_limited = robot && std::any_of(robot->links.begin(), robot->links.end(), [](const Link& l) {
                                      return std::isfinite(l.torque_limit);
                                    });
        const TimeOptimalPath t = path_min_time(problem, torque_limited ? &*robot : nullptr, grid_intervals);
        const JerkStage& jerk = t.jerk_stage;
        if (jerk.failed()) {
          throw std::runtime_error("path_min_time: the jerk-limited stage ended with Ipopt " + jerk.solver.status +
                                   " (" + to_string(jerk.solver.termination) + ") after " +
                                   std::to_string(jerk.solver.iterations) + " iterations");
        }
        return t.trajectory;
      },
      py::arg("problem"), py::arg("robot") = py::none(), py::arg("grid_intervals") = 1000,
      py::call_guard<py::gil_scoped_release>(),
      "trajan optimise --objective path-min-time: the quintic joint path through the waypoints in minimum time "
      "(TOPP-RA) under the problem's velocity and acceleration limits and the robot's torque limits, if given, then "
      "under its jerk limits where it has any (the jerk-limited stage; RuntimeError with Ipopt's status if it fails)");
  m.def(
      "optimise",
      [](Problem problem, const std::string& objective, const std::string& solver) {
        refuse_gcode(problem);
        if (!objective.empty()) problem.optimise.objective = objective;
        if (!solver.empty()) problem.optimise.solver = solver;
        return optimise::optimise(problem, optimise::solver_options(problem.optimise.solver));
      },
      py::arg("problem"), py::arg("objective") = "", py::arg("solver") = "", py::call_guard<py::gil_scoped_release>(),
      "trajan optimise: the problem's optimise section (objective and solver overridable); a solver that does not "
      "converge is result.succeeded False with its status, not an exception");
}

}  // namespace trajan::python
