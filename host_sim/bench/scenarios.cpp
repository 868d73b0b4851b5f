#include "scenarios.hpp"

#include <array>
#include <cmath>
#include <random>

namespace coop::bench {

Vec3<double> poiWorld(const RobotSetup<double>& robot, const JointVector<double>& q, Poi poi) {
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  return robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, poi));
}

namespace {

Scenario<double> paperBaseScenario(const std::string& name) {
  std::array<RobotSetup<double>, kMaxRobots> robots{};
  Transform<double> w_T_obj;
  paperTeam<double>(2, robots, w_T_obj);
  Scenario<double> s;
  s.name = name;
  s.robot = robots[0];
  s.q_now = Params<double>::readyPose();
  s.w_T_goal = w_T_obj;
  s.w_T_goal.p += Vec3<double>(0.10, 0.05, -0.05);
  s.w_T_goal.R = expSO3(Vec3<double>(0.0, 0.0, 0.2)) * w_T_obj.R;
  return s;
}

void push(Scenario<double>& s, const Obstacle<double>& o) {
  if (s.obstacles.push(o) != Status::kOk) s.obstacles.clear();  // capacity is 8: cannot happen
}

}  // namespace

std::vector<Scenario<double>> paperScenarios() {
  Scenario<double> free = paperBaseScenario("paper");
  Scenario<double> obs = paperBaseScenario("paper_obstacles");
  const Vec3<double> elbow = poiWorld(obs.robot, obs.q_now, Poi::kElbow);
  const Vec3<double> wrist = poiWorld(obs.robot, obs.q_now, Poi::kWrist);
  push(obs, Obstacle<double>::point(elbow + Vec3<double>(0.15, 0.10, 0.05)));
  push(obs, Obstacle<double>::line(wrist + Vec3<double>(0.10, -0.15, 0.0), Vec3<double>::UnitZ()));
  return {free, obs};
}

std::vector<Scenario<double>> icountScenarios() {
  std::vector<Scenario<double>> all = paperScenarios();
  Scenario<double> every = paperBaseScenario("obstacles_everywhere");
  for (const Poi poi : kAllPois) {
    const Vec3<double> p = poiWorld(every.robot, every.q_now, poi);
    push(every, Obstacle<double>::point(p + Vec3<double>(0.12, 0.05, 0.08)));
    push(every, Obstacle<double>::line(p + Vec3<double>(-0.05, 0.15, 0.0), Vec3<double>::UnitZ()));
  }
  all.push_back(every);

  Scenario<double> limits = paperBaseScenario("near_limits");
  for (int i = 0; i < PandaModel::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // Alternate ends, 0.02 rad inside the limit: every joint starts in the limit band.
    limits.q_now(i) = (i % 2 == 0) ? PandaModel::kQMax[k] - 0.02 : PandaModel::kQMin[k] + 0.02;
  }
  all.push_back(limits);

  Scenario<double> singular = paperBaseScenario("near_singularity");
  // Arm stretched (joint 4 at its upper limit, joint 6 at 0): J_obj loses rank.
  singular.q_now << 0.0, 0.0, 0.0, -0.0698, 0.0, 0.0, 0.7854;
  KinematicsData<double> kin;
  forwardKinematics(kin, singular.q_now);
  singular.w_T_goal = singular.robot.w_T_b * objectPose(kin, singular.robot.ee_T_obj);
  singular.w_T_goal.p += Vec3<double>(0.0, 0.0, 0.05);  // push further out along the arm
  all.push_back(singular);
  return all;
}

std::vector<Scenario<double>> randomInputs(std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> obstacles(0, 8);
  std::uniform_int_distribution<int> poi_pick(0, kPoiCount - 1);
  const Scenario<double> base = paperScenarios()[0];
  std::vector<Scenario<double>> out;
  out.reserve(count);
  for (std::size_t n = 0; n < count; ++n) {
    Scenario<double> s = base;
    s.name = "random_" + std::to_string(n);
    for (int i = 0; i < PandaModel::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.q_now(i) = PandaModel::kQMin[k] +
                   (PandaModel::kQMax[k] - PandaModel::kQMin[k]) * (0.5 + 0.5 * unit(rng));
    }
    KinematicsData<double> kin;
    forwardKinematics(kin, s.q_now);
    s.w_T_goal = s.robot.w_T_b * objectPose(kin, s.robot.ee_T_obj);
    s.w_T_goal.p += 0.1 * Vec3<double>(unit(rng), unit(rng), unit(rng)) / std::sqrt(3.0);
    s.w_T_goal.R =
        expSO3(Vec3<double>(0.3 * Vec3<double>(unit(rng), unit(rng), unit(rng)) / std::sqrt(3.0))) *
        s.w_T_goal.R;
    const int count_obs = obstacles(rng);
    for (int o = 0; o < count_obs; ++o) {
      const Vec3<double> p =
          poiWorld(s.robot, s.q_now, kAllPois[static_cast<std::size_t>(poi_pick(rng))]) +
          0.4 * Vec3<double>(unit(rng), unit(rng), unit(rng)) / std::sqrt(3.0);
      const Obstacle<double> ob =
          (o % 2 == 0) ? Obstacle<double>::point(p)
                       : Obstacle<double>::line(p, Vec3<double>(unit(rng), unit(rng), 1.0));
      (void)s.obstacles.push(ob);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace coop::bench
