// coop-hub: the negotiation hub. Usage: coop-hub --config FILE
#include <getopt.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>

#include "coop/hub/config.hpp"
#include "coop/hub/hub_error.hpp"
#include "coop/hub/udp_hub.hpp"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop.store(true); }

void usage(std::FILE* f) {
  std::fputs(
      "usage: coop-hub --config FILE\n"
      "  Runs the negotiation hub of a coop team (see hub/README.md for the\n"
      "  configuration keys). Stops cleanly on SIGINT or SIGTERM.\n",
      f);
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  static const option kOptions[] = {{"config", required_argument, nullptr, 'c'},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  int c = 0;
  while ((c = getopt_long(argc, argv, "c:h", kOptions, nullptr)) != -1) {
    if (c == 'c') {
      config_path = optarg;
    } else if (c == 'h') {
      usage(stdout);
      return 0;
    } else {
      usage(stderr);
      return 2;
    }
  }
  if (config_path.empty() || optind != argc) {
    usage(stderr);
    return 2;
  }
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
