#include "summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace coop::sim {

namespace {

const RunStats* find(const std::vector<RunStats>& runs, const std::string& mode) {
  for (const RunStats& r : runs)
    if (r.mode == mode) return &r;
  return nullptr;
}

double ratio(double a, double b) { return b > 0.0 ? a / b : 0.0; }

}  // namespace

std::string summaryJson(const RunInfo& info, const std::vector<RunStats>& runs,
                        const ScalarComparison& scalar) {
  nlohmann::ordered_json j;
  j["routine"] = info.routine;
  j["team"] = info.team;
  j["object"] = info.object;
  j["hub"] = info.hub;
  j["scalar"] = info.scalar;
  j["period_ms"] = info.period_ms;
  for (const Vec3<double>& b : info.bases) j["bases"].push_back({b.x(), b.y(), b.z()});
  for (const RunStats& r : runs) {
    nlohmann::ordered_json m;
    m["duration_s"] = r.duration_s;
    m["peak_tension_n"] = r.peak_tension_n;
    m["rms_tension_n"] = r.rms_tension_n;
    m["peak_moment_nm"] = r.peak_moment_nm;
    m["rms_moment_nm"] = r.rms_moment_nm;
    m["peak_deformation_mm"] = r.peak_deformation_mm;
    m["min_stick_distance_m"] = r.min_stick_distance_m;
    m["contact_steps"] = r.contact_steps;
    m["final_pose_error_mm"] = r.final_pose_error_mm;
    m["max_pose_error_mm"] = r.max_pose_error_mm;
    m["plan_ms_median"] = r.plan_ms_median;
    m["plan_ms_max"] = r.plan_ms_max;
    m["real_time_factor"] = r.real_time_factor;
    m["max_joint_speed_ratio"] = r.max_joint_speed_ratio;
    m["cycles"] = {{"agreed", r.cycles_agreed},
                   {"late", r.cycles_late},
                   {"holding", r.cycles_holding},
                   {"waiting", r.cycles_waiting}};
    m["hub_restarts"] = r.hub_restarts;
    j["runs"][r.mode] = m;
  }
  const RunStats* c = find(runs, "coordinated");
  const RunStats* u = find(runs, "uncoordinated");
  if (c != nullptr && u != nullptr) {
    j["coordinated_over_uncoordinated"] = {
        {"peak_tension", ratio(c->peak_tension_n, u->peak_tension_n)},
        {"peak_moment", ratio(c->peak_moment_nm, u->peak_moment_nm)},
        {"peak_deformation", ratio(c->peak_deformation_mm, u->peak_deformation_mm)}};
  }
  if (scalar.present)
    j["float_vs_double"] = {{"max_joint_difference_rad", scalar.max_joint_difference_rad},
                            {"max_tension_difference_n", scalar.max_tension_difference_n}};
  return j.dump(2) + "\n";
}

std::string summaryTable(const RunInfo& info, const std::vector<RunStats>& runs,
                         const ScalarComparison& scalar) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line,
                "coop-sim: %s, team %s, %s, %s hub, %s firmware, planner every %.0f ms\n",
                info.routine.c_str(), info.team.c_str(), info.object.c_str(), info.hub.c_str(),
                info.scalar.c_str(), info.period_ms);
  s << line;
  s << "                         peak t [N]  rms t [N]  peak m [Nm]  rms m [Nm]  deform [mm]"
       "  stick [m]  contacts  pose end [mm]  plan med/max [ms]  RTF\n";
  for (const RunStats& r : runs) {
    std::snprintf(
        line, sizeof line,
        "  %-22s %10.2f %10.2f %12.3f %11.3f %12.2f %10.3f %9d %14.2f %8.2f/%-8.2f %5.2f\n",
        r.mode.c_str(), r.peak_tension_n, r.rms_tension_n, r.peak_moment_nm, r.rms_moment_nm,
        r.peak_deformation_mm, r.min_stick_distance_m, r.contact_steps, r.final_pose_error_mm,
        r.plan_ms_median, r.plan_ms_max, r.real_time_factor);
    s << line;
  }
  const RunStats* c = find(runs, "coordinated");
  const RunStats* u = find(runs, "uncoordinated");
  if (c != nullptr && u != nullptr) {
    std::snprintf(line, sizeof line,
                  "  coordinated / uncoordinated: peak tension %.1f %%, peak moment %.1f %%",
                  100 * ratio(c->peak_tension_n, u->peak_tension_n),
                  100 * ratio(c->peak_moment_nm, u->peak_moment_nm));
    s << line;
    if (info.object == "tube") {
      std::snprintf(line, sizeof line, ", peak deformation %.1f %%",
                    100 * ratio(c->peak_deformation_mm, u->peak_deformation_mm));
      s << line;
    }
    s << "\n";
  }
  if (scalar.present) {
    std::snprintf(
        line, sizeof line,
        "  float vs double firmware: joints differ by at most %.2e rad, tension by %.3f N\n",
        scalar.max_joint_difference_rad, scalar.max_tension_difference_n);
    s << line;
  }
  return s.str();
}

ScalarComparison compareTrajectories(const std::vector<std::vector<double>>& a,
                                     const std::vector<std::vector<double>>& b) {
  ScalarComparison c;
  c.present = true;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t m = std::min(a[i].size(), b[i].size());
    if (m == 0) continue;
    for (std::size_t k = 0; k + 1 < m; ++k)
      c.max_joint_difference_rad =
          std::max(c.max_joint_difference_rad, std::abs(a[i][k] - b[i][k]));
    c.max_tension_difference_n =
        std::max(c.max_tension_difference_n, std::abs(a[i][m - 1] - b[i][m - 1]));
  }
  return c;
}

}  // namespace coop::sim
