#include "live_hub.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "coop/hub/hub_error.hpp"
#include "sim_error.hpp"

namespace coop::sim {

std::string simHubConfig(const TeamLayout& layout, const laser::ScanMount& mount,
                         const std::string& sensor, const std::string& key_file) {
  std::ostringstream c;
  c << "listen_address = 127.0.0.1\nlisten_port = 0\nport_file = hub.port\n";
  c << "robots =";
  for (std::size_t r = 0; r < layout.robots.size(); ++r) c << (r ? ", " : " ") << r + 1;
  c << "\nkey_file = " << key_file << "\nrobot_timeout_ms = 100\nstats_interval_s = 10\n";
  c << "round_log = rounds.csv\nlaser_sensor = " << sensor << "\n";
  const Vec3<double> o = mount.w_T_s.p;
  const Vec3<double> f = mount.w_T_s.R.col(0);
  const Vec3<double> n = mount.w_T_s.R.col(2);
  c << "laser_mount_origin = " << o.x() << " " << o.y() << " " << o.z() << "\n";
  c << "laser_mount_forward = " << f.x() << " " << f.y() << " " << f.z() << "\n";
  c << "laser_mount_normal = " << n.x() << " " << n.y() << " " << n.z() << "\n";
  // Above the shoulders: the capsule model's upper arm runs up to 0.14 m off
  // the base-elbow line that the self-filter knows of.
  c << "laser_roi = -0.4 -0.5 0.45 1.4 0.5 1.15\n";
  for (std::size_t r = 0; r < layout.robots.size(); ++r) {
    const Vec3<double> b = layout.robots[r].w_T_b.p;
    c << "robot_base = " << r + 1 << " " << b.x() << " " << b.y() << " " << b.z() << "\n";
  }
  return c.str();
}

LiveHub::LiveHub(std::string program, std::string work_dir)
    : program_(std::move(program)), dir_(std::move(work_dir)) {}

LiveHub::~LiveHub() { stop(); }

std::uint16_t LiveHub::start(const std::string& config_text) {
  config_ = config_text;
  const std::string path = dir_ + "/hub.conf";
  std::ofstream(path) << config_text;
  std::remove((dir_ + "/hub.port").c_str());
  try {
    child_ = std::make_unique<hub::ChildProcess>(
        std::vector<std::string>{program_, "--config", path}, dir_ + "/hub.log");
  } catch (const hub::HubError& e) {
    throw SimError(std::string("cannot start the hub: ") + e.what());
  }
  for (int i = 0; i < 400; ++i) {
    std::ifstream in(dir_ + "/hub.port");
    int port = 0;
    if (in >> port && port > 0 && port < 65536) {
      port_ = static_cast<std::uint16_t>(port);
      return port_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::ifstream log(dir_ + "/hub.log");
  std::string line, last;
  while (std::getline(log, line))
    if (!line.empty()) last = line;
  throw SimError("the hub (" + program_ + ") did not start" + (last.empty() ? "" : ": " + last));
}

void LiveHub::restart() {
  std::string text = config_;
  const std::string any_port = "listen_port = 0";
  const std::size_t at = text.find(any_port);
  if (at != std::string::npos)
    text.replace(at, any_port.size(), "listen_port = " + std::to_string(port_));
  const std::string first = config_;
  (void)start(text);
  config_ = first;
}

void LiveHub::kill() {
  if (child_) {
    child_->kill(SIGKILL);
    (void)child_->wait();
    child_.reset();
  }
}

void LiveHub::stop() {
  if (child_) {
    child_->kill(SIGTERM);
    (void)child_->waitFor(std::chrono::milliseconds(2000));
    child_.reset();
  }
}

}  // namespace coop::sim
