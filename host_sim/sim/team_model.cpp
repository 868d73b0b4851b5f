#include "team_model.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "arm_traits.hpp"
#include "coop/planner/agreement.hpp"
#include "coop/planner/paper_setup.hpp"

namespace coop::sim {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string vec(const Vec3<double>& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string quat(const Mat3<double>& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

/// pos="..." quat="..." of a pose.
std::string poseAttributes(const Transform<double>& T) {
  return "pos=\"" + vec(T.p) + "\" quat=\"" + quat(T.R) + "\"";
}

/// <inertial> of a body whose parameters are given in frame F, for a body
/// frame B with F_T_B (the hand: parameters in the flange frame, body = TCP).
std::string inertial(const LinkInertial& link, const Transform<double>& F_T_B) {
  Mat3<double> I_f;
  I_f << link.inertia[0], link.inertia[3], link.inertia[4],  //
      link.inertia[3], link.inertia[1], link.inertia[5],     //
      link.inertia[4], link.inertia[5], link.inertia[2];
  const Mat3<double> I_b = F_T_B.R.transpose() * I_f * F_T_B.R;
  const Vec3<double> com_b =
      F_T_B.inverse().act(Vec3<double>(link.com[0], link.com[1], link.com[2]));
  return "<inertial pos=\"" + vec(com_b) + "\" mass=\"" + num(link.mass) + "\" fullinertia=\"" +
         num(I_b(0, 0)) + " " + num(I_b(1, 1)) + " " + num(I_b(2, 2)) + " " + num(I_b(0, 1)) + " " +
         num(I_b(0, 2)) + " " + num(I_b(1, 2)) + "\"/>\n";
}

/// Contact classes: the stick (type 1, affinity 2) touches robots and the
/// object (type 2, affinity 1); those never touch one another.
constexpr const char* kBodyContact = "contype=\"2\" conaffinity=\"1\"";
constexpr const char* kStickContact = "contype=\"1\" conaffinity=\"2\"";

std::string capsule(const Vec3<double>& from, const Vec3<double>& to, double radius,
                    const char* rgba) {
  if ((to - from).norm() < 1e-9) {
    return "<geom type=\"sphere\" pos=\"" + vec(from) + "\" size=\"" + num(radius) + "\" " +
           kBodyContact + " rgba=\"" + rgba + "\"/>\n";
  }
  return "<geom type=\"capsule\" fromto=\"" + vec(from) + " " + vec(to) + "\" size=\"" +
         num(radius) + "\" " + kBodyContact + " rgba=\"" + rgba + "\"/>\n";
}

/// DH row i's fixed part RotX(alpha) TransX(a) TransZ(d): frame i in frame i-1 at theta = 0.
Transform<double> dhFixed(const DhRow& row) {
  Transform<double> T;
  T.R = rotX<double>(row.alpha);
  T.p = Vec3<double>(row.a, -row.d * row.sin_alpha, row.d * row.cos_alpha);
  return T;
}

template <typename Model>
void appendArm(std::ostringstream& x, int r, const TeamLayout& layout) {
  using Traits = ArmTraits<Model>;
  const RobotSetup<double>& robot = layout.robots[static_cast<std::size_t>(r - 1)];
  const std::string n = "r" + std::to_string(r) + "_";
  const char* rgba = r % 2 == 1 ? "0.9 0.9 0.92 1" : "0.85 0.88 0.95 1";
  if (!std::is_same_v<Model, PandaModel>) rgba = "0.95 0.55 0.15 1";  // KUKA orange
  const double radius = layout.link_radius * Traits::kLinkRadiusScale;
  x << "<body name=\"" << n << "base\" " << poseAttributes(robot.w_T_b) << ">\n";
  x << capsule(Vec3<double>::Zero(), dhFixed(Model::kDh[0]).p, radius, rgba);
  for (int k = 1; k <= Model::kDof; ++k) {
    const auto i = static_cast<std::size_t>(k - 1);
    x << "<body name=\"" << n << "link" << k << "\" " << poseAttributes(dhFixed(Model::kDh[i]))
      << ">\n";
    x << inertial(Traits::kLinks[i], Transform<double>::identity());
    x << "<joint name=\"" << n << "j" << k
      << "\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"" << num(Model::kQMin[i]) << " "
      << num(Model::kQMax[i]) << "\" damping=\"" << num(kJointDamping) << "\" armature=\""
      << num(kJointArmature) << "\"/>\n";
    const Vec3<double> next =
        k < Model::kDof ? dhFixed(Model::kDh[i + 1]).p : Vec3<double>(0, 0, Model::kFlangeOffset);
    x << capsule(Vec3<double>::Zero(), next, radius * (k <= 4 ? 1.0 : 0.85), rgba);
    if (k == Model::kElbowFrame) x << "<site name=\"" << n << "elbow\" size=\"0.01\"/>\n";
    if (k == Model::kWristFrame) x << "<site name=\"" << n << "wrist\" size=\"0.01\"/>\n";
  }
  // The hand's body frame is the TCP; its inertial parameters are given in the flange frame.
  const Transform<double> f7_T_tcp = lastFrameToTcp<double, Model>();
  Transform<double> flange_T_tcp = f7_T_tcp;
  flange_T_tcp.p.z() -= Model::kFlangeOffset;
  x << "<body name=\"" << n << "hand\" " << poseAttributes(f7_T_tcp) << ">\n";
  x << inertial(Traits::kHand, flange_T_tcp);
  x << capsule(Vec3<double>(0, 0, -Model::kHandOffset), Vec3<double>(0, 0, -0.02),
               layout.hand_radius, "0.3 0.3 0.3 1");
  x << "<site name=\"" << n << "tcp\" size=\"0.01\"/>\n";
  x << "<site name=\"" << n << "object\" " << poseAttributes(robot.ee_T_obj)
    << " size=\"0.01\"/>\n";
  x << "</body>\n";
  for (int k = 0; k < Model::kDof; ++k) x << "</body>\n";
  x << "</body>\n";
}

ArmModel modelOf(const TeamLayout& layout, std::size_t r) {
  return r < layout.models.size() ? layout.models[r] : ArmModel::kPanda;
}

template <typename Model>
Transform<double> readyTcp() {
  JointVector<double, Model> q;
  for (int i = 0; i < Model::kDof; ++i) q(i) = Model::kQReady[static_cast<std::size_t>(i)];
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  return kin.tcp;
}

template <typename Model>
JointVector<double> readyPose() {
  JointVector<double> q;
  for (int i = 0; i < Model::kDof; ++i) q(i) = Model::kQReady[static_cast<std::size_t>(i)];
  return q;
}

/// The grasp points in the object frame.
Vec3<double> graspInObject(const TeamLayout& layout, std::size_t r) {
  return layout.robots[r].ee_T_obj.inverse().p;
}

/// Three or more grasps: one bar of the stud's section and density from the
/// centre to 0.05 m beyond each grasp (the stud's own margin beyond its
/// grasps), all in one rigid body.
void appendStar(std::ostringstream& x, const TeamLayout& layout) {
  const StudSpec& s = layout.stud;
  const double kg_per_m = s.mass / s.length;
  for (std::size_t r = 0; r < layout.robots.size(); ++r) {
    const Vec3<double> g = graspInObject(layout, r);
    const Vec3<double> end = g + 0.05 * g.normalized();
    x << "<geom name=\"stud" << r + 1 << "\" type=\"box\" size=\"" << num(end.norm() / 2) << " "
      << num(s.width / 2) << " " << num(s.height / 2) << "\" pos=\"" << vec(end / 2) << "\" quat=\""
      << quat(rotZ<double>(std::atan2(end.y(), end.x()))) << "\" mass=\""
      << num(kg_per_m * end.norm()) << "\" " << kBodyContact << " rgba=\"0.55 0.57 0.6 1\"/>\n";
  }
}

void appendStud(std::ostringstream& x, const TeamLayout& layout) {
  const StudSpec& s = layout.stud;
  x << "<body name=\"object\" " << poseAttributes(layout.w_T_obj) << ">\n";
  x << "<freejoint name=\"object_free\"/>\n";
  if (layout.robots.size() == 2) {
    x << "<geom name=\"stud\" type=\"box\" size=\"" << num(s.length / 2) << " " << num(s.width / 2)
      << " " << num(s.height / 2) << "\" mass=\"" << num(s.mass) << "\" " << kBodyContact
      << " rgba=\"0.55 0.57 0.6 1\"/>\n";
  } else {
    appendStar(x, layout);
  }
  x << "</body>\n";
}

/// The tube's segment frames: x along the grasp line, from grasp 1.
Transform<double> tubeRoot(const TeamLayout& layout) {
  const Vec3<double> p1 = graspInObject(layout, 0);
  const Vec3<double> p2 = graspInObject(layout, 1);
  const Vec3<double> e = (p2 - p1).normalized();
  Vec3<double> z = Vec3<double>::UnitZ() - e.z() * e;
  if (z.norm() < 1e-6) z = Vec3<double>::UnitY() - e.y() * e;
  z.normalize();
  Transform<double> obj_T_root;
  obj_T_root.R.col(0) = e;
  obj_T_root.R.col(2) = z;
  obj_T_root.R.col(1) = z.cross(e);
  obj_T_root.p = p1;
  return layout.w_T_obj * obj_T_root;
}

double tubeSegmentLength(const TeamLayout& layout) {
  return (graspInObject(layout, 1) - graspInObject(layout, 0)).norm() / layout.tube.segments;
}

void appendTube(std::ostringstream& x, const TeamLayout& layout) {
  const TubeSpec& t = layout.tube;
  const double len = tubeSegmentLength(layout);
  const std::string seg_mass = num(t.mass / t.segments);
  const std::string bend = "stiffness=\"" + num(t.bend_stiffness) + "\" damping=\"" +
                           num(t.bend_damping) + "\" armature=\"0.0005\"";
  const std::string stretch = "stiffness=\"" + num(t.stretch_stiffness) + "\" damping=\"" +
                              num(t.stretch_damping) + "\" armature=\"0.01\"";
  for (int i = 0; i < t.segments; ++i) {
    const std::string name = i == 0 ? "object" : "tube" + std::to_string(i);
    if (i == 0) {
      x << "<body name=\"object\" " << poseAttributes(tubeRoot(layout)) << ">\n";
      x << "<freejoint name=\"object_free\"/>\n";
    } else {
      x << "<body name=\"" << name << "\" pos=\"" << num(len) << " 0 0\">\n";
      x << "<joint name=\"" << name << "_bend_y\" type=\"hinge\" axis=\"0 1 0\" " << bend << "/>\n";
      x << "<joint name=\"" << name << "_bend_z\" type=\"hinge\" axis=\"0 0 1\" " << bend << "/>\n";
      x << "<joint name=\"" << name << "_stretch\" type=\"slide\" axis=\"1 0 0\" " << stretch
        << "/>\n";
    }
    x << "<geom type=\"capsule\" fromto=\"0 0 0 " << num(len) << " 0 0\" size=\"" << num(t.radius)
      << "\" mass=\"" << seg_mass << "\" " << kBodyContact << " rgba=\"0.9 0.45 0.1 1\"/>\n";
    x << "<site name=\"tube_node" << i << "\" size=\"0.005\"/>\n";
  }
  for (int i = 0; i < t.segments; ++i) x << "</body>\n";
}

/// The body each robot's weld holds, and that body's pose at the start.
std::string graspBody(const TeamLayout& layout, std::size_t r, Transform<double>& w_T_body) {
  if (layout.object == ObjectKind::kStud) {
    w_T_body = layout.w_T_obj;
    return "object";
  }
  w_T_body = tubeRoot(layout);
  if (r == 0) return "object";
  const int last = layout.tube.segments - 1;
  w_T_body.p += w_T_body.R.col(0) * (tubeSegmentLength(layout) * last);
  return "tube" + std::to_string(last);
}

}  // namespace

const char* toString(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kStud:
      return "stud";
    case ObjectKind::kTube:
      return "tube";
    case ObjectKind::kNone:
      break;
  }
  return "none";
}

TeamLayout paperLayout(ObjectKind object) {
  return teamLayout({ArmModel::kPanda, ArmModel::kPanda}, object);
}

TeamLayout teamLayout(const std::vector<ArmModel>& team, ObjectKind object) {
  if (team.size() < 2 || team.size() > kMaxRobots)
    throw std::invalid_argument("a team has 2 to " + std::to_string(kMaxRobots) + " robots");
  TeamLayout layout;
  const int count = static_cast<int>(team.size());
  std::array<RobotSetup<double>, kMaxRobots> pandas{};
  paperTeam<double>(count, pandas, layout.w_T_obj);
  layout.robots.assign(pandas.begin(), pandas.begin() + count);
  layout.models = team;
  layout.object = object;
  const Transform<double> panda_tcp = readyTcp<PandaModel>();
  for (std::size_t r = 0; r < team.size(); ++r) {
    if (team[r] == ArmModel::kPanda) {
      layout.q_start.push_back(readyPose<PandaModel>());
      continue;
    }
    layout.q_start.push_back(readyPose<Iiwa14Model>());
    // The same grasp point and facing, the base where this arm's TCP reaches it.
    RobotSetup<double>& robot = layout.robots[r];
    const Transform<double> tcp = readyTcp<Iiwa14Model>();
    const Vec3<double> grasp = robot.w_T_b.act(panda_tcp.p);
    robot.w_T_b.p = grasp - robot.w_T_b.R * tcp.p;
    robot.ee_T_obj = (robot.w_T_b * tcp).inverse() * layout.w_T_obj;
  }
  return layout;
}

Transform<double> startTcp(const TeamLayout& layout, std::size_t robot) {
  const JointVector<double>& q = layout.q_start[robot];
  if (modelOf(layout, robot) == ArmModel::kIiwa14) {
    KinematicsData<double, Iiwa14Model> kin;
    forwardKinematics(kin, JointVector<double, Iiwa14Model>(q));
    return kin.tcp;
  }
  KinematicsData<double, PandaModel> kin;
  forwardKinematics(kin, JointVector<double, PandaModel>(q));
  return kin.tcp;
}

std::string teamMjcf(const TeamLayout& layout) {
  if (layout.robots.empty()) throw std::invalid_argument("the team has no robots");
  if (layout.q_start.size() != layout.robots.size())
    throw std::invalid_argument("every robot needs its start pose");
  if (layout.object == ObjectKind::kTube && layout.robots.size() != 2)
    throw std::invalid_argument("the elastic tube is held by exactly two robots");
  std::ostringstream x;
  x << "<mujoco model=\"coop team\">\n"
    << "<compiler angle=\"radian\"/>\n"
    << "<option timestep=\"0.001\" integrator=\"Euler\" jacobian=\"dense\" gravity=\"0 0 "
       "-9.81\"/>\n"
    << "<size njmax=\"600\" nconmax=\"120\"/>\n"
    << "<worldbody>\n"
    << "<geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" contype=\"0\" conaffinity=\"0\" "
       "rgba=\"0.8 0.8 0.75 1\"/>\n";
  for (std::size_t r = 1; r <= layout.robots.size(); ++r) {
    if (modelOf(layout, r - 1) == ArmModel::kIiwa14)
      appendArm<Iiwa14Model>(x, static_cast<int>(r), layout);
    else
      appendArm<PandaModel>(x, static_cast<int>(r), layout);
  }
  if (layout.object == ObjectKind::kStud) appendStud(x, layout);
  if (layout.object == ObjectKind::kTube) appendTube(x, layout);
  x << "<body name=\"stick\" mocap=\"true\" pos=\"0.478 0 2.5\">\n"
    << "<geom name=\"stick\" type=\"capsule\" fromto=\"0 " << num(-layout.stick_length / 2)
    << " 0 0 " << num(layout.stick_length / 2) << " 0\" size=\"" << num(layout.stick_radius)
    << "\" " << kStickContact << " rgba=\"0.55 0.35 0.15 1\"/>\n"
    << "</body>\n"
    << "</worldbody>\n<equality>\n";
  for (std::size_t r = 0; r < layout.robots.size() && layout.object != ObjectKind::kNone; ++r) {
    Transform<double> w_T_body;
    const std::string body = graspBody(layout, r, w_T_body);
    const Transform<double> w_T_ee = layout.robots[r].w_T_b * startTcp(layout, r);
    const Transform<double> ee_T_body = w_T_ee.inverse() * w_T_body;
    x << "<weld name=\"grasp" << r + 1 << "\" body1=\"r" << r + 1 << "_hand\" body2=\"" << body
      << "\" relpose=\"" << vec(ee_T_body.p) << " " << quat(ee_T_body.R) << "\" solref=\""
      << num(layout.weld_timeconst) << " 1\"/>\n";
  }
  x << "</equality>\n</mujoco>\n";
  return x.str();
}

}  // namespace coop::sim
