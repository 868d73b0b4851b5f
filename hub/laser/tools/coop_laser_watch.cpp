// coop-laser-watch: connects to a SCIP 2.0 sensor (or coop-scip-sim), runs
// the scan -> obstacle extraction and prints the tracked obstacles once a
// second. The quickest check of a real sensor's connection and mount pose.
// See hub/laser/README.md.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "coop/cli/cli.hpp"
#include "coop/laser/error.hpp"
#include "coop/laser/laser_client.hpp"
#include "coop/laser/obstacle_extractor.hpp"
#include "option_values.hpp"

namespace {

using coop::laser::LaserError;
using coop::laser::OptionError;
using coop::laser::Vec3d;

}  // namespace

int main(int argc, char** argv) {
  using namespace coop::laser;
  std::string endpoint =
      std::string("tcp:") + kDefaultSensorHost + ":" + std::to_string(kDefaultSensorPort);
  Vec3d origin(0.478, 0.0, 1.2), forward(0.0, 0.0, -1.0), normal(0.0, 1.0, 0.0);
  ExtractorConfig config;
  bool paper_robots = false;
  double duration = 10.0;
  coop::cli::App app("coop-laser-watch",
                      "Connects to a SCIP 2.0 sensor (or coop-scip-sim), runs the scan ->\n"
                      "obstacle extraction and prints the tracked obstacles once a second\n"
                      "(hub/laser/README.md).");
  // Values as text, converted below by the laser tools' strict parsers.
  std::string origin_text, forward_text, normal_text, roi_text, background_text, duration_text;
  app.option("--sensor", endpoint,
             "tcp:HOST[:PORT] (default tcp:192.168.0.10:10940) or serial:DEVICE[:BAUD]\n"
             "(e.g. serial:/dev/ttyACM0)");
  app.option("--mount-origin", origin_text,
             "X,Y,Z scanner position in the world [m] (default 0.478,0,1.2)");
  app.option("--mount-forward", forward_text,
             "X,Y,Z world direction of the front beam (default 0,0,-1)");
  app.option("--mount-normal", normal_text, "X,Y,Z scan-plane normal (default 0,1,0)");
  app.option("--roi", roi_text, "X0,Y0,Z0,X1,Y1,Z1 region of interest box [m] (default: all)");
  app.option("--background", background_text,
             "scans learned as background (default 20; 0 = none)");
  app.flag("--paper-robots", paper_robots, "self-filter the paper's two robots in the ready pose");
  app.option("--duration", duration_text, "stop after S seconds (default 10; 0 = forever)");
  if (const auto rc = app.parse(argc, argv)) return *rc;
  try {
    if (!origin_text.empty()) origin = parseVector(origin_text.c_str(), "--mount-origin");
    if (!forward_text.empty()) forward = parseVector(forward_text.c_str(), "--mount-forward");
    if (!normal_text.empty()) normal = parseVector(normal_text.c_str(), "--mount-normal");
    if (!roi_text.empty()) {
      const auto v = parseNumberList(roi_text.c_str(), "--roi", 6);
      config.roi_min = Vec3d(v[0], v[1], v[2]);
      config.roi_max = Vec3d(v[3], v[4], v[5]);
    }
    if (!background_text.empty())
      config.background_scans =
          static_cast<int>(parseInteger(background_text.c_str(), "--background", 0, 1000000));
    if (!duration_text.empty())
      duration = parseNumber(duration_text.c_str(), "--duration", 0.0, 1e9);
    config.mount = ScanMount::fromAxes(origin, forward, normal);
    ObstacleExtractor extractor(config);
    if (paper_robots) extractor.setRobotBodies(Scene::paperRobots());
    LaserClient client(makeTransport(endpoint));
    client.start();
    std::printf("coop-laser-watch: connecting to %s\n", endpoint.c_str());
    std::fflush(stdout);
    const double t0 = LaserClient::steadySecondsNow();
    double next_print = t0 + 1.0;
    std::uint64_t seq = 0;
    std::vector<TrackedObstacle> tracks;
    bool shown_params = false;
    while (duration <= 0.0 || LaserClient::steadySecondsNow() - t0 < duration) {
      Scan scan;
      if (client.waitForScan(scan, seq, seq, 0.1)) {
        if (!shown_params) {
          const SensorParams p = client.params();
          std::printf("sensor %s: DMIN %u DMAX %u ARES %d AMIN %d AMAX %d AFRT %d SCAN %d\n",
                      p.model.c_str(), p.dmin, p.dmax, p.ares, p.amin, p.amax, p.afrt, p.scan_rpm);
          shown_params = true;
        }
        tracks = extractor.update(scan, scan.host_time_s);
      }
      const double now = LaserClient::steadySecondsNow();
      if (now >= next_print) {
        next_print += 1.0;
        const auto st = client.stats();
        std::printf(
            "t=%5.1f s  scans %llu  %s  checksum errors %llu  dropped %llu  %s  obstacles %zu\n",
            now - t0, static_cast<unsigned long long>(st.scans),
            client.isStale(now) ? "STALE" : "live",
            static_cast<unsigned long long>(st.decoder.checksum_errors),
            static_cast<unsigned long long>(st.decoder.dropped_scans),
            extractor.backgroundReady() ? "background ready" : "learning background",
            tracks.size());
        for (const auto& tr : tracks) {
          std::printf("  obstacle %d at (%.3f, %.3f, %.3f) m  v (%.2f, %.2f, %.2f) m/s  r %.3f m\n",
                      tr.id, tr.position.x(), tr.position.y(), tr.position.z(), tr.velocity.x(),
                      tr.velocity.y(), tr.velocity.z(), tr.radius);
        }
        std::fflush(stdout);
      }
    }
    client.stop();
    return client.stats().scans > 0 ? 0 : 1;
  } catch (const OptionError& e) {
    std::fprintf(stderr, "coop-laser-watch: %s\n", e.what());
    return 2;
  } catch (const LaserError& e) {
    std::fprintf(stderr, "coop-laser-watch: %s\n", e.what());
    return 1;
  }
}
