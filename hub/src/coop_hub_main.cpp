// coop-hub: the negotiation hub. Usage: coop-hub --config FILE
#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>

#include "coop/cli/cli.hpp"
#include "coop/hub/config.hpp"
#include "coop/hub/hub_error.hpp"
#include "coop/hub/udp_hub.hpp"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  coop::cli::App app("coop-hub",
                      "Runs the negotiation hub of a coop team (hub/README.md lists the\n"
                      "configuration keys). Stops cleanly on SIGINT or SIGTERM.");
  std::string config_path;
  app.option("-c,--config", config_path, "the configuration file (e.g. /etc/coop/hub.conf)")
      .required()
      .file();
  if (const auto rc = app.parse(argc, argv)) return *rc;
  const std::int64_t t0 = coop::hub::monotonicNs();
  auto log = [t0](const std::string& line) {
    std::fprintf(stderr, "[%10.3f] %s\n", static_cast<double>(coop::hub::monotonicNs() - t0) * 1e-9,
                 line.c_str());
    std::fflush(stderr);
  };
  try {
    const coop::hub::HubConfig config = coop::hub::loadConfig(config_path);
    coop::hub::UdpHub hub(config, log);
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    hub.run(g_stop);
  } catch (const coop::hub::HubError& e) {
    std::fprintf(stderr, "coop-hub: %s\n", e.what());
    return 1;
  }
  return 0;
}
