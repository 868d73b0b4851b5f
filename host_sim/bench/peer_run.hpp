#pragma once
// The accuracy protocol shared by every peer (issue 18): all start from the
// same q and count as done at the first evaluated point within `tolerance`
// rad (max-abs over the joints) of the reference, coop's long Euler run.
// Every objective evaluation goes through PeerTracker::see, which counts it,
// remembers the first point within the tolerance and how far any point left
// the joint limits; with stop_at_hit the peer stops there, at the earliest
// moment its API allows (NLopt: that evaluation, force_stop; Ceres and Ipopt:
// the iteration callback of that iteration).

#include <algorithm>
#include <limits>

#include "coop/planner.hpp"

namespace coop::bench {

/// When a peer stops: its own tolerances, or at the reference.
struct PeerStop {
  const JointVector<double>* reference = nullptr;  ///< null: no tracking
  double tolerance = 1e-6;                         ///< [rad], max-abs over joints
  bool stop_at_hit = false;                        ///< stop at the first point within it
};

/// What one peer run did.
struct PeerRun {
  JointVector<double> q = JointVector<double>::Zero();  ///< the point it returned
  int evaluations = 0;                                  ///< objective evaluations in total
  int hit_evaluations = -1;  ///< evaluations up to the first point within the tolerance
  double closest = std::numeric_limits<double>::infinity();  ///< min distance seen [rad]
  double limit_excess = 0;  ///< max over evaluated points of the distance beyond a limit [rad]
  int status = 0;           ///< the library's own status code
  bool reached() const { return hit_evaluations >= 0; }
};

class PeerTracker {
 public:
  explicit PeerTracker(const PeerStop& stop) : stop_(stop) {}

  /// Records one evaluation at q.
  void see(const JointVector<double>& q) {
    ++run_.evaluations;
    for (int i = 0; i < PandaModel::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      run_.limit_excess =
          std::max({run_.limit_excess, PandaModel::kQMin[k] - q(i), q(i) - PandaModel::kQMax[k]});
    }
    if (stop_.reference == nullptr) return;
    const double d = (q - *stop_.reference).cwiseAbs().maxCoeff();
    run_.closest = std::min(run_.closest, d);
    if (d < stop_.tolerance && !run_.reached()) {
      run_.hit_evaluations = run_.evaluations;
      hit_q_ = q;
    }
  }
  bool shouldStop() const { return stop_.stop_at_hit && run_.reached(); }

  /// The run, with q = the first point within the tolerance when stopped there.
  PeerRun finish(const JointVector<double>& q_final, int status) {
    run_.q = shouldStop() ? hit_q_ : q_final;
    run_.status = status;
    return run_;
  }

 private:
  PeerStop stop_;
  PeerRun run_;
  JointVector<double> hit_q_ = JointVector<double>::Zero();
};

}  // namespace coop::bench
