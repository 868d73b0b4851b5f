// coop-laser-watch: connects to a SCIP 2.0 sensor (or coop-scip-sim), runs
// the scan -> obstacle extraction and prints the tracked obstacles once a
// second. The quickest check of a real sensor's connection and mount pose.
// See hub/laser/README.md.
#include <getopt.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "coop/laser/error.hpp"
#include "coop/laser/laser_client.hpp"
#include "coop/laser/obstacle_extractor.hpp"
#include "option_values.hpp"

namespace {

using coop::laser::LaserError;
using coop::laser::OptionError;
using coop::laser::Vec3d;

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: coop-laser-watch [--sensor ENDPOINT] [options]\n"
               "  --sensor ENDPOINT     tcp:HOST[:PORT] (default tcp:192.168.0.10:10940) or\n"
               "                        serial:DEVICE[:BAUD] (e.g. serial:/dev/ttyACM0)\n"
               "  --mount-origin X,Y,Z  scanner position in the world [m] (default 0.478,0,1.2)\n"
               "  --mount-forward X,Y,Z world direction of the front beam (default 0,0,-1)\n"
               "  --mount-normal X,Y,Z  scan-plane normal (default 0,1,0)\n"
               "  --roi X0,Y0,Z0,X1,Y1,Z1  region of interest box [m] (default: everything)\n"
               "  --background N        scans learned as background (default 20; 0 = none)\n"
               "  --paper-robots        self-filter the paper's two robots in the ready pose\n"
               "  --duration S          stop after S seconds (default 10; 0 = forever)\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace coop::laser;
  std::string endpoint =
      std::string("tcp:") + kDefaultSensorHost + ":" + std::to_string(kDefaultSensorPort);
  Vec3d origin(0.478, 0.0, 1.2), forward(0.0, 0.0, -1.0), normal(0.0, 1.0, 0.0);
  ExtractorConfig config;
  bool paper_robots = false;
  double duration = 10.0;
  static const option longopts[] = {{"sensor", required_argument, nullptr, 's'},
                                    {"mount-origin", required_argument, nullptr, 'o'},
                                    {"mount-forward", required_argument, nullptr, 'f'},
                                    {"mount-normal", required_argument, nullptr, 'n'},
                                    {"roi", required_argument, nullptr, 'r'},
                                    {"background", required_argument, nullptr, 'b'},
                                    {"paper-robots", no_argument, nullptr, 'p'},
                                    {"duration", required_argument, nullptr, 'd'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  try {
    int opt;
    while ((opt = getopt_long(argc, argv, "", longopts, nullptr)) != -1) {
      switch (opt) {
        case 's':
          endpoint = optarg;
          break;
        case 'o':
          origin = parseVector(optarg, "--mount-origin");
          break;
        case 'f':
          forward = parseVector(optarg, "--mount-forward");
          break;
        case 'n':
          normal = parseVector(optarg, "--mount-normal");
          break;
        case 'r': {
          const auto v = parseNumberList(optarg, "--roi", 6);
          config.roi_min = Vec3d(v[0], v[1], v[2]);
          config.roi_max = Vec3d(v[3], v[4], v[5]);
          break;
        }
        case 'b':
          config.background_scans =
              static_cast<int>(parseInteger(optarg, "--background", 0, 1000000));
          break;
        case 'p':
          paper_robots = true;
          break;
        case 'd':
          duration = parseNumber(optarg, "--duration", 0.0, 1e9);
          break;
        case 'h':
          usage(stdout);
          return 0;
        default:
          usage(stderr);
          return 2;
      }
    }
    if (optind != argc) {
      usage(stderr);
      return 2;
    }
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
