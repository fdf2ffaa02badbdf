// Ipopt (interior point, MUMPS for the linear systems) behind the Nlp interface: Newton steps on the exact Hessian
// of the Lagrangian where the transcription gives it, L-BFGS otherwise.

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <chrono>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "trajan/core/interruption.h"
#include "trajan/optimise/nlp.h"

namespace trajan::optimise {
namespace {

using Ipopt::Index;
using Ipopt::Number;

Eigen::VectorXd to_vector(Index n, const Number* x) { return Eigen::Map<const Eigen::VectorXd>(x, n); }

class IpoptAdapter : public Ipopt::TNLP {
 public:
  IpoptAdapter(const Nlp& nlp, const NlpOptions& options)
      : nlp_(nlp),
        options_(options),
        structure_(nlp.jacobian_structure()),
        hessian_structure_(nlp.hessian_structure()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac_g = static_cast<Index>(structure_.size());
    nnz_h_lag = static_cast<Index>(hessian_structure_.size());
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd lo, hi, glo, ghi;
    nlp_.variable_bounds(lo, hi);
    nlp_.constraint_bounds(glo, ghi);
    constexpr double kInf = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::max(lo[i], -kInf);
      x_u[i] = std::min(hi[i], kInf);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = std::max(glo[i], -kInf);
      g_u[i] = std::min(ghi[i], kInf);
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    const Eigen::VectorXd x0 = nlp_.initial_point();
    for (Index i = 0; i < n; ++i) x[i] = x0[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = nlp_.objective(to_vector(n, x));
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const Eigen::VectorXd g = nlp_.objective_gradient(to_vector(n, x));
    for (Index i = 0; i < n; ++i) grad[i] = g[i];
    return g.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::VectorXd values = nlp_.constraints(to_vector(n, x));
    for (Index i = 0; i < m; ++i) g[i] = values[i];
    return values.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < nele; ++k) {
        rows[k] = structure_[k].first;
        cols[k] = structure_[k].second;
      }
      return true;
    }
    const Eigen::VectorXd v = nlp_.jacobian_values(to_vector(n, x));
    for (Index k = 0; k < nele; ++k) values[k] = v[k];
    return v.allFinite();
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool, Index nele,
              Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < nele; ++k) {
        rows[k] = hessian_structure_[static_cast<std::size_t>(k)].first;
        cols[k] = hessian_structure_[static_cast<std::size_t>(k)].second;
      }
      return true;
    }
    const Eigen::VectorXd v = nlp_.hessian_values(to_vector(n, x), obj_factor, to_vector(m, lambda));
    for (Index k = 0; k < nele; ++k) values[k] = v[k];
    return v.allFinite();
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution_ = to_vector(n, x);
    objective_ = obj;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (options_.on_iteration) options_.on_iteration(iter, obj_value, inf_pr);
    return !stop_requested();  // false: Ipopt stops with User_Requested_Stop
  }

  Eigen::VectorXd solution_;
  double objective_ = std::numeric_limits<double>::quiet_NaN();

 private:
  const Nlp& nlp_;
  const NlpOptions& options_;
  std::vector<std::pair<int, int>> structure_;
  std::vector<std::pair<int, int>> hessian_structure_;
};

// Ipopt's ApplicationReturnStatus by its own name (IpReturnCodes_inc.h).
const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

Termination termination_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: return Termination::kSuccess;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::Search_Direction_Becomes_Too_Small: return Termination::kNoConvergence;
    default: return Termination::kFailure;
  }
}

}  // namespace

NlpResult solve_with_ipopt(const Nlp& nlp, const NlpOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  bool accepted = o.SetIntegerValue("print_level", 0) && o.SetStringValue("sb", "yes") &&  // no banner
                  o.SetStringValue("linear_solver", "mumps") &&
                  // MUMPS's default workspace (10 x its estimate) is allocated at every factorisation; Ipopt
                  // enlarges it on demand.
                  o.SetIntegerValue("mumps_mem_percent", 10) && o.SetIntegerValue("max_iter", options.max_iterations) &&
                  o.SetNumericValue("max_cpu_time", options.max_seconds) &&
                  o.SetNumericValue("tol", options.tolerance) &&
                  o.SetNumericValue("constr_viol_tol", options.constraint_tolerance) &&
                  // It also stops after 15 consecutive iterates within 1e-7 (its acceptable level).
                  o.SetNumericValue("acceptable_tol", 1e-7) && o.SetIntegerValue("acceptable_iter", 15) &&
                  // Bounds are exact (phase durations >= 0, velocity limits): no relaxation.
                  o.SetNumericValue("bound_relax_factor", 0.0) && o.SetStringValue("honor_original_bounds", "yes");
  if (options.adaptive_barrier) accepted = accepted && o.SetStringValue("mu_strategy", "adaptive");
  if (options.diagonal_scaling) {
    accepted = accepted && o.SetIntegerValue("mumps_scaling", 1) && o.SetIntegerValue("mumps_pivot_order", 2);
  }
  if (nlp.hessian_structure().empty()) accepted = accepted && o.SetStringValue("hessian_approximation", "limited-memory");
  // An option Ipopt refuses (a typo, a type mismatch) is a bug here: fail loudly rather than run with defaults.
  if (!accepted) throw std::logic_error("Ipopt refused one of trajan's options");
  NlpResult result;
  // No options file: Ipopt would otherwise read ./ipopt.opt, and a stray file would change results unseen.
  std::istringstream no_options_file;
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
    result.status = "Ipopt_Initialize_Failed";
    return result;
  }
  Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(nlp, options);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  result.status = status_name(status);
  result.termination = termination_of(status);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  result.x = adapter->solution_.size() == nlp.num_variables() ? adapter->solution_ : nlp.initial_point();
  result.objective = nlp.objective(result.x);
  result.max_violation = max_violation(nlp, result.x);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace trajan::optimise
