#pragma once
// The fast LocalOptim's chord exit (early exit only, host builds): its last
// step solved with the previous iteration's Hessian, which spares a last
// Newton iteration its Hessian and its trial.

#include "coop/planner/modified_newton.hpp"

namespace coop::detail {

/// With early exit (kFastExitStepRatio, fast_solver.hpp), an iteration after a full Newton
/// step p on a positive definite H that was at most this times the exit step
/// (kFastExitStepRatio * early_exit_qdot) long first solves with that
/// previous H: where this chord step c is shorter than the exit step and
/// its estimated error is below early_exit_qdot [rad], c is taken and the
/// call ends, without the Hessian and the trial of a last Newton iteration.
/// The estimate: c's error is |H^-1 dH| |c| for H's change dH over p, and
/// Newton's contraction |c| / |p| is about half |H^-1 dH|, so the error is
/// about 2 |c|^2 / |p|. Measured: in the bench's random scenario 1 a chord
/// step of 8.5e-6 rad after one of 4.0e-4 ended 3.7e-7 rad from the full
/// run's result (the estimate: 3.6e-7, so it is no longer taken there);
/// without the estimate, one of 999 random robots (coop-convergence seed
/// 13) ended 1.2e-6 rad off (CONVERGENCE.md (s)).
template <typename Scalar>
inline constexpr Scalar kFastChordReach = Scalar(100);

/// The chord exit's state across LocalOptim's iterations.
template <typename Scalar, int N>
class ChordExit {
 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;

#if !defined(COOP_PLANNER_COMPACT)
  /// exit_step: the longest chord step that may end the call [rad];
  /// tolerance: the largest estimated error it may end with [rad]. The
  /// factorisation is the identity's until the first newtonStep: read only
  /// once ready_, but GCC cannot tell.
  ChordExit(Scalar exit_step, Scalar tolerance) : exit_step_(exit_step), tolerance_(tolerance) {
    ldl_.setIdentity();
  }

  /// This iteration's (modified) Newton step H^-1 b (modifiedNewtonSolve),
  /// whose factorisation is kept for the next iteration's chord step.
  Vector newtonStep(const Eigen::Matrix<Scalar, N, N>& H, const Vector& b, bool& modified) {
    modified = ldl_.factor(H);
    return ldl_.solve(b);
  }

  /// After the iteration: whether the next may solve with that
  /// factorisation, where this one took a full Newton step on a positive
  /// definite H (`eligible`) of at most kFastChordReach times the exit step
  /// (`length`).
  void keep(bool eligible, Scalar length) {
    ready_ = eligible && length < kFastChordReach<Scalar> * exit_step_;
    previous_ = length;
  }

  /// At the start of an iteration, before newtonStep: whether the chord
  /// step for the residual b (then in `step`) ends the call: shorter than
  /// the exit step, with an estimated error below the tolerance.
  bool ends(const Vector& b, Vector& step) const {
    if (!ready_) return false;
    step = ldl_.solve(b);
    const Scalar length = step.cwiseAbs().maxCoeff();
    return step.allFinite() && length < exit_step_ &&
           Scalar(2) * length * length < tolerance_ * previous_;
  }

 private:
  ModifiedLdl<Scalar, N> ldl_;
  Scalar exit_step_;
  Scalar tolerance_;
  Scalar previous_ = Scalar(0);
  bool ready_ = false;
#else
  // The Cortex-M images run the fixed work: no chord exit, and no stack for it.
  ChordExit(Scalar, Scalar) {}
  Vector newtonStep(const Eigen::Matrix<Scalar, N, N>& H, const Vector& b, bool& modified) {
    return modifiedNewtonSolve<Scalar, N>(H, b, modified);
  }
  void keep(bool, Scalar) {}
  bool ends(const Vector&, Vector&) const { return false; }
#endif
};

}  // namespace coop::detail
