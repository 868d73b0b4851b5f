#include "routine.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coop/cli/strict_json.hpp"
#include "sim_error.hpp"

namespace coop::sim {

namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& path,
                       const std::string& what) {
  throw SimError(origin + ": " + path + ": " + what);
}

/// An object with only these keys (and the free-text ones: coop::cli::unknownKey).
void onlyKeys(const Json& j, std::initializer_list<const char*> allowed, const std::string& origin,
              const std::string& path) {
  if (!j.is_object()) fail(origin, path.empty() ? "the routine" : path, "expected an object");
  const std::string unknown = cli::unknownKey(j, path, allowed);
  if (!unknown.empty()) fail(origin, unknown, "unknown key");
}

std::string at(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

double number(const Json& j, const std::string& key, const std::string& origin,
              const std::string& path, bool required, double fallback) {
  if (!j.contains(key)) {
    if (required) fail(origin, at(path, key), "missing");
    return fallback;
  }
  const Json& v = j.at(key);
  if (!v.is_number()) fail(origin, at(path, key), "expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(origin, at(path, key), "not a finite number");
  return x;
}

std::string text(const Json& j, const std::string& key, const std::string& origin) {
  if (!j.contains(key)) return "";
  if (!j.at(key).is_string()) fail(origin, key, "expected a string");
  return j.at(key).get<std::string>();
}

}  // namespace

Vec3<double> Routine::stickAt(double t) const {
  if (keyframes.empty()) return Vec3<double>(0.478, 0.0, 2.5);
  if (t <= keyframes.front().t) return keyframes.front().at;
  for (std::size_t i = 1; i < keyframes.size(); ++i) {
    const Keyframe& a = keyframes[i - 1];
    const Keyframe& b = keyframes[i];
    if (t < b.t) {
      const double s = (t - a.t) / (b.t - a.t);
      const double h = s * s * (3.0 - 2.0 * s);
      return a.at + h * (b.at - a.at);
    }
  }
  return keyframes.back().at;
}

Routine Routine::fromJson(const std::string& text_in, const std::string& origin) {
  Json j;
  try {
    j = Json::parse(text_in);
  } catch (const Json::parse_error& e) {
    throw SimError(origin + ": not valid JSON: " + e.what());
  }
  onlyKeys(j, {"duration_s", "stick"}, origin, "");
  Routine r;
  r.name = text(j, "name", origin);
  r.description = text(j, "description", origin);
  r.duration_s = number(j, "duration_s", origin, "", true, 0.0);
  if (r.duration_s <= 0.0 || r.duration_s > 3600.0)
    fail(origin, "duration_s", "must be in (0, 3600] s");
  if (!j.contains("stick")) fail(origin, "stick", "missing");
  const Json& stick = j.at("stick");
  onlyKeys(stick, {"radius", "keyframes"}, origin, "stick");
  r.stick_radius = number(stick, "radius", origin, "stick", false, 0.02);
  if (r.stick_radius <= 0.0 || r.stick_radius > 0.2)
    fail(origin, "stick.radius", "must be in (0, 0.2] m");
  if (!stick.contains("keyframes") || !stick.at("keyframes").is_array() ||
      stick.at("keyframes").empty())
    fail(origin, "stick.keyframes", "expected a non-empty array");
  const Json& frames = stick.at("keyframes");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string path = "stick.keyframes[" + std::to_string(i) + "]";
    onlyKeys(frames[i], {"t", "x", "y", "z"}, origin, path);
    Keyframe k;
    k.t = number(frames[i], "t", origin, path, true, 0.0);
    k.at = Vec3<double>(number(frames[i], "x", origin, path, true, 0.0),
                        number(frames[i], "y", origin, path, false, 0.0),
                        number(frames[i], "z", origin, path, true, 0.0));
    if (k.at.cwiseAbs().maxCoeff() > 10.0) fail(origin, path, "the stick must stay within 10 m");
    if (!r.keyframes.empty() && k.t <= r.keyframes.back().t)
      fail(origin, path + ".t", "keyframe times must increase");
    if (k.t < 0.0) fail(origin, path + ".t", "must not be negative");
    r.keyframes.push_back(k);
  }
  return r;
}

Routine Routine::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SimError("cannot open the routine file " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return fromJson(s.str(), path);
}

}  // namespace coop::sim
