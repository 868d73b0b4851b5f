#include "experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "coop/hub/config.hpp"
#include "coop/hub/hub_core.hpp"
#include "coop/hub/hub_error.hpp"
#include "coop/hub/laser_feed.hpp"
#include "coop/laser/scip_simulator.hpp"
#include "coop/linux/key_file.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/linux/udp_transport.hpp"
#include "internal_load.hpp"
#include "sim_error.hpp"
#include "sim_robot.hpp"
#include "virtual_hokuyo.hpp"
#include "world.hpp"

namespace coop::sim {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kScanPeriod = 0.025;  // UTM-30LX: 40 Hz
constexpr std::uint32_t kLoopback = 0x7F000001u;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The hub's configuration, the same text in both modes (lockstep parses it,
/// live hands it to coop-hub). The self-filter radius covers the capsule
/// model's upper arm, which runs up to 0.14 m off the base-elbow line.
std::string hubConfigText(const TeamLayout& layout, const laser::ScanMount& mount,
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
  c << "laser_roi = -0.4 -0.5 0.45 1.4 0.5 1.15\n";
  c << "laser_body_radius_m = 0.12\n";
  for (std::size_t r = 0; r < layout.robots.size(); ++r) {
    const Vec3<double> b = layout.robots[r].w_T_b.p;
    c << "robot_base = " << r + 1 << " " << b.x() << " " << b.y() << " " << b.z() << "\n";
  }
  return c.str();
}

/// Position [m] and angle [rad] of the pose error between two frames.
void poseError(const Transform<double>& goal, const Transform<double>& actual, double& dist,
               double& angle) {
  dist = (goal.p - actual.p).norm();
  const Mat3<double> R = goal.R * actual.R.transpose();
  angle = std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
}

double distanceToStickAxis(const Vec3<double>& p, const Vec3<double>& stick) {
  // The stick's axis is along world y.
  return std::hypot(p.x() - stick.x(), p.z() - stick.z());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The live hub: a coop-hub child process, restartable on the same port.
class LiveHub {
 public:
  LiveHub(std::string program, std::string work_dir)
      : program_(std::move(program)), dir_(std::move(work_dir)) {}

  std::uint16_t start(const std::string& config_text) {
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
      if (in >> port && port > 0) return static_cast<std::uint16_t>(port);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::ifstream log(dir_ + "/hub.log");
    std::string line, last;
    while (std::getline(log, line))
      if (!line.empty()) last = line;
    throw SimError("the hub (" + program_ + ") did not start" + (last.empty() ? "" : ": " + last));
  }
  void kill() {
    if (child_) {
      child_->kill(SIGKILL);
      (void)child_->wait();
      child_.reset();
    }
  }
  void stop() {
    if (child_) {
      child_->kill(SIGTERM);
      (void)child_->waitFor(std::chrono::milliseconds(2000));
      child_.reset();
    }
  }
  ~LiveHub() { stop(); }

 private:
  std::string program_;
  std::string dir_;
  std::unique_ptr<hub::ChildProcess> child_;
};

template <typename Scalar>
RunResult run(const Routine& routine, const ExperimentOptions& o) {
  const double dt = 0.001;
  const long cycle_ticks = std::lround(o.period_s / dt);
  const long latency_ticks = std::lround(o.latency_s / dt);
  if (cycle_ticks < 1 || std::abs(static_cast<double>(cycle_ticks) * dt - o.period_s) > 1e-9)
    throw SimError("the planner period must be a whole number of milliseconds");
  if (latency_ticks < 0 || latency_ticks >= cycle_ticks)
    throw SimError("the latency must be shorter than the planner period");
  if (!(o.smoothing_s >= o.period_s))
    throw SimError("the reference smoothing must last at least one planner period");
  const long scan_ticks = std::lround(kScanPeriod / dt);

  TeamLayout layout = paperLayout(o.object);
  layout.stick_radius = routine.stick_radius;
  const std::string model_path = o.work_dir + "/model_" + toString(o.object) + ".xml";
  std::ofstream(model_path) << teamMjcf(layout);
  World world(model_path, layout);
  const int n_robots = world.robotCount();
  const VirtualHokuyo hokuyo(laser::ScanMount::paperDefault());
  const std::string mode = o.coordinated ? "coordinated" : "uncoordinated";

  // Keys and the hub's configuration.
  linux_target::Key key{};
  const std::string key_path = o.work_dir + "/coop.key";
  if (o.live) {
    std::remove(key_path.c_str());
    if (linux_target::writeNewKeyFile(key_path.c_str()) != linux_target::KeyFileError::kOk ||
        linux_target::loadKeyFile(key_path.c_str(), key) != linux_target::KeyFileError::kOk)
      throw SimError("cannot write the key file " + key_path);
  } else {
    for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(7 * i + 1);
  }
  const linux_target::SodiumAuthenticator auth(key);

  std::unique_ptr<laser::ScipSimulator> scip;
  std::string sensor = "tcp:127.0.0.1:1";  // lockstep: never opened (scans are handed in)
  if (o.live) {
    scip =
        std::make_unique<laser::ScipSimulator>(laser::Scene::paperDefault(), laser::SimOptions{});
    scip->setExternalRanges(hokuyo.rangesByStep(world));
    scip->listenTcp("127.0.0.1", 0);
    sensor = "tcp:127.0.0.1:" + std::to_string(scip->port());
  }
  const std::string hub_text = hubConfigText(layout, hokuyo.mount(), sensor, key_path);
  std::ofstream hub_log_file(o.work_dir + "/hub_" + mode + ".log");
  auto hub_log = [&](const std::string& line) { hub_log_file << line << "\n"; };
  std::unique_ptr<hub::HubCore> core;
  std::unique_ptr<hub::LaserFeed> feed;
  hub::HubConfig hub_config;
  try {
    hub_config = hub::parseConfig(hub_text);
  } catch (const hub::HubError& e) {
    throw SimError(std::string("hub configuration: ") + e.what());
  }
  std::unique_ptr<LiveHub> live_hub;
  std::uint16_t hub_port = 0;
  if (o.live) {
    live_hub = std::make_unique<LiveHub>(o.hub_program, o.work_dir);
    hub_port = live_hub->start(hub_text);
  } else {
    core = std::make_unique<hub::HubCore>(hub_config, auth, 0x5EED5EEDull, hub_log);
    feed = std::make_unique<hub::LaserFeed>(hub_config.laser, hub_config.robot_bases,
                                            hub::LaserFeed::HandedScans{}, hub_log);
  }

  // The robots.
  Params<Scalar> params;
  params.obstacle_law = ObstacleLaw::kSmooth;
  std::vector<std::unique_ptr<SimRobot<Scalar>>> robots;
  std::vector<std::unique_ptr<linux_target::UdpTransport>> udp;
  for (int r = 0; r < n_robots; ++r) {
    node::NodeConfig nc;
    nc.robot_id = static_cast<std::uint8_t>(r + 1);
    nc.robot_session = o.live ? static_cast<std::uint32_t>(linux_target::randomSessionId())
                              : static_cast<std::uint32_t>(1000 + r);
    if (nc.robot_session == 0) nc.robot_session = 1;
    // Live: the robots plan one after another in this process, so the last
    // proposal leaves a few milliseconds into the cycle; wait for the
    // agreement up to half the period (the node's 2 ms default suits robots
    // planning side by side).
    nc.agreement_deadline_ns = static_cast<std::int64_t>(o.period_s * 0.5e9);
    robots.push_back(std::make_unique<SimRobot<Scalar>>(nc, auth,
                                                        layout.robots[static_cast<std::size_t>(r)],
                                                        params, o.coordinated, layout.q_start, dt));
    if (o.live) {
      udp.push_back(std::make_unique<linux_target::UdpTransport>());
      if (udp.back()->open("127.0.0.1", hub_port) != Status::kOk)
        throw SimError("cannot open the robots' UDP socket to the hub");
    }
  }
  const Transform<Scalar> w_T_goal = layout.w_T_obj.cast<Scalar>();

  // The CSV.
  RunResult result;
  RunStats& st = result.stats;
  st.mode = mode;
  st.duration_s = routine.duration_s;
  result.csv_path = o.work_dir + "/" + mode + ".csv";
  std::ofstream csv(result.csv_path);
  if (!csv) throw SimError("cannot write " + result.csv_path);
  csv << "time_s,tension_n,moment_x_nm,moment_y_nm,moment_z_nm,pose_error_mm,pose_error_deg,"
         "stick_x,stick_z,min_stick_distance_m,contacts,deformation_mm,object_x,object_z";
  for (int r = 1; r <= n_robots; ++r) {
    const std::string p = "r" + std::to_string(r) + "_";
    csv << "," << p << "round," << p << "mode," << p << "cost_trp," << p << "cost_obs," << p
        << "cost_mpb";
    for (const char* poi : {"elbow", "wrist", "tcp"})
      csv << "," << p << poi << "_x," << p << poi << "_z";
  }
  csv << "\n";
  csv.precision(9);
  // Wall-clock planner times go to their own file: they differ from run to
  // run, while the time series above is bit-identical between lockstep reruns.
  const std::string timing_path = o.work_dir + "/" + mode + "_timing.csv";
  std::ofstream timing(timing_path);
  if (!timing) throw SimError("cannot write " + timing_path);
  timing << "time_s";
  for (int r = 1; r <= n_robots; ++r) timing << ",r" << r << "_plan_ms";
  timing << "\n";

  // Tube deformation: node positions in hand 1's TCP frame, against the start.
  auto nodesInHand1 = [&] {
    std::vector<Vec3<double>> nodes = world.tubeNodes();
    const Transform<double> h = world.tcp(0).inverse();
    for (Vec3<double>& p : nodes) p = h.act(p);
    return nodes;
  };
  std::vector<Vec3<double>> nodes_ref = nodesInHand1();

  struct Pending {
    long tick = -1;
    JointVector<Scalar> q_ref;
    node::CycleReport<Scalar> report;
  };
  std::vector<Pending> pending(static_cast<std::size_t>(n_robots));
  std::vector<double> plan_ms_row(static_cast<std::size_t>(n_robots), 0.0);
  std::vector<node::CycleReport<Scalar>> last_report(static_cast<std::size_t>(n_robots));
  std::vector<double> plan_times;
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf{};
  std::vector<hub::Outgoing> out;
  double sum_t2 = 0.0, sum_m2 = 0.0;
  long samples = 0;
  const long total_ticks = std::lround(routine.duration_s / dt);
  const auto wall0 = Clock::now();
  double next_progress = 5.0;
  bool hub_down = false;
  InternalLoad load;
  double deformation_mm = 0.0;

  for (long tick = 0; tick < total_ticks; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    const auto now_ns = static_cast<std::int64_t>(tick) * 1'000'000;
    world.setStick(routine.stickAt(t));

    // The laser: a scan every 25 ms.
    if (tick % scan_ticks == 0) {
      const std::vector<double> ranges = hokuyo.rangesByStep(world);
      if (o.live)
        scip->setExternalRanges(ranges);
      else
        feed->pushScan(hokuyo.toScan(ranges, t));
    }
    if (!o.live) feed->update(*core, hub_config.obstacles, t);

    // The hub fault of the live test.
    if (o.live && o.kill_hub_at_s >= 0) {
      if (!hub_down && st.hub_restarts == 0 && t >= o.kill_hub_at_s) {
        live_hub->kill();
        hub_down = true;
      } else if (hub_down && t >= o.kill_hub_at_s + o.hub_down_s) {
        std::string text = hub_text;
        const std::string from = "listen_port = 0";
        text.replace(text.find(from), from.size(), "listen_port = " + std::to_string(hub_port));
        (void)live_hub->start(text);
        hub_down = false;
        ++st.hub_restarts;
      }
    }

    // A planner cycle of every robot: propose, agree, plan.
    if (tick % cycle_ticks == 0) {
      std::vector<JointVector<Scalar>> q_now(static_cast<std::size_t>(n_robots));
      std::vector<node::CycleReport<Scalar>> reports(static_cast<std::size_t>(n_robots));
      std::vector<double> spent(static_cast<std::size_t>(n_robots), 0.0);
      const auto cycle_wall = Clock::now();
      for (int r = 0; r < n_robots; ++r) {
        const auto i = static_cast<std::size_t>(r);
        q_now[i] = world.q(r).cast<Scalar>();
        std::size_t n = 0;
        const auto t0 = Clock::now();
        reports[i] = robots[i]->node().beginCycle(q_now[i], w_T_goal, buf.data(), buf.size(), n);
        spent[i] += secondsSince(t0);
        if (n == 0) continue;
        if (o.live) {
          (void)udp[i]->send(buf.data(), n);
        } else {
          out.clear();
          core->onDatagram(buf.data(), n,
                           hub::Endpoint{kLoopback, static_cast<std::uint16_t>(40001 + r)}, now_ns,
                           out);
          for (const hub::Outgoing& g : out) {
            const int to = g.to.port - 40001;
            if (to >= 0 && to < n_robots)
              (void)robots[static_cast<std::size_t>(to)]->node().onDatagram(g.bytes.data(),
                                                                            g.bytes.size(), now_ns);
          }
        }
      }
      if (o.live) {
        // Wait for this cycle's agreements (the node's deadline), on every robot's socket.
        const double deadline_s =
            static_cast<double>(robots[0]->node().config().agreement_deadline_ns) * 1e-9;
        while (secondsSince(cycle_wall) < deadline_s) {
          bool all = true;
          for (int r = 0; r < n_robots; ++r) {
            auto& nd = robots[static_cast<std::size_t>(r)]->node();
            if (nd.agreedThisCycle()) continue;
            all = false;
            const std::size_t got =
                udp[static_cast<std::size_t>(r)]->receive(buf.data(), buf.size(), 100'000);
            if (got > 0) (void)nd.onDatagram(buf.data(), got, now_ns);
          }
          if (all) break;
        }
      } else {
        out.clear();
        core->tick(now_ns, out);
      }
      for (int r = 0; r < n_robots; ++r) {
        const auto i = static_cast<std::size_t>(r);
        const auto t0 = Clock::now();
        JointVector<Scalar> q_ref = q_now[i];
        robots[i]->node().finishCycle(q_now[i], now_ns, q_ref, reports[i]);
        spent[i] += secondsSince(t0);
        plan_times.push_back(spent[i] * 1e3);
        plan_ms_row[i] = spent[i] * 1e3;
        pending[i] = Pending{tick + latency_ticks, q_ref, reports[i]};
        switch (reports[i].mode) {
          case node::CycleMode::kAgreed:
            ++st.cycles_agreed;
            break;
          case node::CycleMode::kLate:
            ++st.cycles_late;
            break;
          case node::CycleMode::kHolding:
            ++st.cycles_holding;
            break;
          default:
            ++st.cycles_waiting;
            break;
        }
        last_report[i] = reports[i];
      }
      if (o.live) {
        // Live: the references take effect when they are ready, all of them
        // on the same tick (the robots plan one after another in this
        // process; on their own computers they would plan side by side).
        const long ready = std::max<long>(1, std::lround(std::ceil(secondsSince(cycle_wall) / dt)));
        for (Pending& p : pending) p.tick = tick + ready;
      }
    }
    for (int r = 0; r < n_robots; ++r) {
      Pending& p = pending[static_cast<std::size_t>(r)];
      if (p.tick >= 0 && tick >= p.tick) {
        robots[static_cast<std::size_t>(r)]->applyReference(p.report, p.q_ref, o.smoothing_s);
        p.tick = -1;
      }
    }

    // One physics step under the joint controllers.
    world.stepBegin();
    for (int r = 0; r < n_robots; ++r) {
      bool saturated = false;
      world.setTorque(r, robots[static_cast<std::size_t>(r)]->torque(world.q(r), world.qdot(r),
                                                                     world.armBias(r), saturated));
    }
    world.stepEnd();

    // Measurements of this step.
    const Transform<double> root = world.objectRoot();
    if (n_robots == 2) load = internalLoad(world.graspWrench(0), world.graspWrench(1), root.R);
    const double m_norm = load.moment.norm();
    st.peak_tension_n = std::max(st.peak_tension_n, std::abs(load.tension));
    st.peak_moment_nm = std::max(st.peak_moment_nm, m_norm);
    sum_t2 += load.tension * load.tension;
    sum_m2 += m_norm * m_norm;
    ++samples;
    const int contacts = world.stickContacts();
    if (contacts > 0) ++st.contact_steps;
    const Vec3<double> stick = world.stick();
    double min_dist = 1e9;
    for (int r = 0; r < n_robots; ++r)
      for (const Poi p : kAllPois)
        min_dist = std::min(min_dist, distanceToStickAxis(world.poi(r, p), stick));
    st.min_stick_distance_m = std::min(st.min_stick_distance_m, min_dist);
    for (int r = 0; r < n_robots; ++r) {
      const JointVector<double> v = world.qdot(r);
      for (int k = 0; k < 7; ++k)
        st.max_joint_speed_ratio =
            std::max(st.max_joint_speed_ratio,
                     std::abs(v(k)) / PandaModel::kQdotMax[static_cast<std::size_t>(k)]);
    }
    if (o.object == ObjectKind::kTube) {
      const std::vector<Vec3<double>> nodes = nodesInHand1();
      deformation_mm = 0.0;
      for (std::size_t i = 0; i < nodes.size(); ++i)
        deformation_mm = std::max(deformation_mm, (nodes[i] - nodes_ref[i]).norm() * 1e3);
      st.peak_deformation_mm = std::max(st.peak_deformation_mm, deformation_mm);
    }
    // The object's pose: the stud's body; the tube's, as the hands hold it.
    Transform<double> w_T_obj = root;
    if (o.object == ObjectKind::kTube) {
      w_T_obj = world.tcp(0) * layout.robots[0].ee_T_obj;
      w_T_obj.p = 0.5 * (w_T_obj.p + (world.tcp(1) * layout.robots[1].ee_T_obj).p);
    }
    double err_m = 0.0, err_rad = 0.0;
    poseError(layout.w_T_obj, w_T_obj, err_m, err_rad);
    st.max_pose_error_mm = std::max(st.max_pose_error_mm, err_m * 1e3);
    st.final_pose_error_mm = err_m * 1e3;

    // A CSV row per planner cycle, at its last physics step.
    if ((tick + 1) % cycle_ticks == 0) {
      csv << t + dt << "," << load.tension << "," << load.moment.x() << "," << load.moment.y()
          << "," << load.moment.z() << "," << err_m * 1e3 << ","
          << err_rad * 180.0 / 3.14159265358979 << "," << stick.x() << "," << stick.z() << ","
          << min_dist << "," << contacts << "," << deformation_mm << "," << w_T_obj.p.x() << ","
          << w_T_obj.p.z();
      std::vector<double> traj_row;
      for (int r = 0; r < n_robots; ++r) {
        const auto i = static_cast<std::size_t>(r);
        const PlanCosts<Scalar> c = robots[i]->planner().lastCosts();
        csv << "," << last_report[i].round << "," << node::toString(last_report[i].mode) << ","
            << c.trp << "," << c.obs << "," << c.mpb;
        for (const Poi p : {Poi::kElbow, Poi::kWrist, Poi::kGripper}) {
          const Vec3<double> x = world.poi(r, p);
          csv << "," << x.x() << "," << x.z();
        }
        const JointVector<double> q = world.q(r);
        traj_row.insert(traj_row.end(), q.data(), q.data() + 7);
      }
      traj_row.push_back(load.tension);
      result.trajectory.push_back(std::move(traj_row));
      csv << "\n";
      timing << t + dt;
      for (const double ms : plan_ms_row) timing << "," << ms;
      timing << "\n";
    }

    if (o.live) {
      // Real time: the simulation never runs ahead of the clock.
      const double ahead = static_cast<double>(tick + 1) * dt - secondsSince(wall0);
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    if (o.progress && t + dt >= next_progress) {
      char line[160];
      std::snprintf(line, sizeof line, "[%s %s %s] %5.1f s of %.1f s, real-time factor %.2f",
                    mode.c_str(), toString(o.object), o.live ? "live" : "lockstep", t + dt,
                    routine.duration_s, (t + dt) / std::max(1e-9, secondsSince(wall0)));
      o.progress(line);
      next_progress += 5.0;
    }
  }
  if (live_hub) live_hub->stop();
  if (scip) scip->stop();
  st.rms_tension_n = std::sqrt(sum_t2 / static_cast<double>(std::max(1L, samples)));
  st.rms_moment_nm = std::sqrt(sum_m2 / static_cast<double>(std::max(1L, samples)));
  st.plan_ms_median = median(plan_times);
  st.plan_ms_max =
      plan_times.empty() ? 0.0 : *std::max_element(plan_times.begin(), plan_times.end());
  st.real_time_factor = routine.duration_s / std::max(1e-9, secondsSince(wall0));
  csv.flush();
  timing.flush();
  if (!csv || !timing) throw SimError("cannot write " + result.csv_path);
  return result;
}

}  // namespace

RunResult runExperiment(const Routine& routine, const ExperimentOptions& options) {
  return options.use_float ? run<float>(routine, options) : run<double>(routine, options);
}

}  // namespace coop::sim
