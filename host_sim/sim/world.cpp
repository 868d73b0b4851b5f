#include "world.hpp"

#include <cmath>
#include <limits>

#include "sim_error.hpp"

namespace coop::sim {

namespace {

Vec3<double> vec3(const mjtNum* v) { return Vec3<double>(v[0], v[1], v[2]); }

Mat3<double> mat3(const mjtNum* m) {
  Mat3<double> R;
  R << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return R;
}

}  // namespace

World::World(const std::string& mjcf_path, const TeamLayout& layout) {
  char error[1000] = "";
  model_ = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof error);
  if (model_ == nullptr) throw SimError("MuJoCo refused the model " + mjcf_path + ": " + error);
  data_ = mj_makeData(model_);
  if (data_ == nullptr) {
    mj_deleteModel(model_);
    throw SimError("MuJoCo could not allocate the data of " + mjcf_path);
  }
  arms_.resize(layout.robots.size());
  for (std::size_t r = 0; r < arms_.size(); ++r) {
    Arm& arm = arms_[r];
    const std::string n = "r" + std::to_string(r + 1) + "_";
    for (int k = 0; k < 7; ++k) {
      const int j = id(mjOBJ_JOINT, n + "j" + std::to_string(k + 1));
      arm.qpos[static_cast<std::size_t>(k)] = model_->jnt_qposadr[j];
      arm.dof[static_cast<std::size_t>(k)] = model_->jnt_dofadr[j];
      data_->qpos[model_->jnt_qposadr[j]] = layout.q_start.at(r)(k);
    }
    arm.site_elbow = id(mjOBJ_SITE, n + "elbow");
    arm.site_wrist = id(mjOBJ_SITE, n + "wrist");
    arm.site_tcp = id(mjOBJ_SITE, n + "tcp");
    arm.site_object = id(mjOBJ_SITE, n + "object");
    if (layout.object != ObjectKind::kNone)
      arm.weld = id(mjOBJ_EQUALITY, "grasp" + std::to_string(r + 1));
  }
  if (layout.object != ObjectKind::kNone) {
    object_body_ = id(mjOBJ_BODY, "object");
    object_dof_ = model_->jnt_dofadr[id(mjOBJ_JOINT, "object_free")];
  }
  stick_mocap_ = model_->body_mocapid[id(mjOBJ_BODY, "stick")];
  stick_geom_ = id(mjOBJ_GEOM, "stick");
  stick_radius_ = model_->geom_size[3 * stick_geom_];
  if (layout.object == ObjectKind::kTube)
    for (int i = 0; i < layout.tube.segments; ++i)
      tube_sites_.push_back(id(mjOBJ_SITE, "tube_node" + std::to_string(i)));
  mj_forward(model_, data_);
}

World::~World() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

int World::id(int type, const std::string& name) const {
  const int i = mj_name2id(model_, type, name.c_str());
  if (i < 0) throw SimError("the model has no element named " + name);
  return i;
}

void World::placeArm(int robot, const JointVector<double>& q) {
  const Arm& arm = arms_[static_cast<std::size_t>(robot)];
  for (int k = 0; k < 7; ++k) {
    data_->qpos[arm.qpos[static_cast<std::size_t>(k)]] = q(k);
    data_->qvel[arm.dof[static_cast<std::size_t>(k)]] = 0.0;
  }
  mj_kinematics(model_, data_);
}

JointVector<double> World::q(int robot) const {
  JointVector<double> q;
  const Arm& arm = arms_[static_cast<std::size_t>(robot)];
  for (int k = 0; k < 7; ++k) q(k) = data_->qpos[arm.qpos[static_cast<std::size_t>(k)]];
  return q;
}

JointVector<double> World::qdot(int robot) const {
  JointVector<double> v;
  const Arm& arm = arms_[static_cast<std::size_t>(robot)];
  for (int k = 0; k < 7; ++k) v(k) = data_->qvel[arm.dof[static_cast<std::size_t>(k)]];
  return v;
}

JointVector<double> World::armBias(int robot) const {
  JointVector<double> b;
  const Arm& arm = arms_[static_cast<std::size_t>(robot)];
  for (int k = 0; k < 7; ++k) b(k) = data_->qfrc_bias[arm.dof[static_cast<std::size_t>(k)]];
  return b;
}

void World::stepBegin() { mj_step1(model_, data_); }

void World::setTorque(int robot, const JointVector<double>& tau) {
  const Arm& arm = arms_[static_cast<std::size_t>(robot)];
  for (int k = 0; k < 7; ++k) data_->qfrc_applied[arm.dof[static_cast<std::size_t>(k)]] = tau(k);
}

void World::stepEnd() { mj_step2(model_, data_); }

void World::setStick(const Vec3<double>& p) {
  mjtNum* at = data_->mocap_pos + 3 * stick_mocap_;
  at[0] = p.x();
  at[1] = p.y();
  at[2] = p.z();
}

Vec3<double> World::stick() const { return vec3(data_->mocap_pos + 3 * stick_mocap_); }

Vec3<double> World::poi(int robot, Poi which) const {
  const Arm& arm = arms_[static_cast<std::size_t>(robot)];
  int site = arm.site_object;
  if (which == Poi::kGripper) site = arm.site_tcp;
  if (which == Poi::kWrist) site = arm.site_wrist;
  if (which == Poi::kElbow) site = arm.site_elbow;
  return vec3(data_->site_xpos + 3 * site);
}

Transform<double> World::tcp(int robot) const {
  const int site = arms_[static_cast<std::size_t>(robot)].site_tcp;
  Transform<double> T;
  T.p = vec3(data_->site_xpos + 3 * site);
  T.R = mat3(data_->site_xmat + 9 * site);
  return T;
}

Transform<double> World::objectRoot() const {
  Transform<double> T;
  if (object_body_ < 0) return T;
  T.p = vec3(data_->xpos + 3 * object_body_);
  T.R = mat3(data_->xmat + 9 * object_body_);
  return T;
}

Wrench World::graspWrench(int robot) const {
  const int weld = arms_[static_cast<std::size_t>(robot)].weld;
  const int nv = model_->nv;
  if (weld < 0) return Wrench{};
  // g = J^T f over this weld's rows, on the object root's free joint: the
  // first three are the world force, the last three the moment about the
  // root's origin in the root's frame (MuJoCo's free-joint coordinates).
  std::array<double, 6> g{};
  for (int i = 0; i < data_->nefc; ++i) {
    if (data_->efc_type[i] != mjCNSTR_EQUALITY || data_->efc_id[i] != weld) continue;
    const mjtNum* row = data_->efc_J + static_cast<std::ptrdiff_t>(i) * nv;
    for (int k = 0; k < 6; ++k)
      g[static_cast<std::size_t>(k)] += row[object_dof_ + k] * data_->efc_force[i];
  }
  const Transform<double> root = objectRoot();
  Wrench w;
  w.force = Vec3<double>(g[0], g[1], g[2]);
  const Vec3<double> moment_at_root = root.R * Vec3<double>(g[3], g[4], g[5]);
  w.at = tcp(robot).p;
  w.moment = moment_at_root - (w.at - root.p).cross(w.force);
  return w;
}

int World::stickContacts() const {
  int n = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.geom1 == stick_geom_ || c.geom2 == stick_geom_) ++n;
  }
  return n;
}

std::vector<Vec3<double>> World::tubeNodes() const {
  std::vector<Vec3<double>> out;
  out.reserve(tube_sites_.size());
  for (const int s : tube_sites_) out.push_back(vec3(data_->site_xpos + 3 * s));
  return out;
}

double World::castRay(const Vec3<double>& p, const Vec3<double>& dir) const {
  const mjtNum pnt[3] = {p.x(), p.y(), p.z()};
  const mjtNum v[3] = {dir.x(), dir.y(), dir.z()};
  int geom = -1;
  const mjtNum d = mj_ray(model_, data_, pnt, v, nullptr, 1, -1, &geom);
  return d < 0 ? std::numeric_limits<double>::infinity() : d;
}

}  // namespace coop::sim
