// Robots (DH YAML, URDF): kinematics and dynamics on numpy arrays.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/dynamics/coriolis_matrix.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/io/robot_file.h"
#include "trajan/robot/kinematics.h"

namespace trajan::python {
namespace {

namespace py = pybind11;
using Vector = Eigen::VectorXd;

// Every joint vector must have one entry per joint: a wrong length is an InvalidInput, never a crash.
void check(const Robot& r, const Vector& v, const char* name) {
  if (v.size() != r.num_joints()) {
    throw InvalidInput(std::string(name) + " has " + std::to_string(v.size()) + " entries; robot " + r.name + " has " +
                       std::to_string(r.num_joints()) + " joints");
  }
}

}  // namespace

void bind_robots(py::module_& m) {
  py::class_<Robot>(m, "Robot", "A serial manipulator: links, joints, inertia, friction, limits")
      .def_readonly("name", &Robot::name)
      .def_property_readonly("num_joints", &Robot::num_joints)
      .def_property_readonly("torque_limits",
                             [](const Robot& r) {
                               Vector l(r.num_joints());
                               for (int i = 0; i < r.num_joints(); ++i) l[i] = r.links[static_cast<std::size_t>(i)].torque_limit;
                               return l;
                             })
      .def_property_readonly("parameters", &parameter_vector,
                             "pi: 13 per link (m, m c, I about the link origin, viscous, Coulomb, armature)")
      .def(
          "inverse_dynamics",
          [](const Robot& r, const Vector& q, const Vector& qd, const Vector& qdd) {
            check(r, q, "q"), check(r, qd, "qd"), check(r, qdd, "qdd");
            return inverse_dynamics(r, q, qd, qdd);
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), "tau = M(q) qdd + C(q, qd) qd + N(q) + friction")
      .def(
          "mass_matrix",
          [](const Robot& r, const Vector& q) {
            check(r, q, "q");
            return mass_matrix(r, q);
          },
          py::arg("q"))
      .def(
          "coriolis_matrix",
          [](const Robot& r, const Vector& q, const Vector& qd) {
            check(r, q, "q"), check(r, qd, "qd");
            return coriolis_matrix(r, q, qd);
          },
          py::arg("q"), py::arg("qd"), "C(q, qd), with Mdot - 2 C skew-symmetric")
      .def(
          "gravity_torques",
          [](const Robot& r, const Vector& q) {
            check(r, q, "q");
            return gravity_torques(r, q);
          },
          py::arg("q"))
      .def(
          "forward_dynamics",
          [](const Robot& r, const Vector& q, const Vector& qd, const Vector& tau) {
            check(r, q, "q"), check(r, qd, "qd"), check(r, tau, "tau");
            return forward_dynamics(r, q, qd, tau);
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), "qdd = M^-1 (tau - C qd - N - friction)")
      .def(
          "forward_kinematics",
          [](const Robot& r, const Vector& q) {
            check(r, q, "q");
            return Eigen::Matrix4d(forward_kinematics(r, q).matrix());
          },
          py::arg("q"), "The tool frame in the base frame, a 4 x 4 homogeneous transform")
      .def(
          "jacobian",
          [](const Robot& r, const Vector& q) {
            check(r, q, "q");
            return geometric_jacobian(r, q);
          },
          py::arg("q"), "The geometric Jacobian (6 x n): rows 0-2 the tool origin's velocity, 3-5 the angular velocity")
      .def(
          "regressor",
          [](const Robot& r, const Vector& q, const Vector& qd, const Vector& qdd) {
            check(r, q, "q"), check(r, qd, "qd"), check(r, qdd, "qdd");
            return regressor(r, q, qd, qdd);
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), "Y(q, qd, qdd) with inverse_dynamics = Y parameters")
      .def("__repr__", [](const Robot& r) {
        return "<trajan.Robot '" + r.name + "', " + std::to_string(r.num_joints()) + " joints>";
      });
  m.def("load_robot", &io::load_robot, py::arg("path"), "A robot YAML (DH) or URDF file");
}

}  // namespace trajan::python
