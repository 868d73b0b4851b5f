#include "ceres_peer.hpp"

#include <ceres/ceres.h>

namespace coop::bench {

namespace {

class PotentialFunction final : public ceres::FirstOrderFunction {
 public:
  PotentialFunction(const PotentialProblem& problem, PeerTracker& tracker)
      : problem_(problem), tracker_(tracker) {}
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    const JointVector<double> q = Eigen::Map<const JointVector<double>>(x);
    tracker_.see(q);
    JointVector<double> g;
    *cost = potential(problem_, q, gradient != nullptr ? &g : nullptr);
    if (gradient != nullptr) Eigen::Map<JointVector<double>>{gradient} = g;
    return true;
  }
  int NumParameters() const override { return PandaModel::kDof; }

 private:
  const PotentialProblem& problem_;
  PeerTracker& tracker_;
};

// Ceres cannot stop inside an evaluation: it stops after the iteration that
// evaluated the first point within the tolerance.
class StopAtHit final : public ceres::IterationCallback {
 public:
  explicit StopAtHit(const PeerTracker& tracker) : tracker_(tracker) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return tracker_.shouldStop() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  const PeerTracker& tracker_;
};

}  // namespace

PeerRun ceresMinimise(const PotentialProblem& problem, CeresDirection direction,
                      const JointVector<double>& q_now, const PeerStop& stop) {
  PeerTracker tracker(stop);
  ceres::GradientProblem gp(new PotentialFunction(problem, tracker));  // takes ownership
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type =
      direction == CeresDirection::kBfgs ? ceres::BFGS : ceres::LBFGS;
  options.max_num_iterations = 10000;
  options.function_tolerance = 0.0;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  StopAtHit callback(tracker);
  options.callbacks.push_back(&callback);
  JointVector<double> x = q_now;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, gp, x.data(), &summary);
  return tracker.finish(x, static_cast<int>(summary.termination_type));
}

}  // namespace coop::bench
