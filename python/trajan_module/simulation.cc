// Closed-loop simulation (the problem file's robot: and simulate: sections, as trajan simulate) and identification
// (trajan identify on arrays).

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "trajan/core/error.h"
#include "trajan/identify/derivative_estimation.h"
#include "trajan/identify/identifier.h"
#include "trajan/io/log_csv.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/io/simulation_setup.h"
#include "trajan/io/trajectory_csv.h"

namespace trajan::python {
namespace {

namespace py = pybind11;
using Matrix = Eigen::MatrixXd;

// Rows of a log (one vector per sample) as a (samples x joints) array.
Matrix rows_of(const std::vector<Eigen::VectorXd>& rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : rows.front().size());
  for (std::size_t k = 0; k < rows.size(); ++k) m.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  return m;
}

Matrix rows_of3(const std::vector<Eigen::Vector3d>& rows) {
  Matrix m(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t k = 0; k < rows.size(); ++k) m.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  return m;
}

SimulationResult simulate_problem(const std::string& problem_path, const PiecewisePolynomial& desired,
                                  std::optional<double> rate, const std::string& controller,
                                  const std::string& robot) {
  io::SimulationSetup setup = io::load_simulation_setup(problem_path, robot);
  if (!controller.empty()) setup.controller.type = controller;
  if (desired.num_joints() != setup.plant.num_joints()) {
    throw InvalidInput("the trajectory has " + std::to_string(desired.num_joints()) + " joints; robot " +
                       setup.plant.name + " has " + std::to_string(setup.plant.num_joints()));
  }
  if (!rate) {
    const io::ProblemFile file = io::load_problem(problem_path);
    rate = std::holds_alternative<Problem>(file) ? std::get<Problem>(file).sample_rate : 1000.0;
  }
  const Eigen::VectorXd t = desired.sample(*rate).t;
  const std::vector<double> times(t.data(), t.data() + t.size());
  const std::unique_ptr<Controller> c = make_controller(setup.controller, setup.model);
  return simulate(setup.plant, *c, desired, times, setup.options);
}

// The trajectory a CSV file describes, as trajan simulate reads it (cubic Hermite through q and qd at its rows).
PiecewisePolynomial read_trajectory_csv(const std::string& path) {
  return io::interpolate_samples(io::read_joint_samples(io::load_csv(path, "the trajectory file"), true, false));
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<SimulationSummary>(m, "SimulationSummary")
      .def_property_readonly("succeeded", [](const SimulationSummary& s) { return s.termination == Termination::kSuccess; })
      .def_property_readonly("termination", [](const SimulationSummary& s) { return std::string(to_string(s.termination)); })
      .def_readonly("message", &SimulationSummary::message)
      .def_readonly("final_time", &SimulationSummary::final_time)
      .def_readonly("integrator", &SimulationSummary::integrator)
      .def_readonly("steps", &SimulationSummary::steps)
      .def_readonly("rhs_evaluations", &SimulationSummary::rhs_evaluations)
      .def_readonly("wall_time", &SimulationSummary::wall_time)
      .def_readonly("rms_error", &SimulationSummary::rms_error)
      .def_readonly("max_error", &SimulationSummary::max_error)
      .def_readonly("max_torque", &SimulationSummary::max_torque)
      .def_readonly("max_torque_ratio", &SimulationSummary::max_torque_ratio)
      .def_readonly("energy", &SimulationSummary::energy)
      .def_readonly("error_test_failures", &SimulationSummary::error_test_failures)
      .def_readonly("split_periods", &SimulationSummary::split_periods)
      .def_readonly("has_environment", &SimulationSummary::has_environment)
      .def_readonly("force_rms_error", &SimulationSummary::force_rms_error)
      .def_readonly("force_max_error", &SimulationSummary::force_max_error)
      .def_readonly("free_rms_error", &SimulationSummary::free_rms_error)
      .def_readonly("free_max_error", &SimulationSummary::free_max_error)
      .def_readonly("max_drift", &SimulationSummary::max_drift)
      .def_readonly("contact_losses", &SimulationSummary::contact_losses)
      .def("brief_report", &SimulationSummary::brief_report);
  py::class_<SimulationResult>(m, "SimulationResult", "The log (arrays, samples x joints) and the summary")
      .def_readonly("summary", &SimulationResult::summary)
      .def_property_readonly("t", [](const SimulationResult& r) { return r.log.t; })
      .def_property_readonly("q", [](const SimulationResult& r) { return rows_of(r.log.q); })
      .def_property_readonly("qd", [](const SimulationResult& r) { return rows_of(r.log.qd); })
      .def_property_readonly("qdd", [](const SimulationResult& r) { return rows_of(r.log.qdd); })
      .def_property_readonly("tau", [](const SimulationResult& r) { return rows_of(r.log.tau); })
      .def_property_readonly("q_desired", [](const SimulationResult& r) { return rows_of(r.log.q_desired); })
      // With simulate.environment (empty otherwise): the contact force on the tool and its desired value (samples x 3,
      // base frame), the signed distance from the plane, lambda (rigid plane; NaN otherwise), the normal force error
      // and the tool's error along the plane.
      .def_property_readonly("force", [](const SimulationResult& r) { return rows_of3(r.log.force); })
      .def_property_readonly("force_desired", [](const SimulationResult& r) { return rows_of3(r.log.force_desired); })
      .def_property_readonly("distance", [](const SimulationResult& r) { return r.log.distance; })
      .def_property_readonly("multiplier", [](const SimulationResult& r) { return r.log.multiplier; })
      .def_property_readonly("force_error", [](const SimulationResult& r) { return r.log.force_error; })
      .def_property_readonly("free_error", [](const SimulationResult& r) { return r.log.free_error; });
  m.def("simulate", &simulate_problem, py::arg("problem"), py::arg("trajectory"), py::arg("rate") = py::none(),
        py::arg("controller") = "", py::arg("robot") = "", py::call_guard<py::gil_scoped_release>(),
        "trajan simulate: the problem file's robot and simulate sections (controller and robot overridable), "
        "tracking the trajectory, logged at the rate (default: the problem's sample_rate). CVODES failing is "
        "summary.succeeded False with its flag, not an exception");
  m.def("read_trajectory_csv", &read_trajectory_csv, py::arg("path"),
        "A trajectory CSV as trajan simulate reads it (cubic Hermite through q and qd at its rows)");

  py::class_<IdentificationSummary>(m, "IdentificationSummary")
      .def_property_readonly("succeeded",
                             [](const IdentificationSummary& s) { return s.termination == Termination::kSuccess; })
      .def_property_readonly("termination",
                             [](const IdentificationSummary& s) { return std::string(to_string(s.termination)); })
      .def_readonly("message", &IdentificationSummary::message)
      .def_readonly("iterations", &IdentificationSummary::iterations)
      .def_readonly("wall_time", &IdentificationSummary::wall_time)
      .def_readonly("condition_number", &IdentificationSummary::condition_number)
      .def_readonly("noise_sigma", &IdentificationSummary::noise_sigma)
      .def_readonly("residual_rms", &IdentificationSummary::residual_rms)
      .def_readonly("file_deviation", &IdentificationSummary::file_deviation);
  py::class_<IdentificationResult>(m, "IdentificationResult")
      .def_property_readonly("names", [](const IdentificationResult& r) { return r.base.names; },
                             "Each base parameter as a combination of the full set, e.g. 'Izz2 + 0.5*m2'")
      .def_readonly("beta", &IdentificationResult::beta)
      .def_readonly("beta_std", &IdentificationResult::beta_std)
      .def_readonly("excited", &IdentificationResult::excited)
      .def_readonly("offset", &IdentificationResult::offset)
      .def_readonly("offset_std", &IdentificationResult::offset_std)
      .def_readonly("parameters", &IdentificationResult::pi, "A physically consistent full set (Robot.parameters order)")
      .def_readonly("identified", &IdentificationResult::identified, "The nominal robot with the identified values")
      .def_readonly("summary", &IdentificationResult::summary);
  m.def(
      "predicted_torques",
      [](const Robot& nominal, const IdentificationResult& r, const Matrix& q, const Matrix& qd, const Matrix& qdd) {
        return predicted_torques(nominal, r.base, r.beta, {q, qd, qdd, Matrix::Zero(q.rows(), q.cols())}, r.offset);
      },
      py::arg("robot"), py::arg("result"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      "The estimate's torques along a motion (rows: samples), with the nominal robot the estimate came from");
  m.def(
      "identify",
      [](const Robot& nominal, const Matrix& q, const Matrix& qd, const Matrix& qdd, const Matrix& tau,
         const std::string& loss, double loss_scale, bool consistent, double prior, bool offset, bool armature) {
        IdentificationOptions o;
        if (loss == "huber") o.loss = IdentificationOptions::Loss::kHuber;
        else if (loss == "cauchy") o.loss = IdentificationOptions::Loss::kCauchy;
        else if (loss != "none") throw InvalidInput("loss '" + loss + "' is not none, huber or cauchy");
        o.loss_scale = loss_scale;
        o.physically_consistent = consistent;
        o.prior_weight = prior;
        o.torque_offset = offset;
        o.estimate_armature = armature;
        return identify(nominal, {q, qd, qdd, tau}, o);
      },
      py::arg("robot"), py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("tau"), py::arg("loss") = "none",
      py::arg("loss_scale") = 2.0, py::arg("consistent") = false, py::arg("prior") = 1e-6, py::arg("offset") = false,
      py::arg("armature") = true, py::call_guard<py::gil_scoped_release>(),
      "trajan identify on arrays (rows: samples): the base parameters by least squares (or a robust loss), or the "
      "physically consistent set (consistent=True); the nominal robot's values where the motion does not excite");
  m.def(
      "estimate_derivatives",
      [](const std::vector<double>& t, const Matrix& q, const Matrix& tau, double cutoff, int order, int decimate) {
        FilterOptions f;
        f.cutoff_hz = cutoff;
        f.order = order;
        f.decimate = decimate;
        const EstimatedStates e = estimate_derivatives(t, q, tau, f);
        return py::make_tuple(e.t, e.q, e.qd, e.qdd, e.tau);
      },
      py::arg("t"), py::arg("q"), py::arg("tau"), py::arg("cutoff") = 0.0, py::arg("order") = 4,
      py::arg("decimate") = 1,
      "qd and qdd of logged positions by a zero-phase Butterworth low-pass (tau filtered alike), as trajan identify "
      "does for a log without them: returns (t, q, qd, qdd, tau), the filter's edges trimmed");
}

}  // namespace trajan::python
