#include "nlopt_peer.hpp"

#include <nlopt.hpp>
#include <stdexcept>
#include <vector>

namespace coop::bench {

namespace {

struct Context {
  const PotentialProblem* problem;
  int evaluations;
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  ++ctx->evaluations;
  const JointVector<double> q = Eigen::Map<const JointVector<double>>(x.data());
  if (grad.empty()) return potential(*ctx->problem, q, nullptr);
  JointVector<double> g;
  const double value = potential(*ctx->problem, q, &g);
  Eigen::Map<JointVector<double>>(grad.data()) = g;
  return value;
}

nlopt::algorithm algorithmFromName(const std::string& name) {
  if (name == "LD_SLSQP") return nlopt::LD_SLSQP;
  if (name == "LD_LBFGS") return nlopt::LD_LBFGS;
  if (name == "LN_BOBYQA") return nlopt::LN_BOBYQA;
  if (name == "LN_COBYLA") return nlopt::LN_COBYLA;
  throw std::invalid_argument("unknown NLopt algorithm " + name);
}

}  // namespace

NloptRun nloptMinimise(const PotentialProblem& problem, const std::string& algorithm,
                       const JointVector<double>& q_now, double xtol_abs) {
  const unsigned n = PandaModel::kDof;
  nlopt::opt opt(algorithmFromName(algorithm), n);
  std::vector<double> lo(n), hi(n), x(n);
  for (unsigned i = 0; i < n; ++i) {
    lo[i] = PandaModel::kQMin[i];
    hi[i] = PandaModel::kQMax[i];
    x[i] = std::min(std::max(q_now(static_cast<int>(i)), lo[i]), hi[i]);
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  Context ctx{&problem, 0};
  opt.set_min_objective(objective, &ctx);
  opt.set_xtol_abs(xtol_abs);
  opt.set_maxeval(200000);
  if (algorithm == "LD_LBFGS") opt.set_vector_storage(10);  // PITFALLS: default memsets
  NloptRun run;
  double value = 0.0;
  try {
    run.result = static_cast<int>(opt.optimize(x, value));
  } catch (const nlopt::roundoff_limited&) {
    run.result = static_cast<int>(nlopt::ROUNDOFF_LIMITED);  // x holds the best point
  }
  run.q = Eigen::Map<const JointVector<double>>(x.data());
  run.evaluations = ctx.evaluations;
  return run;
}

}  // namespace coop::bench
