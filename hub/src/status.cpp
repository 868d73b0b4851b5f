#include "coop/hub/status.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "coop/hub/hub_error.hpp"
#include "coop/hub/laser_feed.hpp"

namespace coop::hub {

namespace {

void num(std::ostringstream& s, double v) {
  if (!std::isfinite(v)) {
    s << "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  s << buf;
}

template <typename Array>
void array(std::ostringstream& s, const Array& a) {
  s << "[";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i > 0) s << ",";
    num(s, static_cast<double>(a[i]));
  }
  s << "]";
}

void vec3(std::ostringstream& s, const Vec3<double>& v) {
  s << "[";
  num(s, v.x());
  s << ",";
  num(s, v.y());
  s << ",";
  num(s, v.z());
  s << "]";
}

void pose(std::ostringstream& s, const wire::WirePose& p) {
  s << "{\"p\":";
  array(s, p.p);
  s << ",\"q\":";
  array(s, p.q);
  s << "}";
}

/// A JSON string body: quotes, backslashes and control characters escaped.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

const char* boolText(bool b) { return b ? "true" : "false"; }

/// Rotation angle between two unit quaternions [rad].
double angleBetween(const wire::WirePose& a, const wire::WirePose& b) {
  double dot = 0;
  for (std::size_t i = 0; i < 4; ++i) dot += static_cast<double>(a.q[i]) * b.q[i];
  return 2.0 * std::acos(std::min(1.0, std::fabs(dot)));
}

}  // namespace

std::string statusJson(const HubCore& core, const LaserFeed* laser,
                       const std::vector<RobotBase>& bases, double t_s) {
  std::ostringstream s;
  const std::uint8_t f = core.lastRoundFlags();
  s << "{\"t\":";
  num(s, t_s);
  s << ",\"session\":" << core.session() << ",\"round\":" << core.round()
    << ",\"flags\":" << static_cast<unsigned>(f)
    << ",\"ok\":" << boolText((f & wire::agreement_flags::kOk) != 0)
    << ",\"holding\":" << boolText((f & wire::agreement_flags::kHolding) != 0)
    << ",\"fault\":" << boolText((f & wire::agreement_flags::kFault) != 0)
    << ",\"obstacles_stale\":" << boolText(core.obstaclesStale())
    << ",\"has_pose\":" << boolText(core.hasPose()) << ",\"pose\":";
  pose(s, core.pose());

  // The robots' disagreement before agreement: the largest distance (and
  // rotation angle) between the latest proposals of any two live robots.
  const std::vector<HubCore::RobotView> robots = core.robotViews();
  double d_max = 0.0, a_max = 0.0;
  bool have_pair = false;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      if (!robots[i].bound || !robots[j].bound || !robots[i].live || !robots[j].live) continue;
      const auto& pi = robots[i].latest.w_T_obj_d0;
      const auto& pj = robots[j].latest.w_T_obj_d0;
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double d = static_cast<double>(pi.p[k]) - pj.p[k];
        d2 += d * d;
      }
      d_max = std::max(d_max, std::sqrt(d2));
      a_max = std::max(a_max, angleBetween(pi, pj));
      have_pair = true;
    }
  }
  s << ",\"disagreement_m\":";
  if (have_pair)
    num(s, d_max);
  else
    s << "null";
  s << ",\"disagreement_rad\":";
  if (have_pair)
    num(s, a_max);
  else
    s << "null";

  s << ",\"robots\":[";
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const HubCore::RobotView& r = robots[i];
    if (i > 0) s << ",";
    s << "{\"id\":" << static_cast<unsigned>(r.id) << ",\"bound\":" << boolText(r.bound)
      << ",\"live\":" << boolText(r.live);
    for (const RobotBase& b : bases) {
      if (b.id != r.id) continue;
      s << ",\"base\":";
      array(s, b.p);
    }
    if (r.bound) {
      s << ",\"cycle\":" << r.latest.cycle << ",\"flags\":" << static_cast<unsigned>(r.latest.flags)
        << ",\"robot_holding\":" << boolText((r.latest.flags & wire::proposal_flags::kHolding) != 0)
        << ",\"proposal\":";
      pose(s, r.latest.w_T_obj_d0);
      s << ",\"pois\":[";
      for (std::size_t k = 0; k < 4; ++k) {
        if (k > 0) s << ",";
        array(s, r.latest.w_poi[k]);
      }
      s << "]";
    }
    s << "}";
  }
  s << "],\"obstacles\":[";
  const std::vector<wire::WireObstacle> obstacles = core.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (i > 0) s << ",";
    s << "{\"kind\":\"" << (obstacles[i].kind == ObstacleKind::kLine ? "line" : "point")
      << "\",\"p\":";
    array(s, obstacles[i].p);
    s << ",\"dir\":";
    array(s, obstacles[i].dir);
    s << "}";
  }
  s << "]";

  if (laser != nullptr) {
    const laser::LaserClientStats st = laser->clientStats();
    s << ",\"laser\":{\"sensor\":\"" << escaped(laser->sensor())
      << "\",\"streaming\":" << boolText(laser->streaming())
      << ",\"stale\":" << boolText(laser->stale()) << ",\"stale_reason\":\""
      << escaped(laser->staleReason())
      << "\",\"background_ready\":" << boolText(laser->backgroundReady())
      << ",\"scans\":" << st.scans << ",\"connects\":" << st.connects
      << ",\"connect_failures\":" << st.connect_failures << ",\"disconnects\":" << st.disconnects
      << ",\"checksum_errors\":" << st.decoder.checksum_errors
      << ",\"dropped_scans\":" << st.decoder.dropped_scans << ",\"tracks\":[";
    const auto& tracks = laser->tracks();
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      if (i > 0) s << ",";
      s << "{\"id\":" << tracks[i].id << ",\"p\":";
      vec3(s, tracks[i].position);
      s << ",\"v\":";
      vec3(s, tracks[i].velocity);
      s << ",\"r\":";
      num(s, tracks[i].radius);
      s << "}";
    }
    s << "]}";
  }
  const HubStats& hs = core.stats();
  s << ",\"stats\":{\"rounds\":" << hs.rounds << ",\"ok\":" << hs.rounds_ok
    << ",\"holding\":" << hs.rounds_holding << ",\"stale\":" << hs.rounds_stale
    << ",\"proposals\":" << hs.proposals << ",\"timeouts\":" << hs.timeouts
    << ",\"drops\":" << hs.drops.total() << "}}\n";
  return s.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << text;
    if (!f) throw HubError("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw HubError("cannot rename " + tmp);
}

}  // namespace coop::hub
