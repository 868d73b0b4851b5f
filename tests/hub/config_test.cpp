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

}  // namespace
}  // namespace coop::hub
