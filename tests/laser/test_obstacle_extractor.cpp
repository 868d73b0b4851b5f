// Scan -> obstacles on scans rendered from scenes with known truth (no network).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "coop/laser/error.hpp"
#include "coop/laser/obstacle_extractor.hpp"
#include "coop/laser/scip_simulator.hpp"

namespace coop::laser {
namespace {

constexpr double kDt = 0.025;

Scan render(const Scene& scene, double t) {
  ScipSimulator sim(scene, SimOptions{});
  const SensorParams p = SensorParams::utm30lx();
  RawScan raw;
  raw.command = "MD";
  raw.start_step = p.amin;
  raw.end_step = p.amax;
  raw.values = sim.render(p.amin, p.amax, 1, t);
  return Scan::fromRaw(raw, p, t);
}

Stick stickAt(double x, double z, double radius = 0.015) {
  Stick s;
  s.from = s.to = Vec3d(x, 0.0, z);
  s.radius = radius;
  return s;
}

/// The paper's scene without its stick.
Scene emptyPaperScene() {
  Scene s = Scene::paperDefault();
  s.sticks.clear();
  return s;
}

ExtractorConfig paperConfig() {
  ExtractorConfig c;
  c.mount = Scene::paperDefault().mount;
  return c;
}

/// Learns the background of `background`, then runs `scans` scans of `scene`.
std::vector<TrackedObstacle> run(ObstacleExtractor& ex, const Scene& background, const Scene& scene,
                                 int scans, double& t) {
  while (!ex.backgroundReady()) {
    (void)ex.update(render(background, t), t);
    t += kDt;
  }
  std::vector<TrackedObstacle> out;
  for (int i = 0; i < scans; ++i, t += kDt) out = ex.update(render(scene, t), t);
  return out;
}

TEST(ObstacleExtractor, FindsStaticSticksWithin1cm) {
  const std::vector<Vec3d> truth = {Vec3d(0.478, 0, 0.85), Vec3d(0.15, 0, 0.95),
                                    Vec3d(0.80, 0, 0.80),  Vec3d(1.3, 0, 0.9),
                                    Vec3d(-0.4, 0, 0.9),   Vec3d(0.478, 0, 0.6)};
  for (const Vec3d& at : truth) {
    Scene scene = emptyPaperScene();
    scene.sticks = {stickAt(at.x(), at.z())};
    ObstacleExtractor ex(paperConfig());
    ex.setRobotBodies(Scene::paperRobots());
    double t = 0.0;
    const auto tracks = run(ex, emptyPaperScene(), scene, 5, t);
    ASSERT_EQ(tracks.size(), 1u) << at.transpose();
    EXPECT_LT((tracks[0].position - at).norm(), 0.01) << tracks[0].position.transpose();
    EXPECT_NEAR(tracks[0].radius, 0.015, 0.005);
  }
}

TEST(ObstacleExtractor, AThickerStickIsStillCentred) {
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.6, 0.9, 0.04)};
  ObstacleExtractor ex(paperConfig());
  double t = 0.0;
  const auto tracks = run(ex, emptyPaperScene(), scene, 5, t);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].position - Vec3d(0.6, 0, 0.9)).norm(), 0.01);
}

TEST(ObstacleExtractor, ObstaclesAreLinesAlongTheScanPlaneNormal) {
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.5, 0.9)};
  ObstacleExtractor ex(paperConfig());
  double t = 0.0;
  const auto tracks = run(ex, emptyPaperScene(), scene, 5, t);
  ASSERT_EQ(tracks.size(), 1u);
  const auto set = ex.obstacleSet(tracks);
  ASSERT_EQ(set.size, 1u);
  EXPECT_EQ(set.items[0].kind, ObstacleKind::kLine);
  EXPECT_TRUE(set.items[0].isValid());
  EXPECT_NEAR(std::fabs(set.items[0].dir.dot(Vec3d::UnitY())), 1.0, 1e-12);
  // Its closest point to a point off the plane is the stick's crossing moved along Y.
  const Vec3d q = set.items[0].closestPoint(Vec3d(0.5, 0.3, 0.9));
  EXPECT_NEAR(q.y(), 0.3, 1e-9);
}

TEST(ObstacleExtractor, TheRobotsBodiesGiveNoObstacle) {
  // No background model: the robots are in the foreground of every scan, so
  // only the self-filter can remove them.
  // No size limit either: every body point must go.
  ExtractorConfig c = paperConfig();
  c.background_scans = 0;
  c.max_diameter_m = 10.0;
  c.roi_min = Vec3d(-0.7, -1, 0.05);  // above the table, inside the walls
  c.roi_max = Vec3d(1.7, 1, 2.0);
  const Scene robots = emptyPaperScene();
  {
    // Without the self-filter the bodies are obstacles: the scene does
    // exercise the filter.
    ObstacleExtractor unfiltered(c);
    double t = 0.0;
    const auto tracks = run(unfiltered, robots, robots, 6, t);
    EXPECT_FALSE(tracks.empty());
  }
  ObstacleExtractor ex(c);
  ex.setRobotBodies(Scene::paperRobots());
  double t = 0.0;
  EXPECT_TRUE(run(ex, robots, robots, 6, t).empty());
  EXPECT_TRUE(ex.clusters().empty());
  // A stick near (not on) the robots is still seen.
  Scene with_stick = robots;
  with_stick.sticks = {stickAt(0.478, 0.85)};
  const auto tracks = run(ex, robots, with_stick, 5, t);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].position - Vec3d(0.478, 0, 0.85)).norm(), 0.01);
}

TEST(ObstacleExtractor, MovedRobotBodiesAreFilteredWhereTheyAreNow) {
  // The background holds the robots where they were; then they move. Only the
  // POIs given to setRobotBodies say where the bodies are now.
  ExtractorConfig c = paperConfig();
  Scene moved = emptyPaperScene();
  std::vector<RobotBody> bodies = Scene::paperRobots();
  for (RobotBody& b : bodies) {
    for (std::size_t i = 1; i < b.pois.size(); ++i) b.pois[i] += Vec3d(0.0, 0.0, 0.12);
  }
  moved.robots = bodies;
  ObstacleExtractor ex(c);
  ex.setRobotBodies(bodies);
  double t = 0.0;
  EXPECT_TRUE(run(ex, emptyPaperScene(), moved, 6, t).empty());
  ObstacleExtractor stale_bodies(c);
  stale_bodies.setRobotBodies(Scene::paperRobots());
  t = 0.0;
  EXPECT_FALSE(run(stale_bodies, emptyPaperScene(), moved, 6, t).empty());
}

TEST(ObstacleExtractor, NonFiniteRobotPointsAreIgnored) {
  // A robot reporting NaN POIs must not disable the filter for the others
  // nor swallow the whole scan.
  std::vector<RobotBody> bodies = Scene::paperRobots();
  RobotBody broken;
  broken.pois = {Vec3d(0.5, 0, 0.9), Vec3d::Constant(std::numeric_limits<double>::quiet_NaN())};
  bodies.push_back(broken);
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.15, 0.95)};
  ObstacleExtractor ex(paperConfig());
  ex.setRobotBodies(bodies);
  double t = 0.0;
  const auto tracks = run(ex, emptyPaperScene(), scene, 5, t);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].position - Vec3d(0.15, 0, 0.95)).norm(), 0.01);
}

TEST(ObstacleExtractor, TheLearnedBackgroundIsSubtracted) {
  Scene background = emptyPaperScene();
  // A 10 cm shelf on the back wall would look like a thick stick.
  background.walls.push_back(Wall{Vec3d(1.2, 0, 1.0), Vec3d(1.3, 0, 1.0)});
  ObstacleExtractor ex(paperConfig());
  ex.setRobotBodies(Scene::paperRobots());
  double t = 0.0;
  EXPECT_TRUE(run(ex, background, background, 6, t).empty());
  ExtractorConfig no_bg = paperConfig();
  no_bg.background_scans = 0;
  ObstacleExtractor control(no_bg);
  control.setRobotBodies(Scene::paperRobots());
  double t2 = 0.0;
  EXPECT_FALSE(run(control, background, background, 6, t2).empty());
}

TEST(ObstacleExtractor, TheBackgroundIgnoresAStickPassingWhileLearning) {
  // The median over the learning scans ignores a stick present in few of them.
  Scene passing = emptyPaperScene();
  Stick s = stickAt(0.5, 0.9);
  s.vanish_s = 0.1;  // in 4 of the 20 learning scans
  passing.sticks = {s};
  Scene later = emptyPaperScene();
  later.sticks = {stickAt(0.5, 0.9)};
  ObstacleExtractor ex(paperConfig());
  double t = 0.0;
  const auto tracks = run(ex, passing, later, 5, t);
  ASSERT_EQ(tracks.size(), 1u);
}

TEST(ObstacleExtractor, TheRegionOfInterestLimitsDetection) {
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.3, 0.9), stickAt(1.4, 0.9)};
  ExtractorConfig c = paperConfig();
  c.roi_min = Vec3d(-0.2, -1.0, 0.0);
  c.roi_max = Vec3d(1.2, 1.0, 1.5);
  ObstacleExtractor ex(c);
  double t = 0.0;
  const auto tracks = run(ex, emptyPaperScene(), scene, 5, t);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].position.x(), 0.3, 0.01);
}

TEST(ObstacleExtractor, ATrackMustPersistAndDisappearsAfterMissedScans) {
  Scene scene = emptyPaperScene();
  scene.sticks = {stickAt(0.5, 0.9)};
  ExtractorConfig c = paperConfig();
  ObstacleExtractor ex(c);
  double t = 0.0;
  (void)run(ex, emptyPaperScene(), emptyPaperScene(), 0, t);
  for (int i = 1; i < c.confirm_scans; ++i, t += kDt) {
    EXPECT_TRUE(ex.update(render(scene, t), t).empty()) << "scan " << i;
  }
  auto tracks = ex.update(render(scene, t), t);
  t += kDt;
  ASSERT_EQ(tracks.size(), 1u);
  const int id = tracks[0].id;
  // Missed scans: it coasts for max_missed scans, then it is gone.
  for (int i = 1; i <= c.max_missed; ++i, t += kDt) {
    tracks = ex.update(render(emptyPaperScene(), t), t);
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].id, id);
    EXPECT_EQ(tracks[0].missed, i);
  }
  EXPECT_TRUE(ex.update(render(emptyPaperScene(), t), t).empty());
}

TEST(ObstacleExtractor, AMovingStickIsTrackedWithItsVelocity) {
  Scene scene = emptyPaperScene();
  Stick s;
  s.from = Vec3d(0.15, 0, 0.85);
  s.to = Vec3d(0.80, 0, 0.85);
  s.period_s = 6.0;
  scene.sticks = {s};
  ObstacleExtractor ex(paperConfig());
  ex.setRobotBodies(Scene::paperRobots());
  double t = 0.0;
  (void)run(ex, emptyPaperScene(), emptyPaperScene(), 0, t);
  int id = -1;
  int checked = 0;
  const double t_start = t;
  for (; t < t_start + 3.0; t += kDt) {
    const auto tracks = ex.update(render(scene, t), t);
    if (t < t_start + 0.5) continue;  // let the velocity estimate settle
    ASSERT_EQ(tracks.size(), 1u) << "t = " << t;
    if (id < 0) id = tracks[0].id;
    EXPECT_EQ(tracks[0].id, id);
    EXPECT_LT((tracks[0].position - s.positionAt(t)).norm(), 0.01) << "t = " << t;
    EXPECT_LT((tracks[0].velocity - s.velocityAt(t)).norm(), 0.05) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 90);
}

TEST(ObstacleExtractor, ReturnsAtMostKMaxObstaclesNearestToTheRobotsFirst) {
  Scene scene = emptyPaperScene();
  scene.sticks.clear();
  for (int i = 0; i < 12; ++i) scene.sticks.push_back(stickAt(-0.5 + 0.2 * i, 0.95));
  ObstacleExtractor ex(paperConfig());
  ex.setRobotBodies(Scene::paperRobots());
  double t = 0.0;
  const auto tracks = run(ex, emptyPaperScene(), scene, 5, t);
  ASSERT_EQ(tracks.size(), kMaxObstacles);
  // The kept sticks are the 8 nearest to any body capsule axis.
  auto distance = [](const Vec3d& p) {
    double best = 1e9;
    for (const RobotBody& b : Scene::paperRobots()) {
      for (std::size_t i = 0; i + 1 < b.pois.size(); ++i) {
        const Vec3d ab = b.pois[i + 1] - b.pois[i];
        const double u = std::clamp((p - b.pois[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - b.pois[i] - u * ab).norm());
      }
    }
    return best;
  };
  std::vector<double> all;
  for (const Stick& st : scene.sticks) all.push_back(distance(st.from));
  std::sort(all.begin(), all.end());
  for (const auto& tr : tracks) EXPECT_LE(distance(tr.position), all[kMaxObstacles - 1] + 0.01);
  for (std::size_t i = 1; i < tracks.size(); ++i) {
    EXPECT_LE(distance(tracks[i - 1].position), distance(tracks[i].position) + 1e-9);
  }
  EXPECT_EQ(ex.obstacleSet(tracks).size, kMaxObstacles);
}

TEST(ObstacleExtractor, NoisyRangesStillGiveTheStickWithin1cm) {
  Scene scene = emptyPaperScene();
  scene.noise_m = 0.003;
  scene.sticks = {stickAt(0.478, 0.85, 0.02)};
  Scene bg = emptyPaperScene();
  bg.noise_m = 0.003;
  ObstacleExtractor ex(paperConfig());
  ex.setRobotBodies(Scene::paperRobots());
  double t = 0.0;
  const auto tracks = run(ex, bg, scene, 20, t);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].position - Vec3d(0.478, 0, 0.85)).norm(), 0.01);
}

TEST(Scene, RayCastHitsAStickAtItsDistance) {
  Scene scene;
  scene.walls.clear();
  scene.robots.clear();
  scene.sticks = {stickAt(0.478, 0.7, 0.02)};
  // Straight down from (0.478, 0, 1.2): the stick's top at z = 0.72.
  EXPECT_NEAR(scene.rayCast(0.0, 0.0), 0.48, 1e-9);
  scene.sticks.clear();
  EXPECT_TRUE(std::isinf(scene.rayCast(0.0, 0.0)));
}

TEST(Scene, ParsesAJsonScene) {
  const Scene s = Scene::fromJson(R"({
    "mount": {"origin": [0, 0, 1], "forward": [1, 0, 0], "normal": [0, 1, 0]},
    "robot_radius": 0.05, "noise_m": 0.002,
    "sticks": [{"at": [0.5, 0, 1]}, {"from": [0, 0, 0], "to": [1, 0, 0], "period_s": 4, "radius": 0.02}],
    "walls": [[[2, 0, 0], [2, 0, 2]]],
    "robots": [[[0, 0, 0], [0, 0, 0.5]]]
  })");
  ASSERT_EQ(s.sticks.size(), 2u);
  EXPECT_EQ(s.sticks[0].from, Vec3d(0.5, 0, 1));
  EXPECT_DOUBLE_EQ(s.sticks[1].radius, 0.02);
  EXPECT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.robots.size(), 1u);
  EXPECT_DOUBLE_EQ(s.robot_radius, 0.05);
  EXPECT_NEAR(s.mount.w_T_s.p.z(), 1.0, 1e-12);
  EXPECT_NEAR(s.rayCast(0.0, 0.0), 0.485, 1e-9);  // stick at x = 0.5, r = 15 mm
  EXPECT_THROW(Scene::fromJson("{\"sticks\": [{\"at\": [1, 2]}]}"), LaserError);
  EXPECT_THROW(Scene::fromJson("not json"), LaserError);
}

TEST(Scene, AnUnknownKeyIsAnErrorNamingItsPath) {
  // "radius" misspelt: the stick would silently get the default radius.
  try {
    (void)Scene::fromJson(R"({"sticks": [{"at": [0.5, 0, 0.8], "raduis": 0.02}]})");
    FAIL() << "no error";
  } catch (const LaserError& e) {
    EXPECT_NE(std::string(e.what()).find("sticks[0].raduis: unknown key"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Scene::fromJson(R"({"nosie_m": 0.01})"), LaserError);
  EXPECT_THROW(Scene::fromJson(R"({"mount": {"origin": [0, 0, 1], "forward": [1, 0, 0],
                                             "normal": [0, 1, 0], "up": [0, 0, 1]}})"),
               LaserError);
  // The free-text keys are free.
  EXPECT_NO_THROW(Scene::fromJson(R"({"name": "a stick", "description": "sweeps past"})"));
}

}  // namespace
}  // namespace coop::laser
