#pragma once
// The Panda as an orocos KDL chain, built from the same modified-DH table with
// KDL::Frame::DH_Craig1989 (host-only reference peer; KDL allocates). Shared by
// the KDL agreement test and the KDL peer of coop-bench.
//
// Segments: 1..7 the joints (segment k's tip = DH frame k), 8 the Franka Hand
// TCP, 9 the object frame (ee_T_obj). So JntToCart(q, f, 4) is the elbow,
// (q, f, 7) the wrist, (q, f, 8) the TCP, (q, f) the object.

#include <kdl/chain.hpp>

#include "coop/kinematics.hpp"

namespace coop::test {

inline constexpr int kKdlElbowSegment = PandaModel::kElbowFrame;
inline constexpr int kKdlWristSegment = PandaModel::kWristFrame;
inline constexpr int kKdlTcpSegment = PandaModel::kDof + 1;

// Craig's T_i = RotX(alpha) TransX(a) RotZ(theta) TransZ(d) = F0 RotZ(theta) TransZ(d):
// a joint about F0's z through F0's origin, then the DH frame at theta = 0.
inline KDL::Chain pandaChain(const Transform<double>& ee_T_obj) {
  KDL::Chain chain;
  for (const DhRow& dh : PandaModel::kDh) {
    const KDL::Frame f0 = KDL::Frame::DH_Craig1989(dh.a, dh.alpha, 0.0, 0.0);
    chain.addSegment(KDL::Segment(KDL::Joint("", f0.p, f0.M.UnitZ(), KDL::Joint::RotAxis),
                                  KDL::Frame::DH_Craig1989(dh.a, dh.alpha, dh.d, 0.0)));
  }
  chain.addSegment(KDL::Segment(
      KDL::Joint(KDL::Joint::None),
      KDL::Frame(KDL::Rotation::RotZ(PandaModel::kHandYaw),
                 KDL::Vector(0, 0, PandaModel::kFlangeOffset + PandaModel::kHandOffset))));
  const auto& R = ee_T_obj.R;
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::None),
                   KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                                            R(2, 0), R(2, 1), R(2, 2)),
                              KDL::Vector(ee_T_obj.p.x(), ee_T_obj.p.y(), ee_T_obj.p.z()))));
  return chain;
}

}  // namespace coop::test
