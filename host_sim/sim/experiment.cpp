#include "experiment.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "coop/hub/config.hpp"
#include "coop/hub/hub_core.hpp"
#include "coop/hub/hub_error.hpp"
#include "coop/hub/laser_feed.hpp"
#include "coop/laser/scip_simulator.hpp"
#include "coop/linux/key_file.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/linux/udp_transport.hpp"
#include "live_hub.hpp"
#include "run_csv.hpp"
#include "run_meter.hpp"
#include "sim_error.hpp"
#include "sim_robot.hpp"
#include "virtual_hokuyo.hpp"
#include "world.hpp"

namespace coop::sim {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDt = 0.001;    // physics and joint control: 1 kHz
constexpr long kScanTicks = 25;  // UTM-30LX: a scan every 25 ms
constexpr std::uint32_t kLoopback = 0x7F000001u;
constexpr std::uint16_t kFirstRobotPort = 40001;  // lockstep robots' (fake) UDP ports

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long ticksOf(double seconds) { return std::lround(seconds / kDt); }

template <typename Scalar>
class TeamRun {
 public:
  TeamRun(const Routine& routine, const ExperimentOptions& o)
      : routine_(routine),
        o_(o),
        mode_(o.coordinated ? "coordinated" : "uncoordinated"),
        layout_(layoutFor(o, routine)),
        world_(writeModel(o, layout_), layout_),
        hokuyo_(laser::ScanMount::paperDefault()),
        auth_(makeKey()),
        meter_(world_, layout_) {
    checkTiming();
    startHub();
    makeRobots();
  }

  RunResult run() {
    RunCsv csv(o_.work_dir, mode_, robotCount());
    RunResult result;
    const long ticks = ticksOf(routine_.duration_s);
    const auto wall0 = Clock::now();
    double next_progress = 5.0;
    for (long tick = 0; tick < ticks; ++tick) {
      const double t = static_cast<double>(tick) * kDt;
      world_.setStick(routine_.stickAt(t));
      if (tick % kScanTicks == 0) scan(t);
      if (!o_.live) feed_->update(*core_, hub_config_.obstacles, t);
      if (o_.live && o_.kill_hub_at_s >= 0) hubFault(t);
      if (tick % cycle_ticks_ == 0) planCycle(tick);
      applyDueReferences(tick);
      physicsStep();
      const StepSample& s = meter_.measure(world_);
      if ((tick + 1) % cycle_ticks_ == 0) record(t + kDt, s, csv, result);
      if (o_.live) {
        // Real time: the simulation never runs ahead of the clock.
        const double ahead = static_cast<double>(tick + 1) * kDt - secondsSince(wall0);
        if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
      }
      if (o_.progress && t + kDt >= next_progress) {
        progress(t + kDt, secondsSince(wall0));
        next_progress += 5.0;
      }
    }
    if (live_hub_) live_hub_->stop();
    if (scip_) scip_->stop();
    csv.close();
    result.csv_path = csv.path();
    result.stats = meter_.stats(mode_, routine_.duration_s, secondsSince(wall0));
    return result;
  }

 private:
  struct Pending {
    long tick = -1;  ///< when the reference takes effect (-1: nothing pending)
    JointVector<Scalar> q_ref;
    node::CycleReport<Scalar> report;
  };

  static TeamLayout layoutFor(const ExperimentOptions& o, const Routine& routine) {
    TeamLayout layout;
    try {
      layout = teamLayout(o.team, o.object);
    } catch (const std::invalid_argument& e) {
      throw SimError(e.what());
    }
    layout.stick_radius = routine.stick_radius;
    return layout;
  }

  static std::string writeModel(const ExperimentOptions& o, const TeamLayout& layout) {
    const std::string path = o.work_dir + "/model_" + toString(o.object) + ".xml";
    std::ofstream(path) << teamMjcf(layout);
    return path;
  }

  int robotCount() const { return world_.robotCount(); }

  void checkTiming() {
    cycle_ticks_ = ticksOf(o_.period_s);
    latency_ticks_ = ticksOf(o_.latency_s);
    if (cycle_ticks_ < 1 || std::abs(static_cast<double>(cycle_ticks_) * kDt - o_.period_s) > 1e-9)
      throw SimError("the planner period must be a whole number of milliseconds");
    if (latency_ticks_ < 0 || latency_ticks_ >= cycle_ticks_)
      throw SimError("the latency must be shorter than the planner period");
    if (!(o_.smoothing_s >= o_.period_s))
      throw SimError("the reference smoothing must last at least one planner period");
  }

  /// Live: a fresh key file for the hub process. Lockstep: a fixed key (the
  /// real authenticator either way).
  linux_target::Key makeKey() {
    linux_target::Key key{};
    key_path_ = o_.work_dir + "/coop.key";
    if (!o_.live) {
      for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(7 * i + 1);
      return key;
    }
    std::remove(key_path_.c_str());
    if (linux_target::writeNewKeyFile(key_path_.c_str()) != linux_target::KeyFileError::kOk ||
        linux_target::loadKeyFile(key_path_.c_str(), key) != linux_target::KeyFileError::kOk)
      throw SimError("cannot write the key file " + key_path_);
    return key;
  }

  void startHub() {
    std::string sensor = "tcp:127.0.0.1:1";  // lockstep: never opened (scans are handed in)
    if (o_.live) {
      scip_ =
          std::make_unique<laser::ScipSimulator>(laser::Scene::paperDefault(), laser::SimOptions{});
      scip_->setExternalRanges(hokuyo_.rangesByStep(world_));
      scip_->listenTcp("127.0.0.1", 0);
      sensor = "tcp:127.0.0.1:" + std::to_string(scip_->port());
    }
    const std::string text = simHubConfig(layout_, hokuyo_.mount(), sensor, key_path_);
    try {
      hub_config_ = hub::parseConfig(text);
    } catch (const hub::HubError& e) {
      throw SimError(std::string("hub configuration: ") + e.what());
    }
    if (o_.live) {
      live_hub_ = std::make_unique<LiveHub>(o_.hub_program, o_.work_dir);
      hub_port_ = live_hub_->start(text);
      return;
    }
    hub_log_.open(o_.work_dir + "/hub_" + mode_ + ".log");
    auto log = [this](const std::string& line) { hub_log_ << line << "\n"; };
    core_ = std::make_unique<hub::HubCore>(hub_config_, auth_, 0x5EED5EEDull, log);
    feed_ = std::make_unique<hub::LaserFeed>(hub_config_.laser, hub_config_.robot_bases,
                                             hub::LaserFeed::HandedScans{}, log);
  }

  void makeRobots() {
    const auto configure = [this](auto& params) {
      params.obstacle_law = ObstacleLaw::kSmooth;
      params.reference_period = static_cast<decltype(params.reference_period)>(o_.period_s);
    };
    for (int r = 0; r < robotCount(); ++r) {
      node::NodeConfig nc;
      nc.robot_id = static_cast<std::uint8_t>(r + 1);
      nc.robot_session = o_.live ? static_cast<std::uint32_t>(linux_target::randomSessionId())
                                 : static_cast<std::uint32_t>(1000 + r);
      if (nc.robot_session == 0) nc.robot_session = 1;
      // The robots plan one after another in this process, so the last
      // proposal leaves a few milliseconds into the cycle: the agreement is
      // awaited up to half the period (the node's 2 ms default suits robots
      // planning side by side).
      nc.agreement_deadline_ns = static_cast<std::int64_t>(o_.period_s * 0.5e9);
      const auto i = static_cast<std::size_t>(r);
      robots_.push_back(makeSimArm<Scalar>(layout_.models[i], nc, auth_, layout_.robots[i],
                                           o_.coordinated, layout_.q_start[i], kDt, configure));
      if (o_.live) {
        udp_.push_back(std::make_unique<linux_target::UdpTransport>());
        if (udp_.back()->open("127.0.0.1", hub_port_) != Status::kOk)
          throw SimError("cannot open the robots' UDP socket to the hub");
      }
    }
    pending_.resize(robots_.size());
    reports_.resize(robots_.size());
    plan_ms_.assign(robots_.size(), 0.0);
  }

  void scan(double t) {
    const std::vector<double> ranges = hokuyo_.rangesByStep(world_);
    if (o_.live)
      scip_->setExternalRanges(ranges);
    else
      feed_->pushScan(hokuyo_.toScan(ranges, t));
  }

  /// The live test's fault: the hub killed once, started again later.
  void hubFault(double t) {
    if (!hub_down_ && restarts_ == 0 && t >= o_.kill_hub_at_s) {
      live_hub_->kill();
      hub_down_ = true;
    } else if (hub_down_ && t >= o_.kill_hub_at_s + o_.hub_down_s) {
      live_hub_->restart();
      hub_down_ = false;
      ++restarts_;
      meter_.countHubRestart();
    }
  }

  /// One planner cycle of every robot: propose, agree, plan.
  void planCycle(long tick) {
    const std::int64_t now_ns = tick * 1'000'000;
    const auto cycle_wall = Clock::now();
    std::vector<JointVector<Scalar>> q_now(robots_.size());
    std::vector<double> spent(robots_.size(), 0.0);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      q_now[i] = world_.q(static_cast<int>(i)).cast<Scalar>();
      std::size_t n = 0;
      const auto t0 = Clock::now();
      reports_[i] = robots_[i]->beginCycle(q_now[i], goal(), buf_.data(), buf_.size(), n);
      spent[i] += secondsSince(t0);
      if (n > 0) propose(i, n, now_ns);
    }
    if (o_.live) {
      awaitAgreements(cycle_wall, now_ns);
    } else {
      out_.clear();
      core_->tick(now_ns, out_);
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const auto t0 = Clock::now();
      JointVector<Scalar> q_ref = q_now[i];
      robots_[i]->finishCycle(q_now[i], now_ns, q_ref, reports_[i]);
      spent[i] += secondsSince(t0);
      plan_ms_[i] = spent[i] * 1e3;
      meter_.addPlanTime(plan_ms_[i]);
      meter_.countCycle(reports_[i].mode);
      pending_[i] = Pending{tick + latency_ticks_, q_ref, reports_[i]};
    }
    if (o_.live) {
      // Live: the references take effect when they are ready, all on the
      // same tick (on their own computers the robots would plan side by side).
      const long ready = std::max(1L, std::lround(std::ceil(secondsSince(cycle_wall) / kDt)));
      for (Pending& p : pending_) p.tick = tick + ready;
    }
  }

  Transform<Scalar> goal() const { return layout_.w_T_obj.template cast<Scalar>(); }

  /// Robot i's proposal to the hub (lockstep: the agreements it completes go
  /// straight to the nodes they are addressed to).
  void propose(std::size_t i, std::size_t n, std::int64_t now_ns) {
    if (o_.live) {
      (void)udp_[i]->send(buf_.data(), n);
      return;
    }
    out_.clear();
    const auto port = static_cast<std::uint16_t>(kFirstRobotPort + i);
    core_->onDatagram(buf_.data(), n, hub::Endpoint{kLoopback, port}, now_ns, out_);
    for (const hub::Outgoing& g : out_) {
      const int to = g.to.port - kFirstRobotPort;
      if (to >= 0 && to < robotCount())
        (void)robots_[static_cast<std::size_t>(to)]->onDatagram(g.bytes.data(), g.bytes.size(),
                                                                now_ns);
    }
  }

  /// Live: this cycle's agreements on every robot's socket, up to the deadline.
  void awaitAgreements(Clock::time_point cycle_wall, std::int64_t now_ns) {
    const double deadline_s =
        static_cast<double>(robots_[0]->config().agreement_deadline_ns) * 1e-9;
    while (secondsSince(cycle_wall) < deadline_s) {
      bool all = true;
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        SimArm<Scalar>& node = *robots_[i];
        if (node.agreedThisCycle()) continue;
        all = false;
        const std::size_t got = udp_[i]->receive(buf_.data(), buf_.size(), 100'000);
        if (got > 0) (void)node.onDatagram(buf_.data(), got, now_ns);
      }
      if (all) return;
    }
  }

  void applyDueReferences(long tick) {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Pending& p = pending_[i];
      if (p.tick < 0 || tick < p.tick) continue;
      robots_[i]->applyReference(p.report, p.q_ref, o_.smoothing_s);
      p.tick = -1;
    }
  }

  /// One physics step under the joint controllers.
  void physicsStep() {
    world_.stepBegin();
    for (int r = 0; r < robotCount(); ++r) {
      bool saturated = false;
      world_.setTorque(r, robots_[static_cast<std::size_t>(r)]->torque(
                              world_.q(r), world_.qdot(r), world_.armBias(r), saturated));
    }
    world_.stepEnd();
  }

  void record(double t, const StepSample& s, RunCsv& csv, RunResult& result) {
    std::vector<RobotRow> rows(robots_.size());
    std::vector<double> trajectory;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const PlanCosts<Scalar> c = robots_[i]->lastCosts();
      rows[i] = RobotRow{reports_[i].round, node::toString(reports_[i].mode), c.trp, c.obs, c.mpb,
                         plan_ms_[i]};
      const JointVector<double> q = world_.q(static_cast<int>(i));
      trajectory.insert(trajectory.end(), q.data(), q.data() + q.size());
    }
    trajectory.push_back(s.load.tension);
    result.trajectory.push_back(std::move(trajectory));
    csv.row(t, s, world_, rows);
  }

  void progress(double t, double wall_s) const {
    char line[160];
    std::snprintf(line, sizeof line, "[%s %s %s] %5.1f s of %.1f s, real-time factor %.2f",
                  mode_.c_str(), toString(o_.object), o_.live ? "live" : "lockstep", t,
                  routine_.duration_s, t / std::max(1e-9, wall_s));
    o_.progress(line);
  }

  const Routine& routine_;
  const ExperimentOptions& o_;
  std::string mode_;
  TeamLayout layout_;
  World world_;
  VirtualHokuyo hokuyo_;
  std::string key_path_;
  linux_target::SodiumAuthenticator auth_;
  RunMeter meter_;
  long cycle_ticks_ = 10;
  long latency_ticks_ = 3;

  // The hub: in memory (lockstep) or the coop-hub process (live).
  hub::HubConfig hub_config_;
  std::ofstream hub_log_;
  std::unique_ptr<hub::HubCore> core_;
  std::unique_ptr<hub::LaserFeed> feed_;
  std::vector<hub::Outgoing> out_;
  std::unique_ptr<laser::ScipSimulator> scip_;
  std::unique_ptr<LiveHub> live_hub_;
  std::uint16_t hub_port_ = 0;
  bool hub_down_ = false;
  int restarts_ = 0;

  std::vector<std::unique_ptr<SimArm<Scalar>>> robots_;
  std::vector<std::unique_ptr<linux_target::UdpTransport>> udp_;
  std::vector<Pending> pending_;
  std::vector<node::CycleReport<Scalar>> reports_;  ///< each robot's last cycle
  std::vector<double> plan_ms_;                     ///< each robot's last planner time
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf_{};
};

}  // namespace

RunResult runExperiment(const Routine& routine, const ExperimentOptions& options) {
  if (options.use_float) return TeamRun<float>(routine, options).run();
  return TeamRun<double>(routine, options).run();
}

}  // namespace coop::sim
