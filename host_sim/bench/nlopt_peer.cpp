#include "nlopt_peer.hpp"

#include <nlopt.hpp>
#include <stdexcept>
#include <vector>

#include "group_problem.hpp"

namespace coop::bench {

namespace {

struct Context {
  const PotentialProblem* problem;
  PeerTracker* tracker;
  nlopt::opt* opt;
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const JointVector<double> q = Eigen::Map<const JointVector<double>>(x.data());
  ctx->tracker->see(q);
  if (ctx->tracker->shouldStop()) ctx->opt->force_stop();
  if (grad.empty()) return potential(*ctx->problem, q, nullptr);
  JointVector<double> g;
  const double value = potential(*ctx->problem, q, &g);
  Eigen::Map<JointVector<double>>(grad.data()) = g;
  return value;
}

// Eq. (11): result = c(q), gradient row-major m x n = dc/dq.
void constraint(unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* gradient,
                void* data) {
  const auto* ctx = static_cast<const Context*>(data);
  const JointVector<double> q = Eigen::Map<const JointVector<double>>(x);
  Jacobian<double> J;
  Eigen::Map<Vec6<double>>{result} = poseConstraint(*ctx->problem, q, gradient ? &J : nullptr);
  if (gradient != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 6, PandaModel::kDof, Eigen::RowMajor>>{gradient} = J;
  }
}

nlopt::algorithm algorithmFromName(const std::string& name) {
  if (name == "LD_SLSQP") return nlopt::LD_SLSQP;
  if (name == "LD_LBFGS") return nlopt::LD_LBFGS;
  if (name == "LN_BOBYQA") return nlopt::LN_BOBYQA;
  if (name == "LN_COBYLA") return nlopt::LN_COBYLA;
  throw std::invalid_argument("unknown NLopt algorithm " + name);
}

/// Bounds, tolerances and the start; `configure` adds the objective and constraints.
template <typename Configure>
PeerRun run(nlopt::algorithm algorithm, const JointVector<double>& q_now, const PeerStop& stop,
            Configure&& configure) {
  const unsigned n = PandaModel::kDof;
  nlopt::opt opt(algorithm, n);
  std::vector<double> lo(n), hi(n), x(n);
  for (unsigned i = 0; i < n; ++i) {
    lo[i] = PandaModel::kQMin[i];
    hi[i] = PandaModel::kQMax[i];
    x[i] = std::min(std::max(q_now(static_cast<int>(i)), lo[i]), hi[i]);
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  PeerTracker tracker(stop);
  configure(opt, tracker);
  opt.set_xtol_abs(1e-12);
  opt.set_maxeval(kNloptMaxEvaluations);
  if (algorithm == nlopt::LD_LBFGS) opt.set_vector_storage(10);  // PITFALLS: default memsets
  double value = 0.0;
  int result = 0;
  try {
    result = static_cast<int>(opt.optimize(x, value));
  } catch (const nlopt::roundoff_limited&) {
    result = static_cast<int>(nlopt::ROUNDOFF_LIMITED);  // x holds the best point
  } catch (const nlopt::forced_stop&) {
    result = static_cast<int>(nlopt::FORCED_STOP);  // the protocol's stop
  }
  return tracker.finish(Eigen::Map<const JointVector<double>>(x.data()), result);
}

}  // namespace

PeerRun nloptMinimise(const PotentialProblem& problem, const std::string& algorithm,
                      const JointVector<double>& q_now, const PeerStop& stop) {
  Context ctx{&problem, nullptr, nullptr};
  return run(algorithmFromName(algorithm), q_now, stop, [&](nlopt::opt& opt, PeerTracker& tracker) {
    ctx = Context{&problem, &tracker, &opt};
    opt.set_min_objective(objective, &ctx);
  });
}

PeerRun nloptGroupSlsqp(const PotentialProblem& problem, const JointVector<double>& q_now,
                        const PeerStop& stop) {
  Context ctx{&problem, nullptr, nullptr};
  return run(nlopt::LD_SLSQP, q_now, stop, [&](nlopt::opt& opt, PeerTracker& tracker) {
    ctx = Context{&problem, &tracker, &opt};
    opt.set_min_objective(objective, &ctx);
    opt.add_equality_mconstraint(constraint, &ctx, std::vector<double>(6, 1e-12));
  });
}

}  // namespace coop::bench
