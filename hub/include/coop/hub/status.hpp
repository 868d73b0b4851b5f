#pragma once
// The hub's status snapshot (key status_file): one JSON object, rewritten
// every status_interval_ms by writing a temporary file and renaming it, so a
// reader (scripts/demo.sh, a dashboard) never sees a partial file. Fields are
// listed in hub/README.md ("Status file").

#include <string>
#include <vector>

#include "coop/hub/config.hpp"
#include "coop/hub/hub_core.hpp"

namespace coop::hub {

class LaserFeed;

/// The snapshot at t_s seconds since the hub started; laser may be null;
/// bases (the configured robot_base entries) are listed with their robots.
std::string statusJson(const HubCore& core, const LaserFeed* laser,
                       const std::vector<RobotBase>& bases, double t_s);

/// Writes text to path + ".tmp" and renames it onto path. Throws HubError.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace coop::hub
