#include "run_csv.hpp"

#include "sim_error.hpp"

namespace coop::sim {

RunCsv::RunCsv(const std::string& dir, const std::string& mode, int robots)
    : path_(dir + "/" + mode + ".csv"), csv_(path_), timing_(dir + "/" + mode + "_timing.csv") {
  if (!csv_ || !timing_) throw SimError("cannot write the time series in " + dir);
  csv_ << "time_s,tension_n,moment_x_nm,moment_y_nm,moment_z_nm,pose_error_mm,pose_error_deg,"
          "stick_x,stick_z,min_stick_distance_m,contacts,deformation_mm,object_x,object_z";
  timing_ << "time_s";
  for (int r = 1; r <= robots; ++r) {
    const std::string p = "r" + std::to_string(r) + "_";
    csv_ << "," << p << "round," << p << "mode," << p << "cost_trp," << p << "cost_obs," << p
         << "cost_mpb";
    for (const char* poi : {"elbow", "wrist", "tcp"})
      csv_ << "," << p << poi << "_x," << p << poi << "_z";
    timing_ << "," << p << "plan_ms";
  }
  csv_ << "\n";
  timing_ << "\n";
  csv_.precision(9);
}

void RunCsv::row(double t, const StepSample& s, const World& world,
                 const std::vector<RobotRow>& robots) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  csv_ << t << "," << s.load.tension << "," << s.load.moment.x() << "," << s.load.moment.y() << ","
       << s.load.moment.z() << "," << s.pose_error_m * 1e3 << "," << s.pose_error_rad * kDeg << ","
       << s.stick.x() << "," << s.stick.z() << "," << s.min_stick_distance_m << "," << s.contacts
       << "," << s.deformation_mm << "," << s.w_T_obj.p.x() << "," << s.w_T_obj.p.z();
  timing_ << t;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const RobotRow& x = robots[r];
    csv_ << "," << x.round << "," << x.mode << "," << x.cost_trp << "," << x.cost_obs << ","
         << x.cost_mpb;
    for (const Poi p : {Poi::kElbow, Poi::kWrist, Poi::kGripper}) {
      const Vec3<double> at = world.poi(static_cast<int>(r), p);
      csv_ << "," << at.x() << "," << at.z();
    }
    timing_ << "," << x.plan_ms;
  }
  csv_ << "\n";
  timing_ << "\n";
}

void RunCsv::close() {
  csv_.flush();
  timing_.flush();
  if (!csv_ || !timing_) throw SimError("cannot write " + path_);
}

}  // namespace coop::sim
