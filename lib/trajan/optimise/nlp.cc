#include "trajan/optimise/nlp.h"

#include <algorithm>

#include "trajan/core/error.h"

namespace trajan::optimise {

NlpResult solve(const Nlp& nlp, const NlpOptions& options) {
  if (options.backend == "ipopt") return solve_with_ipopt(nlp, options);
  if (options.backend == "nlopt") return solve_with_nlopt(nlp, options);
  throw InvalidInput("solver '" + options.backend + "' is not one of ipopt, nlopt (nlopt:slsqp, nlopt:mma, nlopt:ccsaq)");
}

double max_violation(const Nlp& nlp, const Eigen::VectorXd& x) {
  Eigen::VectorXd lo, hi, glo, ghi;
  nlp.variable_bounds(lo, hi);
  nlp.constraint_bounds(glo, ghi);
  const Eigen::VectorXd g = nlp.constraints(x);
  double worst = 0.0;
  for (int i = 0; i < x.size(); ++i) worst = std::max({worst, lo[i] - x[i], x[i] - hi[i]});
  for (int i = 0; i < g.size(); ++i) worst = std::max({worst, glo[i] - g[i], g[i] - ghi[i]});
  return worst;
}

}  // namespace trajan::optimise
