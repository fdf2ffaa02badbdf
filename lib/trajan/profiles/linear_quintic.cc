#include "trajan/profiles/linear_quintic.h"

#include <sstream>

#include "trajan/core/error.h"
#include "trajan/profiles/lfpb_via_points.h"

namespace trajan {
namespace {

// The peak of the smoothstep acceleration 6 dv / t_b (s - s^2) is 1.5 dv / t_b, against dv / t_b for a parabola.
constexpr double kPeakRatio = 1.5;

}  // namespace

PiecewisePolynomial linear_quintic_blends(std::vector<double> times, std::vector<double> q,
                                          double peak_acceleration) {
  const double ab = peak_acceleration / kPeakRatio;
  through_midpoint(times, q);
  LfpbViaPointsPlan plan;
  try {
    plan = plan_lfpb_via_points(times, q, ab);
  } catch (const InvalidInput& e) {
    std::ostringstream m;
    m << e.what() << " (the quintic blends' peak acceleration " << peak_acceleration
      << " plans like LFPB's blend acceleration " << ab << ")";
    throw InvalidInput(m.str());
  }
  return lines_and_blends(times, q, plan, BlendShape::kQuintic);
}

}  // namespace trajan
