#include "coop/hub/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "coop/hub/hub_error.hpp"

namespace coop::hub {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(int line, const std::string& what) {
  throw HubError("config line " + std::to_string(line) + ": " + what);
}

long long parseInt(int line, const std::string& key, const std::string& v, long long lo,
                   long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (errno != 0 || end == v.c_str() || *end != '\0' || x < lo || x > hi)
    fail(line, key + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "], got '" + v + "'");
  return x;
}

double parseDouble(int line, const std::string& key, const std::string& v) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (errno != 0 || end == v.c_str() || *end != '\0' || !std::isfinite(x))
    fail(line, key + " must be a finite number, got '" + v + "'");
  return x;
}

bool parseBool(int line, const std::string& key, const std::string& v) {
  if (v == "true" || v == "yes" || v == "1") return true;
  if (v == "false" || v == "no" || v == "0") return false;
  fail(line, key + " must be true or false, got '" + v + "'");
}

Obstacle<double> parseObstacle(int line, const std::string& v) {
  std::istringstream in(v);
  std::string kind;
  in >> kind;
  std::vector<double> x;
  std::string tok;
  while (in >> tok) x.push_back(parseDouble(line, "obstacle", tok));
  if (kind == "point" && x.size() == 3) return Obstacle<double>::point({x[0], x[1], x[2]});
  if (kind == "line" && x.size() == 6) {
    const Vec3<double> d(x[3], x[4], x[5]);
    if (d.norm() < 1e-9) fail(line, "obstacle line direction must not be zero");
    return Obstacle<double>::line({x[0], x[1], x[2]}, d);
  }
  fail(line, "obstacle must be 'point X Y Z' or 'line X Y Z DX DY DZ' [m], got '" + v + "'");
}

std::vector<double> parseNumbers(int line, const std::string& key, const std::string& v,
                                 std::size_t n) {
  std::istringstream in(v);
  std::vector<double> x;
  std::string tok;
  while (in >> tok) x.push_back(parseDouble(line, key, tok));
  if (x.size() != n) fail(line, key + " needs " + std::to_string(n) + " numbers, got '" + v + "'");
  return x;
}

std::array<double, 3> parseVec3(int line, const std::string& key, const std::string& v) {
  const std::vector<double> x = parseNumbers(line, key, v, 3);
  return {x[0], x[1], x[2]};
}

double parsePositive(int line, const std::string& key, const std::string& v) {
  const double x = parseDouble(line, key, v);
  if (x <= 0) fail(line, key + " must be > 0, got '" + v + "'");
  return x;
}

/// The laser_* keys; false when `key` is not one of them.
bool parseLaserKey(int line, const std::string& key, const std::string& v, LaserSettings& l) {
  if (key == "laser_sensor") {
    if (v.empty()) fail(line, "laser_sensor must not be empty");
    l.sensor = v;
  } else if (key == "laser_mount_origin") {
    l.mount_origin = parseVec3(line, key, v);
  } else if (key == "laser_mount_forward") {
    l.mount_forward = parseVec3(line, key, v);
  } else if (key == "laser_mount_normal") {
    l.mount_normal = parseVec3(line, key, v);
  } else if (key == "laser_roi") {
    const std::vector<double> x = parseNumbers(line, key, v, 6);
    l.roi_min = {x[0], x[1], x[2]};
    l.roi_max = {x[3], x[4], x[5]};
    for (std::size_t i = 0; i < 3; ++i)
      if (l.roi_min[i] >= l.roi_max[i])
        fail(line, "laser_roi is 'X0 Y0 Z0 X1 Y1 Z1' with X0 < X1, Y0 < Y1, Z0 < Z1");
    l.has_roi = true;
  } else if (key == "laser_background_scans") {
    l.background_scans = static_cast<int>(parseInt(line, key, v, 0, 1000));
  } else if (key == "laser_background_margin_m") {
    l.background_margin_m = parsePositive(line, key, v);
  } else if (key == "laser_body_radius_m") {
    l.body_radius_m = parsePositive(line, key, v);
  } else if (key == "laser_object_radius_m") {
    l.object_radius_m = parsePositive(line, key, v);
  } else if (key == "laser_stale_timeout_ms") {
    l.stale_timeout_s = static_cast<double>(parseInt(line, key, v, 1, 60000)) * 1e-3;
  } else if (key == "laser_min_points") {
    l.min_points = static_cast<int>(parseInt(line, key, v, 1, 10000));
  } else if (key == "laser_max_diameter_m") {
    l.max_diameter_m = parsePositive(line, key, v);
  } else if (key == "laser_cluster_jump_m") {
    l.cluster_jump_m = parsePositive(line, key, v);
  } else if (key == "laser_gate_m") {
    l.gate_m = parsePositive(line, key, v);
  } else if (key == "laser_confirm_scans") {
    l.confirm_scans = static_cast<int>(parseInt(line, key, v, 1, 1000));
  } else if (key == "laser_max_missed") {
    l.max_missed = static_cast<int>(parseInt(line, key, v, 0, 1000));
  } else if (key == "laser_max_obstacles") {
    l.max_obstacles = static_cast<int>(parseInt(line, key, v, 0, kMaxObstacles));
  } else {
    return false;
  }
  return true;
}

}  // namespace

HubConfig parseConfig(const std::string& text) {
  HubConfig c;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool have_robots = false;
  bool have_key = false;
  bool laser_keys = false;  // any laser_* key other than laser_sensor
  while (std::getline(in, raw)) {
    ++line;
    const auto hash = raw.find('#');
    const std::string l = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (l.empty()) continue;
    const auto eq = l.find('=');
    if (eq == std::string::npos) fail(line, "expected 'key = value', got '" + l + "'");
    const std::string key = trim(l.substr(0, eq));
    const std::string v = trim(l.substr(eq + 1));
    if (key == "listen_address") {
      c.listen_address = v;
    } else if (key == "listen_port") {
      c.listen_port = static_cast<std::uint16_t>(parseInt(line, key, v, 0, 65535));
    } else if (key == "robots") {
      c.robots.clear();
      std::string item;
      std::istringstream list(v);
      while (std::getline(list, item, ','))
        c.robots.push_back(static_cast<std::uint8_t>(parseInt(line, key, trim(item), 1, 255)));
      have_robots = true;
    } else if (key == "key_file") {
      c.key_file = v;
      have_key = !v.empty();
    } else if (key == "robot_timeout_ms") {
      c.robot_timeout_ns = parseInt(line, key, v, 1, 600000) * 1000000;
    } else if (key == "max_round_lag") {
      c.max_round_lag = static_cast<std::uint32_t>(parseInt(line, key, v, 1, 1000000));
    } else if (key == "stats_interval_s") {
      c.stats_interval_s = parseDouble(line, key, v);
      if (c.stats_interval_s < 0) fail(line, "stats_interval_s must be >= 0");
    } else if (key == "obstacle") {
      c.obstacles.push_back(parseObstacle(line, v));
      if (c.obstacles.size() > kMaxObstacles)
        fail(line, "at most " + std::to_string(kMaxObstacles) + " obstacles");
    } else if (key == "obstacles_stale") {
      c.obstacles_stale = parseBool(line, key, v);
    } else if (key == "port_file") {
      c.port_file = v;
    } else if (key == "round_log") {
      c.round_log = v;
    } else if (key == "status_file") {
      c.status_file = v;
    } else if (key == "status_interval_ms") {
      c.status_interval_s = static_cast<double>(parseInt(line, key, v, 10, 600000)) * 1e-3;
    } else if (key == "join_reply_rate_hz") {
      c.join_reply_rate_hz = parsePositive(line, key, v);
    } else if (key == "join_reply_burst") {
      c.join_reply_burst = static_cast<double>(parseInt(line, key, v, 1, 1000));
    } else if (key == "robot_base") {
      std::istringstream rb(v);
      std::string id_text;
      rb >> id_text;
      RobotBase b;
      b.id = static_cast<std::uint8_t>(parseInt(line, key, id_text, 1, 255));
      std::string rest;
      std::getline(rb, rest);
      b.p = parseVec3(line, key, trim(rest));
      for (const RobotBase& o : c.robot_bases)
        if (o.id == b.id) fail(line, "robot_base for robot " + id_text + " given twice");
      c.robot_bases.push_back(b);
    } else if (key.rfind("laser_", 0) == 0) {
      if (!parseLaserKey(line, key, v, c.laser)) fail(line, "unknown key '" + key + "'");
      laser_keys = true;
    } else {
      fail(line, "unknown key '" + key + "'");
    }
  }
  if (!have_robots) throw HubError("config: 'robots' is required (e.g. robots = 1, 2)");
  if (c.robots.size() < 2 || c.robots.size() > kMaxRobots)
    throw HubError("config: robots must list between 2 and " + std::to_string(kMaxRobots) + " ids");
  if (!have_key) throw HubError("config: 'key_file' is required");
  if (laser_keys && !c.laser.enabled())
    throw HubError("config: laser_* keys given but no laser_sensor (e.g. tcp:192.168.0.10:10940)");
  for (const RobotBase& b : c.robot_bases) {
    bool known = false;
    for (std::uint8_t id : c.robots) known = known || id == b.id;
    if (!known)
      throw HubError("config: robot_base for robot " + std::to_string(b.id) +
                     ", which is not in 'robots'");
  }
  c.hold_when_obstacles_stale = c.laser.enabled();
  return c;
}

HubConfig loadConfig(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw HubError("cannot read config file '" + path + "'");
  std::ostringstream s;
  s << f.rdbuf();
  HubConfig c = parseConfig(s.str());
  // Relative paths in the file are relative to the file's folder.
  const auto slash = path.find_last_of('/');
  if (slash != std::string::npos) {
    const std::string dir = path.substr(0, slash + 1);
    for (std::string* p : {&c.key_file, &c.port_file, &c.round_log, &c.status_file})
      if (!p->empty() && (*p)[0] != '/') *p = dir + *p;
  }
  return c;
}

}  // namespace coop::hub
