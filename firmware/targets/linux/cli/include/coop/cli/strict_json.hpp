#pragma once
// Strict input files: an unknown key in a JSON object a tool reads (a
// coop-plan scenario, a laser scene) is an error that names the key and its
// path ("params.obstacle_lwa"), never a silently ignored typo. The only free
// keys are the documented free-text ones, "name" and "description".
// Header-only: the caller links nlohmann-json already.

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace coop::cli {

/// The path of the first key of `object` that is neither in `known` nor a
/// free-text key ("path.key", or "key" at the top level); empty when every
/// key is known or `object` is not an object.
inline std::string unknownKey(const nlohmann::json& object, const std::string& path,
                              std::initializer_list<const char*> known) {
  if (!object.is_object()) return {};
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    if (key == "name" || key == "description") continue;
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (!found) return path.empty() ? key : path + "." + key;
  }
  return {};
}

}  // namespace coop::cli
