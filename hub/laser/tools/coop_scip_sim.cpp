// coop-scip-sim: a SCIP 2.0 sensor (UTM-30LX) emulator over TCP or a
// pseudo-terminal, serving a scene of sticks, walls and the robots' bodies.
// See hub/laser/README.md.
#include <fcntl.h>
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

#include "coop/cli/cli.hpp"
#include "coop/laser/error.hpp"
#include "coop/laser/scip_simulator.hpp"
#include "option_values.hpp"

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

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
  coop::cli::App app("coop-scip-sim",
                      "A SCIP 2.0 sensor (UTM-30LX) emulator over TCP or a pseudo-terminal,\n"
                      "serving a scene of sticks, walls and the robots' bodies\n"
                      "(hub/laser/README.md).");
  // Values as text, converted below by the laser tools' strict parsers
  // (option_values.hpp), which name the option in their messages.
  std::string period_ms, noise_text, duration_text, down_ms;
  std::string fault_text[4];
  const char* const kFaults[4] = {"--bad-checksum-every", "--truncate-every",
                                  "--error-status-every", "--disconnect-every"};
  app.option("--listen", listen, "TCP endpoint HOST:PORT (default 127.0.0.1:10940; port 0 = any)");
  app.flag("--pty", pty, "serve on a new pseudo-terminal (serial) instead; its path is printed");
  app.option("--scene", scene_file, "JSON scene (default: the paper's set-up)").file();
  app.option("--period-ms", period_ms, "scan period [ms] (default 25)");
  app.option("--noise", noise_text, "range noise standard deviation [m]");
  app.option("--duration", duration_text, "stop after S seconds (default: run until killed)");
  app.option(kFaults[0], fault_text[0], "corrupt a data line's checksum in every Nth scan");
  app.option(kFaults[1], fault_text[1], "cut every Nth scan frame short");
  app.option(kFaults[2], fault_text[2], "send every Nth scan as an error status ('50')");
  app.option(kFaults[3], fault_text[3], "drop the client after every N scans");
  app.option("--down-ms", down_ms, "after such a drop, refuse clients for MS");
  app.option("--robots-from", robots_from,
             "move the scene's robots as coop-hub's status_file says (their reported POIs\n"
             "and bases), re-read every 20 ms")
      .file();
  app.flag("--verbose", options.verbose, "log commands to stderr");
  if (const auto rc = app.parse(argc, argv)) return *rc;
  try {
    if (pty && app.given("--listen")) throw OptionError("--pty and --listen exclude each other");
    if (!period_ms.empty())
      options.scan_period_s =
          static_cast<double>(parseInteger(period_ms.c_str(), "--period-ms", 1, 60000)) / 1000.0;
    if (!noise_text.empty()) noise = parseNumber(noise_text.c_str(), "--noise", 0.0, 1.0);
    if (!duration_text.empty())
      duration = parseNumber(duration_text.c_str(), "--duration", 0.0, 1e9);
    int* const fault_counts[4] = {&options.faults.bad_checksum_every, &options.faults.truncate_every,
                                  &options.faults.error_status_every,
                                  &options.faults.disconnect_every};
    for (int k = 0; k < 4; ++k)
      if (!fault_text[k].empty()) *fault_counts[k] = toCount(fault_text[k].c_str(), kFaults[k]);
    if (!down_ms.empty()) options.faults.down_s = toCount(down_ms.c_str(), "--down-ms") / 1000.0;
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
