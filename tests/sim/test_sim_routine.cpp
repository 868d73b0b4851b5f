// Routine files: strict keys, checked values, the stick's path.
#include <gtest/gtest.h>

#include <string>

#include "routine.hpp"
#include "sim_error.hpp"

namespace coop::sim {
namespace {

std::string errorOf(const std::string& json) {
  try {
    (void)Routine::fromJson(json, "r.json");
  } catch (const SimError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kGood =
    R"({"name": "t", "duration_s": 4, "stick": {"radius": 0.02, "keyframes": [
        {"t": 0, "x": 0.5, "z": 1.6}, {"t": 1, "x": 0.1, "z": 0.8}, {"t": 2, "x": 0.1, "z": 0.8}]}})";

TEST(SimRoutine, StickMovesSmoothlyBetweenKeyframesAndHolds) {
  const Routine r = Routine::fromJson(kGood, "r.json");
  EXPECT_EQ(r.name, "t");
  EXPECT_DOUBLE_EQ(r.duration_s, 4.0);
  EXPECT_TRUE(r.stickAt(-1).isApprox(Vec3<double>(0.5, 0, 1.6)));
  EXPECT_TRUE(r.stickAt(0.5).isApprox(Vec3<double>(0.3, 0, 1.2)));  // smoothstep midpoint
  EXPECT_TRUE(r.stickAt(1.5).isApprox(Vec3<double>(0.1, 0, 0.8)));
  EXPECT_TRUE(r.stickAt(9).isApprox(Vec3<double>(0.1, 0, 0.8)));
  // At rest at a keyframe: the smoothstep's slope vanishes there.
  EXPECT_LT((r.stickAt(1.0 - 1e-4) - r.stickAt(1.0)).norm(), 1e-6);
}

TEST(SimRoutine, UnknownKeyIsNamedWithItsPath) {
  std::string bad = kGood;
  bad.replace(bad.find("\"z\": 0.8}, {\"t\": 2"), 8, "\"zz\": 0.8");
  EXPECT_NE(errorOf(bad).find("stick.keyframes[1].zz: unknown key"), std::string::npos)
      << errorOf(bad);
  EXPECT_NE(errorOf(R"({"duration_s": 1, "stik": {}})").find("stik: unknown key"),
            std::string::npos);
}

TEST(SimRoutine, BadValuesAreRefused) {
  EXPECT_NE(errorOf("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(R"({"duration_s": -1, "stick": {"keyframes": [{"t":0,"x":0,"z":0}]}})")
                .find("duration_s: must be"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"duration_s": 1, "stick": {"keyframes": [{"t":0,"x":"a","z":0}]}})")
                .find("stick.keyframes[0].x: expected a number"),
            std::string::npos);
  EXPECT_NE(
      errorOf(
          R"({"duration_s": 1, "stick": {"keyframes": [{"t":1,"x":0,"z":0},{"t":1,"x":0,"z":0}]}})")
          .find("times must increase"),
      std::string::npos);
  EXPECT_NE(errorOf(R"({"duration_s": 1, "stick": {"keyframes": [{"t":0,"x":0}]}})")
                .find("stick.keyframes[0].z: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"duration_s": 1})").find("stick: missing"), std::string::npos);
}

TEST(SimRoutine, MissingFileIsAClearError) {
  try {
    (void)Routine::fromFile("/nonexistent/routine.json");
    FAIL();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the routine file /nonexistent/routine.json"),
              std::string::npos);
  }
}

TEST(SimRoutine, ShippedRoutinesParse) {
  for (const char* name : {"paper", "short"}) {
    const Routine r =
        Routine::fromFile(std::string(COOP_SIM_DATA_DIR) + "/routines/" + name + ".json");
    EXPECT_EQ(r.name, name);
    EXPECT_GT(r.keyframes.size(), 3u);
  }
}

}  // namespace
}  // namespace coop::sim
