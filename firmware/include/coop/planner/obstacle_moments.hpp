#pragma once
// The obstacle sums of one POI over every obstacle slot, for the law (5)-(6)
// or the smooth law: the pair weights s (W2 = s W_obs), their sum S, the
// weighted distance D = sum s d and E = sum s d^T Q_obs d (d = POI minus the
// closest obstacle point). Every slot is evaluated (an empty one has weight
// 0), so the work does not depend on the input.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "coop/planner/params.hpp"
#include "coop/planner/workspace.hpp"

namespace coop::detail {

/// Smoothstep h(x) = 3x^2 - 2x^3 on [0, 1], 0 below, 1 above (branch-free).
template <typename Scalar>
Scalar smoothstep(Scalar x) {
  x = std::min(std::max(x, Scalar(0)), Scalar(1));
  return x * x * (Scalar(3) - Scalar(2) * x);
}

/// The sum of a fixed-size array in a fixed pairwise order: the halves added
/// element by element, down to one (vectorises; the same order on every
/// target). By reference and always inlined: at -O2 a by-value copy was a
/// memcpy call per sum on the Cortex-M, and the call itself 4 % of its cycle.
template <typename Scalar, std::size_t N>
[[gnu::always_inline]] inline Scalar fixedSum(const std::array<Scalar, N>& a) {
  static_assert(N > 0 && (N & (N - 1)) == 0, "a power-of-two slot count");
  if constexpr (N == 1) {
    return a[0];
  } else {
    std::array<Scalar, N / 2> half;
    for (std::size_t n = 0; n < N / 2; ++n) half[n] = a[n] + a[n + N / 2];
    return fixedSum(half);
  }
}

template <typename Scalar>
struct ObstacleMoments {
  Scalar S = Scalar(0);                   ///< sum of the pair weights s
  Vec3<Scalar> D = Vec3<Scalar>::Zero();  ///< sum s d [m]
  Scalar E = Scalar(0);                   ///< sum s d^T Q_obs d
};

/// obstacleMoments over the first kSlots slots (a power of two, at most the
/// workspace's), the others left out.
template <std::size_t kSlots, typename Scalar, typename Model>
ObstacleMoments<Scalar> obstacleMomentsOver(
    const Params<Scalar, Model>& params, const PlannerWorkspace<Scalar, Model>& ws,
    const Vec3<Scalar>& x, typename PlannerWorkspace<Scalar, Model>::SlotArray& active_memory,
    int& switches) {
  static_assert(kSlots <= static_cast<std::size_t>(PlannerWorkspace<Scalar, Model>::kSlots),
                "a prefix of the slots");
  using Slots = std::array<Scalar, kSlots>;
  const Scalar* ox = ws.ox.data();
  const Scalar* oy = ws.oy.data();
  const Scalar* oz = ws.oz.data();
  const Scalar* ux = ws.ux.data();
  const Scalar* uy = ws.uy.data();
  const Scalar* uz = ws.uz.data();
  const Scalar* in_use = ws.in_use.data();
  Scalar* was_active = active_memory.data();
  // Element by element over the slots into small arrays (GCC vectorises
  // these loops); the sums follow in a fixed order (fixedSum).
  // d = p_j - closest obstacle point (for a line: remove the along-line part).
  Slots dx;
  Slots dy;
  Slots dz;
  Slots dist2;
  for (std::size_t n = 0; n < kSlots; ++n) {
    const Scalar rx = x.x() - ox[n];
    const Scalar ry = x.y() - oy[n];
    const Scalar rz = x.z() - oz[n];
    const Scalar along = rx * ux[n] + ry * uy[n] + rz * uz[n];
    dx[n] = rx - along * ux[n];
    dy[n] = ry - along * uy[n];
    dz[n] = rz - along * uz[n];
    dist2[n] = dx[n] * dx[n] + dy[n] * dy[n] + dz[n] * dz[n];
  }
  Slots s;
  if (params.obstacle_law == ObstacleLaw::kSmooth) {
    for (std::size_t n = 0; n < kSlots; ++n) {
      s[n] = in_use[n] * smoothstep((params.r_obs - std::sqrt(dist2[n])) / params.obstacle_band);
    }
  } else {
    const Scalar r2 = params.r_obs * params.r_obs;
    for (std::size_t n = 0; n < kSlots; ++n) s[n] = dist2[n] < r2 ? in_use[n] : Scalar(0);
  }
  Scalar changed = Scalar(0);
  for (std::size_t n = 0; n < kSlots; ++n) {
    const Scalar active = static_cast<Scalar>(s[n] > Scalar(0));
    changed += std::abs(active - was_active[n]);
    was_active[n] = active;
  }
  switches += static_cast<int>(changed);

  Slots sdx;
  Slots sdy;
  Slots sdz;
  for (std::size_t n = 0; n < kSlots; ++n) {
    sdx[n] = s[n] * dx[n];
    sdy[n] = s[n] * dy[n];
    sdz[n] = s[n] * dz[n];
  }
  ObstacleMoments<Scalar> m;
  m.S = fixedSum(s);
  m.D = Vec3<Scalar>(fixedSum(sdx), fixedSum(sdy), fixedSum(sdz));
  // E_j = sum s d^T Q_obs d: one sum when Q_obs = q I (the paper's scalar
  // gains; a per-call property of the parameters, not of the input), else the
  // second moment sum s d d^T.
  const Mat3<Scalar>& Q = ws.Q_obs;
  if (ws.q_obs_isotropic) {
    Slots sd2;
    for (std::size_t n = 0; n < kSlots; ++n) sd2[n] = s[n] * dist2[n];
    m.E = Q(0, 0) * fixedSum(sd2);
  } else {
    Slots e;
    for (std::size_t n = 0; n < kSlots; ++n) {
      e[n] = Q(0, 0) * sdx[n] * dx[n] + Q(1, 1) * sdy[n] * dy[n] + Q(2, 2) * sdz[n] * dz[n] +
             Scalar(2) *
                 (Q(0, 1) * sdx[n] * dy[n] + Q(0, 2) * sdx[n] * dz[n] + Q(1, 2) * sdy[n] * dz[n]);
    }
    m.E = fixedSum(e);
  }
  return m;
}

/// The sums for the POI at x (base frame). `active_memory` holds, per slot,
/// 1 where the pair's weight was > 0 in the previous step; it is updated, and
/// the number of slots that changed is added to `switches`.
template <typename Scalar, typename Model>
ObstacleMoments<Scalar> obstacleMoments(
    const Params<Scalar, Model>& params, const PlannerWorkspace<Scalar, Model>& ws,
    const Vec3<Scalar>& x, typename PlannerWorkspace<Scalar, Model>::SlotArray& active_memory,
    int& switches) {
  constexpr auto kSlots = static_cast<std::size_t>(PlannerWorkspace<Scalar, Model>::kSlots);
  // No slot to visit (no obstacle, and the call need not cost the same for
  // every input): every sum is zero, and no weight was or is active.
  if (ws.visited_slots == 0) return ObstacleMoments<Scalar>{};
#if !defined(COOP_PLANNER_COMPACT)
  // Where the work need not be fixed the live slots come first (prepare):
  // the shortest power-of-two prefix that holds them gives the same sums.
  // The slots after it are empty and add exact zeros, and fixedSum's order
  // over a prefix of half the slots is its order over all of them with
  // those zeros left out. Not in the flash-constrained builds.
  const auto visited = static_cast<std::size_t>(ws.visited_slots);
  if (visited <= kSlots / 4) {
    return obstacleMomentsOver<kSlots / 4>(params, ws, x, active_memory, switches);
  }
  if (visited <= kSlots / 2) {
    return obstacleMomentsOver<kSlots / 2>(params, ws, x, active_memory, switches);
  }
#endif
  return obstacleMomentsOver<kSlots>(params, ws, x, active_memory, switches);
}

}  // namespace coop::detail
