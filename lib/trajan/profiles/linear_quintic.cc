#include "trajan/profiles/linear_quintic.h"

#include <sstream>

#include "trajan/core/error.h"
#include "trajan/profiles/lfpb_via_points.h"

namespace trajan {
namespace {

// The peak of the smoothstep acceleration 6 dv / t_b (s - s^2) is 1.5 dv / t_b, against dv / t_b for a parabola.
constexpr double kPeakRatio = 1.5;

}  // namespace

PiecewisePolynomial linear_quintic_blends(const std::vector<double>& times, const std::vector<double>& q,
                                          double peak_acceleration) {
  const double ab = peak_acceleration / kPeakRatio;
  if (q.size() == 2) {
    // Plain LFPB is LFPB through the midpoint at half time: both segments then share one velocity, the blend there
    // has zero length, and the first and last blends are plain LFPB's ((5.1.6) with h / 2 over T / 2).
    return linear_quintic_blends({times[0], (times[0] + times[1]) / 2.0, times[1]}, {q[0], (q[0] + q[1]) / 2.0, q[1]},
                                 peak_acceleration);
  }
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
