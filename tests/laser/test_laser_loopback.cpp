// End to end on loopback: the SCIP emulator -> TCP (or a pseudo-terminal as
// the serial line) -> LaserClient -> ObstacleExtractor. Every wait is bounded.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include "coop/laser/error.hpp"
#include "coop/laser/laser_client.hpp"
#include "coop/laser/obstacle_extractor.hpp"
#include "coop/laser/scip_simulator.hpp"

namespace coop::laser {
namespace {

Scene emptyPaperScene() {
  Scene s = Scene::paperDefault();
  s.sticks.clear();
  return s;
}

Stick stickAt(double x, double z) {
  Stick s;
  s.from = s.to = Vec3d(x, 0.0, z);
  return s;
}

LaserClientConfig fastConfig() {
  LaserClientConfig c;
  c.backoff_initial_s = 0.05;
  c.backoff_max_s = 0.2;
  c.stale_timeout_s = 0.2;
  return c;
}

/// Waits up to timeout_s for pred().
template <typename Pred>
bool eventually(Pred pred, double timeout_s) {
  const double end = LaserClient::steadySecondsNow() + timeout_s;
  while (LaserClient::steadySecondsNow() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

struct Loopback {
  explicit Loopback(const Scene& scene, SimOptions options = {},
                    LaserClientConfig config = fastConfig())
      : sim(scene, options) {
    sim.listenTcp("127.0.0.1", 0);
    client = std::make_unique<LaserClient>(makeTcpTransport("127.0.0.1", sim.port()), config);
    client->start();
  }
  ~Loopback() {
    client->stop();
    sim.stop();
  }
  /// Next scan after `seq` (updates it); fails the test on a timeout.
  Scan next(std::uint64_t& seq, double timeout_s = 3.0) {
    Scan s;
    std::uint64_t got = 0;
    EXPECT_TRUE(client->waitForScan(s, got, seq, timeout_s));
    seq = got;
    return s;
  }
  ScipSimulator sim;
  std::unique_ptr<LaserClient> client;
};

TEST(LaserLoopback, HandshakeReadsTheSensorAndStreamsScans) {
  Loopback lb(emptyPaperScene());
  std::uint64_t seq = 0;
  std::vector<std::uint32_t> stamps;
  for (int i = 0; i < 12; ++i) stamps.push_back(lb.next(seq).sensor_time_ms);
  const SensorParams p = lb.client->params();
  EXPECT_EQ(p.model, "UTM-30LX");
  EXPECT_EQ(p.dmin, 23u);
  EXPECT_EQ(p.dmax, 60000u);
  EXPECT_EQ(p.ares, 1440);
  EXPECT_EQ(p.amax, 1080);
  EXPECT_EQ(p.afrt, 540);
  EXPECT_EQ(p.scan_rpm, 2400);
  EXPECT_EQ(lb.client->version().at("PROT"), "SCIP 2.0");
  Scan s;
  std::uint64_t latest = 0;
  ASSERT_TRUE(lb.client->latestScan(s, latest));
  EXPECT_EQ(s.size(), 1081u);
  // One scan per 25 ms of sensor time (median of the intervals).
  std::vector<std::uint32_t> gaps;
  for (std::size_t i = 1; i < stamps.size(); ++i) gaps.push_back(stamps[i] - stamps[i - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2),
                   gaps.end());
  EXPECT_NEAR(gaps[gaps.size() / 2], 25.0, 3.0);
  EXPECT_FALSE(lb.client->isStale());
  EXPECT_EQ(lb.client->stats().decoder.checksum_errors, 0u);
}

TEST(LaserLoopback, SticksAreFoundWithin1cmAndTheRobotsGiveNoObstacle) {
  Loopback lb(emptyPaperScene());
  ExtractorConfig config;
  config.mount = Scene::paperDefault().mount;
  ObstacleExtractor ex(config);
  ex.setRobotBodies(Scene::paperRobots());
  std::uint64_t seq = 0;
  while (!ex.backgroundReady()) {
    const Scan s = lb.next(seq);
    EXPECT_TRUE(ex.update(s, s.host_time_s).empty());
  }
  // Nothing but the robots and the room: no obstacle.
  std::vector<TrackedObstacle> tracks;
  for (int i = 0; i < 8; ++i) {
    const Scan s = lb.next(seq);
    tracks = ex.update(s, s.host_time_s);
    EXPECT_TRUE(tracks.empty());
  }
  const std::vector<Vec3d> truth = {Vec3d(0.478, 0, 0.85), Vec3d(0.20, 0, 0.95),
                                    Vec3d(0.85, 0, 0.95)};
  Scene scene = emptyPaperScene();
  for (const Vec3d& p : truth) scene.sticks.push_back(stickAt(p.x(), p.z()));
  lb.sim.setScene(scene);
  for (int i = 0; i < 8; ++i) {
    const Scan s = lb.next(seq);
    tracks = ex.update(s, s.host_time_s);
  }
  ASSERT_EQ(tracks.size(), truth.size());
  for (const Vec3d& p : truth) {
    double best = 1e9;
    for (const auto& tr : tracks) best = std::min(best, (tr.position - p).norm());
    EXPECT_LT(best, 0.01) << p.transpose();
  }
}

TEST(LaserLoopback, AMovingStickIsTracked) {
  // Every scan is kept (the callback runs on the client's thread) and
  // processed afterwards, so a slow machine cannot make the test skip scans.
  std::mutex mutex;
  std::vector<Scan> scans;
  ScipSimulator sim(emptyPaperScene(), SimOptions{});
  sim.listenTcp("127.0.0.1", 0);
  LaserClient client(makeTcpTransport("127.0.0.1", sim.port()), fastConfig());
  client.setScanCallback([&](const Scan& s) {
    std::lock_guard<std::mutex> lock(mutex);
    scans.push_back(s);
  });
  client.start();
  ExtractorConfig config;
  config.mount = Scene::paperDefault().mount;
  auto collected = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return scans.size();
  };
  ASSERT_TRUE(
      eventually([&] { return collected() >= std::size_t(config.background_scans) + 2; }, 10.0));
  Scene scene = emptyPaperScene();
  Stick stick;
  stick.from = Vec3d(0.15, 0, 0.85);
  stick.to = Vec3d(0.80, 0, 0.85);
  stick.period_s = 4.0;
  scene.sticks = {stick};
  sim.setScene(scene);
  const std::size_t before = collected();
  ASSERT_TRUE(eventually([&] { return collected() >= before + 80; }, 20.0));
  client.stop();
  sim.stop();

  ObstacleExtractor ex(config);
  ex.setRobotBodies(Scene::paperRobots());
  int id = -1, checked = 0, same_id = 0;
  double max_err = 0.0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const Scan& s = scans[i];
    // Timing on the sensor's own clock: the scene was rendered at that time.
    const double t = s.sensor_time_ms * 1e-3;
    const auto tracks = ex.update(s, t);
    if (i < before + 10) continue;  // learning, then the stick appears and is confirmed
    ASSERT_EQ(tracks.size(), 1u) << "scan " << i;
    if (id < 0) id = tracks[0].id;
    same_id += tracks[0].id == id;
    max_err = std::max(max_err, (tracks[0].position - stick.positionAt(t)).norm());
    ++checked;
  }
  EXPECT_GE(checked, 70);
  EXPECT_EQ(same_id, checked);
  EXPECT_LT(max_err, 0.02);
}

TEST(LaserLoopback, FaultyFramesAreCountedAndTheStreamGoesOn) {
  SimOptions o;
  o.faults.bad_checksum_every = 5;
  o.faults.truncate_every = 7;
  o.faults.error_status_every = 11;
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.478, 0.9)};
  Loopback lb(scene, o);
  std::uint64_t seq = 0;
  for (int i = 0; i < 40; ++i) {
    const Scan s = lb.next(seq);
    ASSERT_EQ(s.size(), 1081u);
    // Every delivered scan is intact: the stick's beam straight down is there.
    EXPECT_NEAR(s.ranges_m[540], 1.2f - 0.9f - 0.015f, 0.0015f);
  }
  const auto st = lb.client->stats();
  EXPECT_GT(st.decoder.checksum_errors, 0u);
  EXPECT_GT(st.decoder.dropped_scans, 0u);
  EXPECT_GT(st.decoder.resyncs, 0u);
  EXPECT_GT(st.decoder.error_status, 0u);
  EXPECT_EQ(st.connects, 1u);  // no reconnect needed
  // 1/5 + 1/7 + 1/11 of the scans lost, none of the others (truncation can
  // also take the frame after it only when it cuts at its very end).
  EXPECT_GE(st.scans * 10, lb.sim.scansSent() * 5);
}

TEST(LaserLoopback, ADisconnectFlagsStaleAndRecovers) {
  SimOptions o;
  o.faults.down_s = 0.5;  // the "sensor" refuses connections for 0.5 s
  Loopback lb(emptyPaperScene(), o);
  std::uint64_t seq = 0;
  (void)lb.next(seq);
  EXPECT_FALSE(lb.client->isStale());
  lb.sim.dropClient();
  EXPECT_TRUE(eventually([&] { return lb.client->isStale(); }, 2.0));
  EXPECT_TRUE(eventually([&] { return !lb.client->isStale(); }, 5.0));
  const auto st = lb.client->stats();
  EXPECT_GE(st.connects, 2u);
  EXPECT_GE(st.disconnects, 1u);
  EXPECT_GE(lb.sim.connections(), 2u);
  (void)lb.next(seq);
}

TEST(LaserLoopback, ReconnectsWithBackOffUntilTheSensorAppears) {
  std::uint16_t port = 0;
  {
    ScipSimulator probe(emptyPaperScene(), SimOptions{});
    probe.listenTcp("127.0.0.1", 0);
    port = probe.port();
  }
  LaserClient client(makeTcpTransport("127.0.0.1", port), fastConfig());
  client.start();
  EXPECT_TRUE(eventually([&] { return client.stats().connect_failures >= 3; }, 3.0));
  EXPECT_TRUE(client.isStale());
  ScipSimulator sim(emptyPaperScene(), SimOptions{});
  sim.listenTcp("127.0.0.1", port);
  Scan s;
  std::uint64_t seq = 0;
  EXPECT_TRUE(client.waitForScan(s, seq, 0, 5.0));
  EXPECT_FALSE(client.isStale());
  client.stop();
  sim.stop();
}

TEST(LaserLoopback, AsksForTheStepRangeThePpReplyGives) {
  SimOptions o;
  o.params.amax = 700;  // the client asks for AMIN..AMAX from PP: still valid
  Loopback lb(emptyPaperScene(), o);
  std::uint64_t seq = 0;
  EXPECT_EQ(lb.next(seq).size(), 701u);
}

TEST(LaserLoopback, AConfiguredStepRangeAndClusterAreRequested) {
  LaserClientConfig c = fastConfig();
  c.start_step = 180;
  c.end_step = 900;
  c.cluster = 2;
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.478, 0.9)};
  Loopback lb(scene, SimOptions{}, c);
  std::uint64_t seq = 0;
  const Scan s = lb.next(seq);
  ASSERT_EQ(s.size(), 361u);  // ceil(721 / 2)
  EXPECT_EQ(s.first_step, 180);
  EXPECT_EQ(s.cluster, 2);
  // Beam 180 covers steps 540 and 541 (straight down): it sees the stick.
  EXPECT_NEAR(s.angle(180), 0.5 * 2.0 * Scan::kPiD / 1440.0, 1e-12);
  EXPECT_NEAR(s.ranges_m[180], 1.2f - 0.9f - 0.015f, 0.0015f);
}

TEST(LaserLoopback, TheSerialTransportWorksOverAPseudoTerminal) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave = ::ptsname(master);
  ScipSimulator sim(emptyPaperScene(), SimOptions{});
  sim.serveFd(master);
  LaserClient client(makeTransport("serial:" + slave + ":115200"), fastConfig());
  client.start();
  Scan s;
  std::uint64_t seq = 0;
  EXPECT_TRUE(client.waitForScan(s, seq, 0, 5.0));
  EXPECT_EQ(s.size(), 1081u);
  EXPECT_EQ(client.params().ares, 1440);
  client.stop();
  sim.stop();
}

TEST(Transport, ParsesEndpoints) {
  EXPECT_EQ(makeTransport("tcp:127.0.0.1:10941")->describe(), "tcp:127.0.0.1:10941");
  EXPECT_EQ(makeTransport("127.0.0.1")->describe(), "tcp:127.0.0.1:10940");
  EXPECT_EQ(makeTransport("/dev/ttyACM0")->describe(), "serial:/dev/ttyACM0");
  EXPECT_EQ(makeTransport("serial:/dev/ttyUSB1:115200")->describe(), "serial:/dev/ttyUSB1");
  EXPECT_THROW(makeTransport("tcp:host:notaport"), LaserError);
  EXPECT_THROW(makeTransport("serial:/dev/ttyACM0:12345"), LaserError);
}

}  // namespace
}  // namespace coop::laser
