#include "coop/laser/scene.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coop/cli/strict_json.hpp"
#include "coop/laser/error.hpp"

namespace coop::laser {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * Scan::kPiD;

struct P2 {
  double x, y;
};

/// Ray from the origin along unit d against a circle (centre c, radius r).
double rayCircle(P2 d, P2 c, double r) {
  const double b = d.x * c.x + d.y * c.y;
  const double cc = c.x * c.x + c.y * c.y - r * r;
  if (cc <= 0.0) return kInf;  // the sensor is inside: ignore
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  const double t = b - std::sqrt(disc);
  return t > 0.0 ? t : kInf;
}

/// Ray from the origin along unit d against the segment a-b.
double raySegment(P2 d, P2 a, P2 b) {
  const P2 e{b.x - a.x, b.y - a.y};
  const double den = d.x * e.y - d.y * e.x;  // cross(d, e)
  if (std::fabs(den) < 1e-12) return kInf;
  const double t = (a.x * e.y - a.y * e.x) / den;  // cross(a, e) / cross(d, e)
  const double u = (a.x * d.y - a.y * d.x) / den;  // cross(a, d) / cross(d, e)
  if (t <= 0.0 || u < 0.0 || u > 1.0) return kInf;
  return t;
}

P2 toPlane(const Transform<double>& s_T_w, const Vec3d& w) {
  const Vec3d s = s_T_w.act(w);
  return P2{s.x(), s.y()};
}

Vec3d vec3(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw LaserError("scene: expected [x, y, z]");
  return Vec3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

}  // namespace

Vec3d Stick::positionAt(double t) const {
  if (period_s <= 0.0) return from;
  const double s = 0.5 * (1.0 - std::cos(kTwoPi * (t + phase_s) / period_s));
  return from + (to - from) * s;
}

Vec3d Stick::velocityAt(double t) const {
  if (period_s <= 0.0) return Vec3d::Zero();
  const double w = kTwoPi / period_s;
  return (to - from) * (0.5 * w * std::sin(w * (t + phase_s)));
}

std::vector<RobotBody> Scene::paperRobots() {
  // Panda ready pose (q = [0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4]), gripper down;
  // elbow = frame 4 origin, wrist = frame 7 origin (DESIGN.md).
  RobotBody r1{{Vec3d(0.0, 0.0, 0.0), Vec3d(-0.165, 0.0, 0.615), Vec3d(0.307, 0.0, 0.697),
                Vec3d(0.307, 0.0, 0.487), Vec3d(0.478, 0.0, 0.487)}};
  RobotBody r2{{Vec3d(0.956, 0.0, 0.0), Vec3d(1.121, 0.0, 0.615), Vec3d(0.649, 0.0, 0.697),
                Vec3d(0.649, 0.0, 0.487), Vec3d(0.478, 0.0, 0.487)}};
  return {r1, r2};
}

Scene Scene::paperDefault() {
  Scene s;
  s.robots = paperRobots();
  s.walls = {Wall{Vec3d(-1.0, 0.0, 0.0), Vec3d(2.0, 0.0, 0.0)},   // table top
             Wall{Vec3d(-0.8, 0.0, 0.0), Vec3d(-0.8, 0.0, 2.0)},  // wall behind robot 1
             Wall{Vec3d(1.8, 0.0, 0.0), Vec3d(1.8, 0.0, 2.0)}};   // wall behind robot 2
  Stick stick;
  stick.from = Vec3d(0.15, 0.0, 0.85);
  stick.to = Vec3d(0.80, 0.0, 0.85);
  stick.period_s = 12.0;
  stick.appear_s = 1.0;
  s.sticks = {stick};
  return s;
}

Scene Scene::fromJson(const std::string& text) {
  Scene s = paperDefault();
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object()) throw LaserError("scene: top level must be an object");
    // A misspelt key is an error, not a silent default (coop::cli::unknownKey).
    const auto strict = [](const nlohmann::json& o, const std::string& path,
                           std::initializer_list<const char*> known) {
      const std::string key = coop::cli::unknownKey(o, path, known);
      if (!key.empty()) throw LaserError("scene: " + key + ": unknown key");
    };
    strict(j, "", {"mount", "robot_radius", "noise_m", "seed", "sticks", "walls", "robots"});
    if (j.contains("mount")) strict(j.at("mount"), "mount", {"origin", "forward", "normal"});
    if (j.contains("mount")) {
      const auto& m = j.at("mount");
      s.mount =
          ScanMount::fromAxes(vec3(m.at("origin")), vec3(m.at("forward")), vec3(m.at("normal")));
    }
    s.robot_radius = j.value("robot_radius", s.robot_radius);
    s.noise_m = j.value("noise_m", s.noise_m);
    s.seed = j.value("seed", s.seed);
    if (j.contains("sticks")) {
      s.sticks.clear();
      std::size_t index = 0;
      for (const auto& js : j.at("sticks")) {
        strict(js, "sticks[" + std::to_string(index++) + "]",
               {"at", "from", "to", "radius", "period_s", "phase_s", "appear_s", "vanish_s"});
        Stick st;
        st.from = vec3(js.contains("at") ? js.at("at") : js.at("from"));
        st.to = js.contains("to") ? vec3(js.at("to")) : st.from;
        st.radius = js.value("radius", st.radius);
        st.period_s = js.value("period_s", 0.0);
        st.phase_s = js.value("phase_s", 0.0);
        st.appear_s = js.value("appear_s", 0.0);
        st.vanish_s = js.value("vanish_s", -1.0);
        s.sticks.push_back(st);
      }
    }
    if (j.contains("walls")) {
      s.walls.clear();
      for (const auto& jw : j.at("walls")) s.walls.push_back(Wall{vec3(jw.at(0)), vec3(jw.at(1))});
    }
    if (j.contains("robots")) {
      s.robots.clear();
      for (const auto& jr : j.at("robots")) {
        RobotBody body;
        for (const auto& p : jr) body.pois.push_back(vec3(p));
        if (body.pois.size() < 2) throw LaserError("scene: a robot needs >= 2 points");
        s.robots.push_back(body);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw LaserError(std::string("scene: ") + e.what());
  }
  return s;
}

Scene Scene::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LaserError("scene: cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return fromJson(ss.str());
}

PlaneGeometry Scene::planeGeometry(double t) const {
  const Transform<double> s_T_w = mount.w_T_s.inverse();
  PlaneGeometry g;
  for (const Stick& st : sticks) {
    if (!st.presentAt(t)) continue;
    const P2 c = toPlane(s_T_w, st.positionAt(t));
    g.circles.push_back({c.x, c.y, st.radius});
  }
  for (const Wall& w : walls) {
    const P2 a = toPlane(s_T_w, w.a), b = toPlane(s_T_w, w.b);
    g.segments.push_back({a.x, a.y, b.x, b.y});
  }
  // A capsule's outline: its two end circles and its two sides.
  for (const RobotBody& body : robots) {
    for (std::size_t i = 0; i + 1 < body.pois.size(); ++i) {
      const P2 a = toPlane(s_T_w, body.pois[i]);
      const P2 b = toPlane(s_T_w, body.pois[i + 1]);
      g.circles.push_back({a.x, a.y, robot_radius});
      g.circles.push_back({b.x, b.y, robot_radius});
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      if (len < 1e-9) continue;
      const P2 n{-(b.y - a.y) / len * robot_radius, (b.x - a.x) / len * robot_radius};
      g.segments.push_back({a.x + n.x, a.y + n.y, b.x + n.x, b.y + n.y});
      g.segments.push_back({a.x - n.x, a.y - n.y, b.x - n.x, b.y - n.y});
    }
  }
  return g;
}

double PlaneGeometry::cast(double theta) const {
  const P2 d{std::cos(theta), std::sin(theta)};
  double best = kInf;
  for (const Circle& c : circles) best = std::min(best, rayCircle(d, P2{c.x, c.y}, c.r));
  for (const Segment& s : segments) {
    best = std::min(best, raySegment(d, P2{s.ax, s.ay}, P2{s.bx, s.by}));
  }
  return best;
}

}  // namespace coop::laser
