#include "trajan/core/joint_limits.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {

JointLimits JointLimits::unlimited(int num_joints) {
  const double inf = std::numeric_limits<double>::infinity();
  return {Eigen::VectorXd::Constant(num_joints, inf), Eigen::VectorXd::Constant(num_joints, inf),
          Eigen::VectorXd::Constant(num_joints, inf)};
}

std::string not_positive_message(const std::string& quantity, int joint_index, double value) {
  std::ostringstream m;
  m << quantity << " " << value << " of joint " << joint_index + 1 << " must be positive";
  return m.str();
}

void JointLimits::validate(int num_joints) const {
  const std::pair<const char*, const Eigen::VectorXd*> all[] = {
      {"velocity limit", &velocity}, {"acceleration limit", &acceleration}, {"jerk limit", &jerk}};
  for (const auto& [name, values] : all) {
    if (values->size() != num_joints) {
      std::ostringstream m;
      m << name << " has " << values->size() << " entries for " << num_joints << " joints";
      throw InvalidInput(m.str());
    }
    for (int i = 0; i < num_joints; ++i) {
      const double limit = (*values)[i];
      if (!(limit > 0.0)) throw InvalidInput(not_positive_message(name, i, limit));
      // A finite limit beyond 1e12 is no limit a motor has, and its squares and cubes overflow: write .inf.
      if (std::isfinite(limit) && limit > 1e12) {
        std::ostringstream m;
        m << name << " " << limit << " of joint " << i + 1 << " is beyond 1e12; give .inf for no limit";
        throw InvalidInput(m.str());
      }
    }
  }
}

}  // namespace trajan
