// coop-team-status: prints the team's state once, from coop-hub's status file
// (status_file) and the robots' status files (coop-robot --status): the
// agreed object pose, the laser and the obstacles the hub sends, the robots'
// disagreement before agreement, and each robot's state. scripts/demo.sh
// calls it once a second.
//
// usage: coop-team-status [--label TEXT] HUB_JSON [ROBOT_JSON ...]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include "coop/cli/cli.hpp"
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

bool load(const std::string& path, json& out) {
  std::ifstream f(path);
  if (!f) return false;
  try {
    out = json::parse(f);
    return out.is_object();
  } catch (const json::exception&) {
    return false;
  }
}

/// A number with `digits` decimals; "-0.000" is printed as "0.000".
std::string fixed(const json& v, int digits) {
  if (!v.is_number()) return "?";
  double x = v.get<double>();
  const double scale = std::pow(10.0, digits);
  if (std::round(x * scale) == 0.0) x = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string list(const json& a, int digits, const char* sep) {
  std::string out;
  if (!a.is_array()) return "?";
  for (std::size_t i = 0; i < a.size(); ++i) out += (i ? sep : "") + fixed(a[i], digits);
  return out;
}

std::string text(const json& j, const char* key, const char* fallback = "?") {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

bool flag(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>();
}

}  // namespace

int main(int argc, char** argv) {
  coop::cli::App app("coop-team-status",
                      "Prints the team's state once, from coop-hub's status file (status_file)\n"
                      "and the robots' (coop-robot --status).");
  std::string label;
  std::vector<std::string> files;
  app.option("--label", label, "printed in brackets before the first line (e.g. the time)");
  app.positional("FILES", files, "HUB_JSON [ROBOT_JSON ...]").required().file();
  if (const auto rc = app.parse(argc, argv)) return *rc;
  const std::string pad(label.empty() ? 0 : label.size() + 3, ' ');
  const std::string head = label.empty() ? "" : "[" + label + "] ";
  json hub;
  if (!load(files[0], hub)) {
    std::printf("%swaiting for the hub\n", head.c_str());
    return 0;
  }
  // The agreed object pose and how it was agreed.
  std::string pose = "none yet";
  if (flag(hub, "has_pose"))
    pose = "p=(" + list(hub["pose"]["p"], 3, ", ") + ") q=(" + list(hub["pose"]["q"], 3, " ") + ")";
  std::string how = flag(hub, "ok") ? "ok" : flag(hub, "holding") ? "HOLDING" : "-";
  if (flag(hub, "obstacles_stale")) {
    const json laser = hub.value("laser", json::object());
    how += " (obstacles stale: " + text(laser, "stale_reason") + ")";
  }
  std::printf("%sagreed object %s  round %llu %s\n", head.c_str(), pose.c_str(),
              hub.value("round", 0ULL), how.c_str());

  // The laser and the obstacles in the agreement.
  std::string obstacles;
  for (const json& o : hub.value("obstacles", json::array())) {
    if (!obstacles.empty()) obstacles += ", ";
    const json& p = o["p"];
    obstacles += text(o, "kind") == "line" ? "stick at x=" + fixed(p[0], 3) + " z=" + fixed(p[2], 3)
                                           : "point at (" + list(p, 3, ", ") + ")";
  }
  if (obstacles.empty()) obstacles = "none";
  std::string laser = "no laser";
  if (hub.contains("laser")) {
    const json& l = hub["laser"];
    laser = std::string(flag(l, "stale") ? "STALE" : "live") + ", " +
            std::to_string(l.value("scans", 0ULL)) + " scans";
  }
  std::printf("%slaser: %s; obstacles: %s\n", pad.c_str(), laser.c_str(), obstacles.c_str());

  // The robots' disagreement before agreement (their own proposals).
  const json& d = hub["disagreement_m"];
  const json& a = hub["disagreement_rad"];
  std::string dis = "n/a (fewer than two live robots)";
  if (d.is_number() && a.is_number())
    dis = fixed(d.get<double>() * 1e3, 2) + " mm, " +
          fixed(a.get<double>() * 57.29577951308232, 3) + " deg";
  std::printf("%sdisagreement before agreement: %s\n", pad.c_str(), dis.c_str());

  // Each robot's own view.
  std::string robots;
  for (std::size_t i = 1; i < files.size(); ++i) {
    json r;
    if (!load(files[i], r)) {
      robots += "  (" + files[i] + ": not yet)";
      continue;
    }
    robots += "  robot " + std::to_string(r.value("id", 0)) + " " + text(r, "state") + " (" +
              text(r, "mode") + ", cycle " + std::to_string(r.value("cycle", 0ULL)) + ", " +
              fixed(r.value("cycle_ms", 0.0), 2) + " ms)";
  }
  if (files.size() > 1) std::printf("%srobots:%s\n", pad.c_str(), robots.c_str());
  return 0;
}
