#pragma once
// A model (PandaModel, Iiwa14Model, ...) as an orocos KDL chain, built from
// the same modified-DH table with KDL::Frame::DH_Craig1989 (host-only reference
// peer; KDL allocates). Shared by the KDL agreement test and the KDL peer of
// coop-bench.
//
// Segments: 1..kDof the joints (segment k's tip = DH frame k), kDof + 1 the
// TCP, kDof + 2 the object frame (ee_T_obj). So JntToCart(q, f, kElbowFrame)
// is the elbow, (q, f, kWristFrame) the wrist, (q, f, kDof + 1) the TCP,
// (q, f) the object.

#include <kdl/chain.hpp>

#include "coop/kinematics.hpp"

namespace coop::test {

template <typename Model = PandaModel>
inline constexpr int kKdlElbowSegment = Model::kElbowFrame;
template <typename Model = PandaModel>
inline constexpr int kKdlWristSegment = Model::kWristFrame;
template <typename Model = PandaModel>
inline constexpr int kKdlTcpSegment = Model::kDof + 1;

// Craig's T_i = RotX(alpha) TransX(a) RotZ(theta) TransZ(d) = F0 RotZ(theta) TransZ(d):
// a joint about F0's z through F0's origin, then the DH frame at theta = 0.
template <typename Model = PandaModel>
KDL::Chain modelChain(const Transform<double>& ee_T_obj) {
  KDL::Chain chain;
  for (const DhRow& dh : Model::kDh) {
    const KDL::Frame f0 = KDL::Frame::DH_Craig1989(dh.a, dh.alpha, 0.0, 0.0);
    chain.addSegment(KDL::Segment(KDL::Joint("", f0.p, f0.M.UnitZ(), KDL::Joint::RotAxis),
                                  KDL::Frame::DH_Craig1989(dh.a, dh.alpha, dh.d, 0.0)));
  }
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::None),
                   KDL::Frame(KDL::Rotation::RotZ(Model::kHandYaw),
                              KDL::Vector(0, 0, Model::kFlangeOffset + Model::kHandOffset))));
  const auto& R = ee_T_obj.R;
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::None),
                   KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                                            R(2, 0), R(2, 1), R(2, 2)),
                              KDL::Vector(ee_T_obj.p.x(), ee_T_obj.p.y(), ee_T_obj.p.z()))));
  return chain;
}

}  // namespace coop::test
