#include "run_meter.hpp"

#include <algorithm>
#include <cmath>

namespace coop::sim {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

RunMeter::RunMeter(const World& world, const TeamLayout& layout)
    : layout_(&layout), tube_ref_(tubeInHand1(world)) {}

std::vector<Vec3<double>> RunMeter::tubeInHand1(const World& world) const {
  std::vector<Vec3<double>> nodes = world.tubeNodes();
  const Transform<double> hand1 = world.tcp(0).inverse();
  for (Vec3<double>& p : nodes) p = hand1.act(p);
  return nodes;
}

const StepSample& RunMeter::measure(const World& world) {
  StepSample& s = sample_;
  const Transform<double> root = world.objectRoot();
  if (world.robotCount() >= 2) {
    hands_.clear();
    for (int r = 0; r < world.robotCount(); ++r) hands_.push_back(world.graspWrench(r));
    s.load = internalLoad(hands_, root.R);
  }
  s.contacts = world.stickContacts();
  s.stick = world.stick();
  s.min_stick_distance_m = 1e9;
  for (int r = 0; r < world.robotCount(); ++r)
    for (const Poi p : kAllPois) {
      // The stick's axis is along world y.
      const Vec3<double> x = world.poi(r, p);
      s.min_stick_distance_m =
          std::min(s.min_stick_distance_m, std::hypot(x.x() - s.stick.x(), x.z() - s.stick.z()));
    }
  s.deformation_mm = 0.0;
  if (!tube_ref_.empty()) {
    const std::vector<Vec3<double>> nodes = tubeInHand1(world);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      s.deformation_mm = std::max(s.deformation_mm, (nodes[i] - tube_ref_[i]).norm() * 1e3);
  }
  s.w_T_obj = root;
  if (layout_->object == ObjectKind::kTube) {
    s.w_T_obj = world.tcp(0) * layout_->robots[0].ee_T_obj;
    s.w_T_obj.p = 0.5 * (s.w_T_obj.p + (world.tcp(1) * layout_->robots[1].ee_T_obj).p);
  }
  s.pose_error_m = (layout_->w_T_obj.p - s.w_T_obj.p).norm();
  const Mat3<double> R = layout_->w_T_obj.R * s.w_T_obj.R.transpose();
  s.pose_error_rad = std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));

  const double m = s.load.moment.norm();
  stats_.peak_tension_n = std::max(stats_.peak_tension_n, std::abs(s.load.tension));
  stats_.peak_moment_nm = std::max(stats_.peak_moment_nm, m);
  sum_t2_ += s.load.tension * s.load.tension;
  sum_m2_ += m * m;
  ++samples_;
  if (s.contacts > 0) ++stats_.contact_steps;
  stats_.min_stick_distance_m = std::min(stats_.min_stick_distance_m, s.min_stick_distance_m);
  stats_.peak_deformation_mm = std::max(stats_.peak_deformation_mm, s.deformation_mm);
  stats_.max_pose_error_mm = std::max(stats_.max_pose_error_mm, s.pose_error_m * 1e3);
  stats_.final_pose_error_mm = s.pose_error_m * 1e3;
  for (int r = 0; r < world.robotCount(); ++r) {
    const JointVector<double> v = world.qdot(r);
    const auto i = static_cast<std::size_t>(r);
    const std::array<double, 7>& limit =
        qdotMax(i < layout_->models.size() ? layout_->models[i] : ArmModel::kPanda);
    for (int k = 0; k < 7; ++k)
      stats_.max_joint_speed_ratio = std::max(stats_.max_joint_speed_ratio,
                                              std::abs(v(k)) / limit[static_cast<std::size_t>(k)]);
  }
  return s;
}

void RunMeter::countCycle(node::CycleMode mode) {
  switch (mode) {
    case node::CycleMode::kAgreed:
      ++stats_.cycles_agreed;
      break;
    case node::CycleMode::kLate:
      ++stats_.cycles_late;
      break;
    case node::CycleMode::kHolding:
      ++stats_.cycles_holding;
      break;
    case node::CycleMode::kWaiting:
    case node::CycleMode::kPlannerError:
      ++stats_.cycles_waiting;
      break;
  }
}

RunStats RunMeter::stats(const std::string& mode, double duration_s, double wall_s) const {
  RunStats s = stats_;
  s.mode = mode;
  s.duration_s = duration_s;
  const double n = static_cast<double>(std::max(1L, samples_));
  s.rms_tension_n = std::sqrt(sum_t2_ / n);
  s.rms_moment_nm = std::sqrt(sum_m2_ / n);
  s.plan_ms_median = median(plan_ms_);
  s.plan_ms_max = plan_ms_.empty() ? 0.0 : *std::max_element(plan_ms_.begin(), plan_ms_.end());
  s.real_time_factor = duration_s / std::max(1e-9, wall_s);
  return s;
}

}  // namespace coop::sim
