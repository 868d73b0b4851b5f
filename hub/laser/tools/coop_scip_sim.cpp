// coop-scip-sim: a SCIP 2.0 sensor (UTM-30LX) emulator over TCP or a
// pseudo-terminal, serving a scene of sticks, walls and the robots' bodies.
// See hub/laser/README.md.
#include <fcntl.h>
#include <getopt.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "coop/laser/error.hpp"
#include "coop/laser/scip_simulator.hpp"
#include "option_values.hpp"

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: coop-scip-sim [--listen HOST:PORT | --pty] [--scene FILE] [options]\n"
               "  --listen HOST:PORT        TCP endpoint (default 127.0.0.1:10940; port 0 = any)\n"
               "  --pty                     serve on a new pseudo-terminal (serial) instead; its\n"
               "                            path is printed\n"
               "  --scene FILE              JSON scene (default: the paper's set-up)\n"
               "  --period-ms MS            scan period (default 25)\n"
               "  --noise M                 range noise standard deviation [m]\n"
               "  --duration S              stop after S seconds (default: run until killed)\n"
               "  --bad-checksum-every N    corrupt a data line's checksum in every Nth scan\n"
               "  --truncate-every N        cut every Nth scan frame short\n"
               "  --error-status-every N    send every Nth scan as an error status ('50')\n"
               "  --disconnect-every N      drop the client after every N scans\n"
               "  --down-ms MS              after such a drop, refuse clients for MS\n"
               "  --robots-from FILE        move the scene's robots as coop-hub's status_file\n"
               "                            says (their reported POIs and bases), re-read\n"
               "                            every 20 ms\n"
               "  --verbose                 log commands to stderr\n");
}

/// Follows the robots of a coop-hub status file: robot i of the scene becomes
/// the chain base, elbow, wrist, gripper, object of the i-th robot listed
/// there with POIs. Returns true when the scene changed.
bool followRobots(const std::string& path, coop::laser::Scene& scene, timespec& seen) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  if (st.st_mtim.tv_sec == seen.tv_sec && st.st_mtim.tv_nsec == seen.tv_nsec) return false;
  seen = st.st_mtim;
  try {
    std::ifstream f(path);
    const nlohmann::json j = nlohmann::json::parse(f);
    bool changed = false;
    std::size_t i = 0;
    for (const auto& r : j.at("robots")) {
      const std::size_t index = i++;
      if (!r.contains("pois")) continue;
      coop::laser::RobotBody body;
      if (r.contains("base")) {
        const auto& b = r.at("base");
        body.pois.emplace_back(b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>());
      }
      const auto& pois = r.at("pois");  // object, gripper, wrist, elbow
      for (std::size_t k = pois.size(); k-- > 0;)
        body.pois.emplace_back(pois.at(k).at(0).get<double>(), pois.at(k).at(1).get<double>(),
                               pois.at(k).at(2).get<double>());
      if (scene.robots.size() <= index) scene.robots.resize(index + 1);
      scene.robots[index] = body;
      changed = true;
    }
    return changed;
  } catch (const std::exception&) {
    return false;  // a file being replaced or not a status file: try again later
  }
}

// A count or a duration in ms: an integer in [0, 10^9] (int-sized).
int toCount(const char* text, const char* option) {
  return static_cast<int>(coop::laser::parseInteger(text, option, 0, 1000000000L));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace coop::laser;
  std::string listen = "127.0.0.1:10940";
  std::string scene_file;
  std::string robots_from;
  bool pty = false;
  double duration = 0.0;
  double noise = -1.0;
  SimOptions options;
  static const option longopts[] = {{"listen", required_argument, nullptr, 'l'},
                                    {"pty", no_argument, nullptr, 'p'},
                                    {"scene", required_argument, nullptr, 's'},
                                    {"period-ms", required_argument, nullptr, 'P'},
                                    {"noise", required_argument, nullptr, 'n'},
                                    {"duration", required_argument, nullptr, 'd'},
                                    {"bad-checksum-every", required_argument, nullptr, 'c'},
                                    {"truncate-every", required_argument, nullptr, 't'},
                                    {"error-status-every", required_argument, nullptr, 'e'},
                                    {"disconnect-every", required_argument, nullptr, 'x'},
                                    {"down-ms", required_argument, nullptr, 'D'},
                                    {"robots-from", required_argument, nullptr, 'R'},
                                    {"verbose", no_argument, nullptr, 'v'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  try {
    int opt;
    while ((opt = getopt_long(argc, argv, "", longopts, nullptr)) != -1) {
      switch (opt) {
        case 'l':
          listen = optarg;
          break;
        case 'p':
          pty = true;
          break;
        case 's':
          scene_file = optarg;
          break;
        case 'P':
          options.scan_period_s =
              static_cast<double>(parseInteger(optarg, "--period-ms", 1, 60000)) / 1000.0;
          break;
        case 'n':
          noise = parseNumber(optarg, "--noise", 0.0, 1.0);
          break;
        case 'd':
          duration = parseNumber(optarg, "--duration", 0.0, 1e9);
          break;
        case 'c':
          options.faults.bad_checksum_every = toCount(optarg, "--bad-checksum-every");
          break;
        case 't':
          options.faults.truncate_every = toCount(optarg, "--truncate-every");
          break;
        case 'e':
          options.faults.error_status_every = toCount(optarg, "--error-status-every");
          break;
        case 'x':
          options.faults.disconnect_every = toCount(optarg, "--disconnect-every");
          break;
        case 'D':
          options.faults.down_s = toCount(optarg, "--down-ms") / 1000.0;
          break;
        case 'R':
          robots_from = optarg;
          break;
        case 'v':
          options.verbose = true;
          break;
        case 'h':
          usage(stdout);
          return 0;
        default:
          usage(stderr);
          return 2;
      }
    }
    if (optind != argc || options.scan_period_s <= 0.0) {
      usage(stderr);
      return 2;
    }
    Scene scene = scene_file.empty() ? Scene::paperDefault() : Scene::fromFile(scene_file);
    if (noise >= 0.0) scene.noise_m = noise;

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    ScipSimulator sim(scene, options);
    if (pty) {
      const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
      if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        throw LaserError("cannot create a pseudo-terminal");
      }
      std::printf("coop-scip-sim: serving SCIP 2.0 on %s\n", ::ptsname(master));
      sim.serveFd(master);
    } else {
      const std::size_t colon = listen.rfind(':');
      if (colon == std::string::npos) throw LaserError("--listen needs HOST:PORT");
      const long port = parseInteger(listen.c_str() + colon + 1, "--listen port", 0, 65535);
      sim.listenTcp(listen.substr(0, colon), static_cast<std::uint16_t>(port));
      std::printf("coop-scip-sim: serving SCIP 2.0 on %s:%u\n", listen.substr(0, colon).c_str(),
                  static_cast<unsigned>(sim.port()));
    }
    std::fflush(stdout);
    const auto t0 = std::chrono::steady_clock::now();
    timespec seen{};
    auto next_follow = t0;
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!robots_from.empty() && std::chrono::steady_clock::now() >= next_follow) {
        next_follow = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
        if (followRobots(robots_from, scene, seen)) sim.setScene(scene);
      }
      const std::chrono::duration<double> up = std::chrono::steady_clock::now() - t0;
      if (duration > 0.0 && up.count() >= duration) break;
    }
    sim.stop();
    std::printf("coop-scip-sim: %llu scans sent to %llu connection(s)\n",
                static_cast<unsigned long long>(sim.scansSent()),
                static_cast<unsigned long long>(sim.connections()));
    return 0;
  } catch (const OptionError& e) {
    std::fprintf(stderr, "coop-scip-sim: %s\n", e.what());
    return 2;
  } catch (const LaserError& e) {
    std::fprintf(stderr, "coop-scip-sim: %s\n", e.what());
    return 1;
  }
}
