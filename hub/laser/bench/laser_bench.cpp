// coop-laser-bench: time of ObstacleExtractor::update for one 1081-beam
// UTM-30LX scan of the paper's scene (two robots' bodies self-filtered, a
// learned background, one stick tracked). Report the median.
#include <benchmark/benchmark.h>

#include "coop/laser/obstacle_extractor.hpp"
#include "coop/laser/scip_simulator.hpp"

namespace {

using namespace coop::laser;

Scan renderScan(ScipSimulator& sim, const SensorParams& p, double t) {
  RawScan raw;
  raw.command = "MD";
  raw.start_step = p.amin;
  raw.end_step = p.amax;
  raw.values = sim.render(p.amin, p.amax, 1, t);
  return Scan::fromRaw(raw, p, t);
}

/// state.range(0) = 1: a learned background (most beams end there); 0: no
/// background, so every return goes through the region and self-filter tests
/// (the worst case: robots moving through the whole scan).
void BM_ExtractPerScan(benchmark::State& state) {
  Scene scene = Scene::paperDefault();
  scene.sticks[0].appear_s = 0.0;
  scene.sticks[0].period_s = 0.0;  // a static stick above the object
  scene.sticks[0].from = Vec3d(0.478, 0.0, 0.85);
  scene.noise_m = 0.003;
  Scene empty = scene;
  empty.sticks.clear();
  const SensorParams p = SensorParams::utm30lx();
  ScipSimulator background_sim(empty, SimOptions{});
  ScipSimulator sim(scene, SimOptions{});
  ExtractorConfig config;
  config.mount = scene.mount;
  if (state.range(0) == 0) config.background_scans = 0;
  ObstacleExtractor extractor(config);
  extractor.setRobotBodies(Scene::paperRobots());
  double t = 0.0;
  for (int i = 0; i < config.background_scans; ++i, t += 0.025) {  // learning
    (void)extractor.update(renderScan(background_sim, p, t), t);
  }
  // A few distinct noisy scans, cycled.
  std::vector<Scan> scans;
  for (int i = 0; i < 16; ++i) scans.push_back(renderScan(sim, p, 0.0));
  std::size_t k = 0;
  for (auto _ : state) {
    t += 0.025;
    auto tracks = extractor.update(scans[k++ % scans.size()], t);
    benchmark::DoNotOptimize(tracks.data());
  }
  state.counters["beams"] = static_cast<double>(scans[0].size());
  state.counters["tracks"] = static_cast<double>(extractor.update(scans[0], t + 0.025).size());
}
BENCHMARK(BM_ExtractPerScan)
    ->ArgName("background")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
