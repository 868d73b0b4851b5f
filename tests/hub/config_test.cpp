#include "coop/hub/config.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "coop/hub/hub_error.hpp"
#include "coop/hub/udp_hub.hpp"

namespace coop::hub {
namespace {

TEST(HubConfig, ParsesEveryKey) {
  const HubConfig c = parseConfig(
      "# a comment\n"
      "listen_address = 127.0.0.1\n"
      "listen_port = 0   # any free port\n"
      "robots = 2, 3,4\n"
      "key_file = /etc/coop/key\n"
      "robot_timeout_ms = 250\n"
      "max_round_lag = 10\n"
      "stats_interval_s = 0.5\n"
      "obstacle = point 0.5 0 0.3\n"
      "obstacle = line 0.2 0 0  0 2 0\n"
      "obstacles_stale = true\n"
      "port_file = /tmp/port\n"
      "round_log = /tmp/rounds.csv\n");
  EXPECT_EQ(c.listen_address, "127.0.0.1");
  EXPECT_EQ(c.listen_port, 0);
  EXPECT_EQ(c.robots, (std::vector<std::uint8_t>{2, 3, 4}));
  EXPECT_EQ(c.key_file, "/etc/coop/key");
  EXPECT_EQ(c.robot_timeout_ns, 250000000);
  EXPECT_EQ(c.max_round_lag, 10u);
  EXPECT_DOUBLE_EQ(c.stats_interval_s, 0.5);
  ASSERT_EQ(c.obstacles.size(), 2u);
  EXPECT_EQ(c.obstacles[1].kind, ObstacleKind::kLine);
  EXPECT_DOUBLE_EQ(c.obstacles[1].dir.y(), 1.0);
  EXPECT_TRUE(c.obstacles_stale);
  EXPECT_EQ(c.port_file, "/tmp/port");
  EXPECT_EQ(c.round_log, "/tmp/rounds.csv");
}

TEST(HubConfig, JoinReplyLimits) {
  const HubConfig d = parseConfig("robots = 2, 3\nkey_file = k\n");
  EXPECT_DOUBLE_EQ(d.join_reply_burst, 3.0);
  EXPECT_DOUBLE_EQ(d.join_reply_rate_hz, 2.0);
  const HubConfig c =
      parseConfig("robots = 2, 3\nkey_file = k\njoin_reply_burst = 1\njoin_reply_rate_hz = 0.5\n");
  EXPECT_DOUBLE_EQ(c.join_reply_burst, 1.0);
  EXPECT_DOUBLE_EQ(c.join_reply_rate_hz, 0.5);
  for (const char* bad : {"join_reply_burst = 0\n", "join_reply_burst = 1.5\n",
                          "join_reply_rate_hz = 0\n", "join_reply_rate_hz = nan\n"})
    EXPECT_THROW(parseConfig(std::string("robots = 2, 3\nkey_file = k\n") + bad), HubError) << bad;
}

TEST(HubConfig, RejectsBadFilesWithTheLineNumber) {
  const std::string ok = "robots = 2, 3\nkey_file = k\n";
  EXPECT_NO_THROW(parseConfig(ok));
  for (const char* bad :
       {"robots = 2\nkey_file = k\n", "robots = 1,2,3,4,5,6,7,8,9\nkey_file = k\n",
        "robots = 2, 3\n", "key_file = k\n", "robots = 2, 0\nkey_file = k\n",
        "robots = 2, 3\nkey_file = k\nlisten_port = 70000\n",
        "robots = 2, 3\nkey_file = k\nfrobnicate = 1\n",
        "robots = 2, 3\nkey_file = k\nobstacle = point 1 2\n",
        "robots = 2, 3\nkey_file = k\nrobot_timeout_ms = soon\n",
        "robots = 2, 3\nkey_file = k\nno equals sign\n"}) {
    EXPECT_THROW(parseConfig(bad), HubError) << bad;
  }
  try {
    parseConfig("robots = 2, 3\nkey_file = k\nfrobnicate = 1\n");
  } catch (const HubError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

class HubKeyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/coop_hub_key_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    config_.robots = {2, 3};
    config_.listen_address = "127.0.0.1";
    config_.listen_port = 0;
    config_.key_file = dir_ + "/key";
  }
  void TearDown() override {
    ::unlink(config_.key_file.c_str());
    ::rmdir(dir_.c_str());
  }
  std::string refusal() {
    try {
      UdpHub hub(config_, [](const std::string&) {});
    } catch (const HubError& e) {
      return e.what();
    }
    return "";
  }
  void writeKey(const std::string& text, mode_t mode) {
    ::unlink(config_.key_file.c_str());
    std::ofstream(config_.key_file) << text;
    ASSERT_EQ(::chmod(config_.key_file.c_str(), mode), 0);
  }
  std::string dir_;
  HubConfig config_;
};

TEST_F(HubKeyFileTest, RefusesToStartWithAMissingShortOrReadableKey) {
  EXPECT_NE(refusal().find("does not exist"), std::string::npos) << refusal();
  writeKey(std::string(40, 'a'), 0600);
  EXPECT_NE(refusal().find("fewer than 64"), std::string::npos) << refusal();
  writeKey(std::string(64, 'a'), 0644);
  EXPECT_NE(refusal().find("group or others"), std::string::npos) << refusal();
  writeKey(std::string(64, 'a'), 0600);
  EXPECT_EQ(refusal(), "");
}

TEST(HubConfig, ParsesTheLaserKeysAndRobotBases) {
  const HubConfig c = parseConfig(
      "robots = 1, 2\nkey_file = k\n"
      "laser_sensor = tcp:192.168.0.10:10940\n"
      "laser_mount_origin = 0.5 0 1.3\n"
      "laser_mount_forward = 0 0 -1\n"
      "laser_mount_normal = 0 -1 0\n"
      "laser_roi = -0.5 -0.2 0.0  1.5 0.2 1.5\n"
      "laser_background_scans = 0\n"
      "laser_body_radius_m = 0.1\n"
      "laser_object_radius_m = 0.15\n"
      "laser_stale_timeout_ms = 250\n"
      "laser_confirm_scans = 2\n"
      "laser_max_missed = 4\n"
      "laser_max_obstacles = 3\n"
      "robot_base = 1 0 0 0\n"
      "robot_base = 2 0.956 0 0\n"
      "status_file = /tmp/status.json\n"
      "status_interval_ms = 500\n");
  EXPECT_TRUE(c.laser.enabled());
  EXPECT_TRUE(c.hold_when_obstacles_stale);
  EXPECT_EQ(c.laser.sensor, "tcp:192.168.0.10:10940");
  EXPECT_DOUBLE_EQ(c.laser.mount_origin[2], 1.3);
  EXPECT_DOUBLE_EQ(c.laser.mount_normal[1], -1.0);
  ASSERT_TRUE(c.laser.has_roi);
  EXPECT_DOUBLE_EQ(c.laser.roi_min[0], -0.5);
  EXPECT_DOUBLE_EQ(c.laser.roi_max[2], 1.5);
  EXPECT_EQ(c.laser.background_scans, 0);
  EXPECT_DOUBLE_EQ(c.laser.body_radius_m, 0.1);
  EXPECT_DOUBLE_EQ(c.laser.object_radius_m, 0.15);
  EXPECT_DOUBLE_EQ(c.laser.stale_timeout_s, 0.25);
  EXPECT_EQ(c.laser.confirm_scans, 2);
  EXPECT_EQ(c.laser.max_missed, 4);
  EXPECT_EQ(c.laser.max_obstacles, 3);
  ASSERT_EQ(c.robot_bases.size(), 2u);
  EXPECT_EQ(c.robot_bases[1].id, 2);
  EXPECT_DOUBLE_EQ(c.robot_bases[1].p[0], 0.956);
  EXPECT_EQ(c.status_file, "/tmp/status.json");
  EXPECT_DOUBLE_EQ(c.status_interval_s, 0.5);
}

TEST(HubConfig, WithoutALaserNothingHoldsOnStaleObstacles) {
  const HubConfig c = parseConfig("robots = 1, 2\nkey_file = k\nobstacles_stale = true\n");
  EXPECT_FALSE(c.laser.enabled());
  EXPECT_FALSE(c.hold_when_obstacles_stale);
}

TEST(HubConfig, RejectsBadLaserKeys) {
  const std::string head = "robots = 1, 2\nkey_file = k\n";
  const std::string laser = head + "laser_sensor = tcp:127.0.0.1:10940\n";
  for (const std::string& bad : {head + "laser_body_radius_m = 0.1\n",  // no laser_sensor
                                 laser + "laser_mount_origin = 1 2\n",  // too few numbers
                                 laser + "laser_roi = 1 0 0 0 1 1\n",   // min > max
                                 laser + "laser_max_obstacles = 9\n",  // more than the wire carries
                                 laser + "laser_body_radius_m = -1\n",  // not positive
                                 laser + "laser_frobnicate = 1\n",      // unknown
                                 laser + "robot_base = 3 0 0 0\n",      // not a configured robot
                                 laser + "robot_base = 1 0 0 0\nrobot_base = 1 1 0 0\n"}) {
    EXPECT_THROW(parseConfig(bad), HubError) << bad;
  }
}

}  // namespace
}  // namespace coop::hub
