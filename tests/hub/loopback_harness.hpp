#pragma once
// Loopback integration harness: real coop-hub and coop-robot processes, their
// logs parsed back, and a UDP relay that loses, duplicates, reorders, replays
// and forges datagrams between them. Everything on 127.0.0.1 with ephemeral
// ports, so tests can run in parallel.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "coop/linux/key_file.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/wire/codec.hpp"

#ifndef COOP_BIN_DIR
#error "COOP_BIN_DIR must name the folder of coop-hub and coop-robot"
#endif

namespace coop::test {

inline std::string binary(const std::string& name) {
  return std::string(COOP_BIN_DIR) + "/" + name;
}

inline void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

/// A scratch folder with a fresh key file, removed at the end.
class Workspace {
 public:
  Workspace() {
    char tmpl[] = "/tmp/coop_loopback_XXXXXX";
    if (::mkdtemp(tmpl) != nullptr) dir_ = tmpl;
    key_ = dir_ + "/key";
    (void)linux_target::writeNewKeyFile(key_.c_str());
    (void)linux_target::loadKeyFile(key_.c_str(), key_bytes_);
  }
  ~Workspace() {
    if (std::getenv("COOP_KEEP_LOGS") == nullptr && !dir_.empty())
      (void)std::system(("rm -rf '" + dir_ + "'").c_str());
  }
  const std::string& dir() const { return dir_; }
  const std::string& key() const { return key_; }
  const linux_target::Key& keyBytes() const { return key_bytes_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

 private:
  std::string dir_, key_;
  linux_target::Key key_bytes_{};
};

inline std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A coop-hub process; its round log and stderr go to the workspace.
class HubProcess {
 public:
  HubProcess(const Workspace& ws, const std::string& name, const std::string& robots,
             std::uint16_t port = 0, int timeout_ms = 100)
      : name_(name), ws_(&ws) {
    const std::string cfg = ws.path(name + ".conf");
    std::ofstream(cfg) << "listen_address = 127.0.0.1\nlisten_port = " << port
                       << "\nrobots = " << robots << "\nkey_file = " << ws.key()
                       << "\nrobot_timeout_ms = " << timeout_ms
                       << "\nstats_interval_s = 1\nport_file = " << ws.path(name + ".port")
                       << "\nround_log = " << ws.path(name + ".rounds") << "\n";
    proc_ = std::make_unique<hub::ChildProcess>(
        std::vector<std::string>{binary("coop-hub"), "--config", cfg}, ws.path(name + ".log"));
    for (int i = 0; i < 500 && port_ == 0; ++i) {
      std::ifstream pf(ws.path(name + ".port"));
      int p = 0;
      if (pf >> p)
        port_ = static_cast<std::uint16_t>(p);
      else
        sleepMs(10);
    }
  }
  std::uint16_t port() const { return port_; }
  void stop() {
    proc_->kill(SIGTERM);
    (void)proc_->waitFor(std::chrono::milliseconds(3000));
  }
  void kill9() {
    proc_->kill(SIGKILL);
    (void)proc_->wait();
  }
  std::string log() const { return readFile(ws_->path(name_ + ".log")); }
  std::string roundsPath() const { return ws_->path(name_ + ".rounds"); }

 private:
  std::string name_;
  const Workspace* ws_;
  std::unique_ptr<hub::ChildProcess> proc_;
  std::uint16_t port_ = 0;
};

/// A coop-robot process; `name` names its CSV log and stderr.
class RobotProcess {
 public:
  RobotProcess(const Workspace& ws, const std::string& name, int id, std::uint16_t hub_port,
               long cycles, const std::vector<std::string>& extra = {})
      : name_(name), ws_(&ws) {
    std::vector<std::string> argv{binary("coop-robot"),
                                  "--hub",
                                  "127.0.0.1:" + std::to_string(hub_port),
                                  "--id",
                                  std::to_string(id),
                                  "--key",
                                  ws.key(),
                                  "--cycles",
                                  std::to_string(cycles),
                                  "--log",
                                  ws.path(name + ".csv")};
    argv.insert(argv.end(), extra.begin(), extra.end());
    proc_ = std::make_unique<hub::ChildProcess>(argv, ws.path(name + ".log"));
  }
  int wait(int timeout_ms) { return proc_->waitFor(std::chrono::milliseconds(timeout_ms)); }
  void kill9() {
    proc_->kill(SIGKILL);
    (void)proc_->wait();
  }
  std::string csvPath() const { return ws_->path(name_ + ".csv"); }
  std::string log() const { return readFile(ws_->path(name_ + ".log")); }

 private:
  std::string name_;
  const Workspace* ws_;
  std::unique_ptr<hub::ChildProcess> proc_;
};

/// Seven floats of a pose, exactly as printed (%.9g round-trips float32).
using PoseText = std::array<double, 7>;

struct RobotRow {
  std::uint32_t cycle = 0;
  std::string mode;
  bool sent = false;
  std::uint64_t hub_session = 0;
  std::uint32_t round = 0;
  unsigned hub_flags = 0;
  PoseText applied{};
  PoseText proposed{};
  bool q_ref_finite = false;
};

struct RobotLog {
  int id = 0;
  std::uint32_t session = 0;
  std::vector<RobotRow> rows;
  std::map<std::string, unsigned long long> drops;  ///< from the "# final" line (clean exit)
  bool ended_cleanly = false;
};

inline std::map<std::string, unsigned long long> parseCounters(const std::string& text) {
  std::map<std::string, unsigned long long> out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) {
    const auto eq = tok.find('=');
    if (eq == std::string::npos) continue;
    try {
      out[tok.substr(0, eq)] = std::stoull(tok.substr(eq + 1));
    } catch (...) {
    }
  }
  return out;
}

inline RobotLog parseRobotLog(const std::string& path) {
  RobotLog log;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("# robot=", 0) == 0) {
      std::sscanf(line.c_str(), "# robot=%d session=%u", &log.id, &log.session);
      continue;
    }
    if (line.rfind("# final", 0) == 0) {
      log.drops = parseCounters(line.substr(7));
      log.ended_cleanly = true;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f_;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f_.push_back(cell);
    if (f_.size() != 21) continue;  // a line cut by SIGKILL
    RobotRow r;
    r.cycle = static_cast<std::uint32_t>(std::stoul(f_[0]));
    r.mode = f_[1];
    r.sent = f_[2] == "1";
    r.hub_session = std::stoull(f_[3]);
    r.round = static_cast<std::uint32_t>(std::stoul(f_[4]));
    r.hub_flags = static_cast<unsigned>(std::stoul(f_[5]));
    for (int i = 0; i < 7; ++i)
      r.applied[static_cast<std::size_t>(i)] = std::stod(f_[static_cast<std::size_t>(6 + i)]);
    for (int i = 0; i < 7; ++i)
      r.proposed[static_cast<std::size_t>(i)] = std::stod(f_[static_cast<std::size_t>(13 + i)]);
    r.q_ref_finite = f_[20] == "1";
    log.rows.push_back(r);
  }
  return log;
}

struct HubEntry {
  int id = 0;
  std::uint32_t session = 0;
  std::uint32_t cycle = 0;
  unsigned flags = 0;
};

struct HubRound {
  std::uint64_t session = 0;
  std::uint32_t round = 0;
  unsigned flags = 0;
  PoseText pose{};
  std::vector<HubEntry> entries;
};

inline std::vector<HubRound> parseHubRounds(const std::string& path) {
  std::vector<HubRound> out;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 10) continue;
    HubRound r;
    r.session = std::stoull(c[0]);
    r.round = static_cast<std::uint32_t>(std::stoul(c[1]));
    r.flags = static_cast<unsigned>(std::stoul(c[2]));
    for (int i = 0; i < 7; ++i)
      r.pose[static_cast<std::size_t>(i)] = std::stod(c[static_cast<std::size_t>(3 + i)]);
    if (c.size() > 10) {
      std::stringstream es(c[10]);
      std::string e;
      while (std::getline(es, e, ';')) {
        HubEntry he;
        std::sscanf(e.c_str(), "%d:%u:%u:%u", &he.id, &he.session, &he.cycle, &he.flags);
        r.entries.push_back(he);
      }
    }
    out.push_back(r);
  }
  return out;
}

/// A UDP relay between robots and a hub: robots talk to port(), and each robot
/// address gets its own upstream socket, so the hub still tells robots apart.
/// Impairments and attacks are applied in both directions.
class UdpRelay {
 public:
  struct Impairments {
    double loss = 0.0;        ///< probability a datagram is dropped
    double duplicate = 0.0;   ///< probability it is sent twice
    double reorder = 0.0;     ///< probability it is held back behind the next one
    int replay_every_ms = 0;  ///< replay a random earlier datagram each way this often (0: never)
    int forge_every_ms = 0;   ///< send datagrams tagged with a wrong key this often (0: never)
    int nan_every_ms = 0;     ///< send authentic agreements with a NaN pose this often (0: never)
  };

  UdpRelay(std::uint16_t hub_port, const Impairments& imp, const linux_target::Key& key,
           unsigned seed = 1)
      : hub_port_(hub_port), imp_(imp), auth_(key), wrong_(wrongKey(key)), rng_(seed) {
    front_ = socketOn(0);
    thread_ = std::thread([this] { loop(); });
  }
  ~UdpRelay() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    for (auto& c : clients_) ::close(c.fd);
    clients_.clear();
    if (front_ >= 0) ::close(front_);
    front_ = -1;
  }
  std::uint16_t port() const { return localPort(front_); }
  /// Replays datagrams captured so far (in either direction) from now on, as
  /// configured in the impairments, e.g. after the hub restarted.
  void setImpairments(const Impairments& imp) {
    std::lock_guard<std::mutex> lock(mutex_);
    imp_ = imp;
  }
  std::size_t replayed() const { return replayed_; }
  std::size_t forged() const { return forged_; }
  std::size_t nans() const { return nans_; }

 private:
  struct Client {
    sockaddr_in robot{};
    int fd = -1;  // connected to the hub
    std::vector<std::uint8_t> last_proposal;
  };
  struct Held {
    bool valid = false;
    bool to_hub = false;
    std::size_t client = 0;
    std::vector<std::uint8_t> bytes;
  };

  static linux_target::Key wrongKey(linux_target::Key k) {
    k[0] ^= 0x5A;
    return k;
  }
  static int socketOn(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    sa.sin_port = htons(port);
    (void)::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    return fd;
  }
  static std::uint16_t localPort(int fd) {
    sockaddr_in sa{};
    socklen_t len = sizeof sa;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
    return ntohs(sa.sin_port);
  }
  bool chance(double p) { return p > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

  void rawSend(bool to_hub, std::size_t client, const std::vector<std::uint8_t>& b) {
    if (to_hub) {
      (void)::send(clients_[client].fd, b.data(), b.size(), MSG_DONTWAIT);
    } else {
      (void)::sendto(front_, b.data(), b.size(), MSG_DONTWAIT,
                     reinterpret_cast<const sockaddr*>(&clients_[client].robot),
                     sizeof(sockaddr_in));
    }
  }
  void forward(bool to_hub, std::size_t client, std::vector<std::uint8_t> b) {
    captured_.push_back({true, to_hub, client, b});
    if (chance(imp_.loss)) return;
    if (held_.valid && held_.to_hub == to_hub) {
      rawSend(to_hub, client, b);  // the newer one overtakes the held one
      rawSend(held_.to_hub, held_.client, held_.bytes);
      held_.valid = false;
      return;
    }
    if (!held_.valid && chance(imp_.reorder)) {
      held_ = Held{true, to_hub, client, b};
      return;
    }
    rawSend(to_hub, client, b);
    if (chance(imp_.duplicate)) rawSend(to_hub, client, b);
  }

  void attack() {
    if (captured_.empty() || clients_.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (imp_.replay_every_ms > 0 && now >= next_replay_) {
      next_replay_ = now + std::chrono::milliseconds(imp_.replay_every_ms);
      for (bool dir : {true, false}) {
        // An old datagram of that direction (not one of the last few).
        for (int tries = 0; tries < 20; ++tries) {
          const std::size_t limit = captured_.size() > 10 ? captured_.size() - 10 : 1;
          const Held& h = captured_[std::uniform_int_distribution<std::size_t>(0, limit - 1)(rng_)];
          if (h.to_hub != dir) continue;
          rawSend(h.to_hub, h.client, h.bytes);
          ++replayed_;
          break;
        }
      }
    }
    if (imp_.forge_every_ms > 0 && now >= next_forge_) {
      next_forge_ = now + std::chrono::milliseconds(imp_.forge_every_ms);
      for (std::size_t c = 0; c < clients_.size(); ++c) forgeFor(c);
    }
    if (imp_.nan_every_ms > 0 && now >= next_nan_) {
      next_nan_ = now + std::chrono::milliseconds(imp_.nan_every_ms);
      for (std::size_t c = 0; c < clients_.size(); ++c) nanFor(c);
    }
  }
  /// What a robot's current cycle expects: an agreement echoing its last proposal.
  bool echoOf(std::size_t c, wire::Agreement& a) {
    wire::Proposal p;
    const auto& b = clients_[c].last_proposal;
    if (b.empty() || wire::decodeProposal(b.data(), b.size(), auth_, p) != wire::DropReason::kNone)
      return false;
    a.hub_session = p.hub_session == 0 ? 1 : p.hub_session;
    a.round = p.round_seen + 1000;
    a.flags = wire::agreement_flags::kOk | wire::agreement_flags::kHasPose;
    a.w_T_obj_d.p = {5.0f, 5.0f, 5.0f};
    a.entry_count = 1;
    a.entries[0] = {p.robot_id, wire::entry_flags::kContributed | wire::entry_flags::kLive,
                    p.robot_session, p.cycle};
    // And a forged proposal from this robot, one cycle ahead, far away.
    p.cycle += 1;
    p.w_T_obj_d0.p = {5.0f, 5.0f, 5.0f};
    std::vector<std::uint8_t> out(wire::kProposalBytes);
    std::size_t n = 0;
    if (wire::encodeProposal(p, wrong_, out.data(), out.size(), n) == Status::kOk)
      forged_proposal_ = out;
    return true;
  }
  void forgeFor(std::size_t c) {
    wire::Agreement a;
    if (!echoOf(c, a)) return;
    std::vector<std::uint8_t> out(wire::kAgreementBytes);
    std::size_t n = 0;
    if (wire::encodeAgreement(a, wrong_, out.data(), out.size(), n) != Status::kOk) return;
    rawSend(false, c, out);
    if (!forged_proposal_.empty()) rawSend(true, c, forged_proposal_);
    ++forged_;
  }
  void nanFor(std::size_t c) {
    wire::Agreement a;
    if (!echoOf(c, a)) return;
    std::vector<std::uint8_t> out(wire::kAgreementBytes);
    std::size_t n = 0;
    if (wire::encodeAgreement(a, auth_, out.data(), out.size(), n) != Status::kOk) return;
    wire::ByteWriter w(out.data() + 20, 4);  // position x
    w.f32(std::nanf(""));
    auth_.tag(out.data(), wire::kAgreementBodyBytes, out.data() + wire::kAgreementBodyBytes);
    rawSend(false, c, out);
    ++nans_;
  }

  void loop() {
    std::vector<std::uint8_t> buf(2048);
    while (!stop_) {
      std::vector<pollfd> fds{{front_, POLLIN, 0}};
      for (const auto& c : clients_) fds.push_back({c.fd, POLLIN, 0});
      (void)::poll(fds.data(), fds.size(), 1);
      std::lock_guard<std::mutex> lock(mutex_);
      if ((fds[0].revents & POLLIN) != 0) {
        for (;;) {
          sockaddr_in from{};
          socklen_t len = sizeof from;
          const ssize_t n = ::recvfrom(front_, buf.data(), buf.size(), 0,
                                       reinterpret_cast<sockaddr*>(&from), &len);
          if (n <= 0) break;
          std::size_t c = 0;
          while (c < clients_.size() && (clients_[c].robot.sin_port != from.sin_port ||
                                         clients_[c].robot.sin_addr.s_addr != from.sin_addr.s_addr))
            ++c;
          if (c == clients_.size()) {
            Client nc;
            nc.robot = from;
            nc.fd = socketOn(0);
            sockaddr_in hub{};
            hub.sin_family = AF_INET;
            hub.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            hub.sin_port = htons(hub_port_);
            (void)::connect(nc.fd, reinterpret_cast<sockaddr*>(&hub), sizeof hub);
            clients_.push_back(nc);
          }
          std::vector<std::uint8_t> b(buf.begin(), buf.begin() + n);
          clients_[c].last_proposal = b;
          forward(true, c, b);
        }
      }
      for (std::size_t c = 0; c < clients_.size() && c + 1 < fds.size(); ++c) {
        if ((fds[c + 1].revents & POLLIN) == 0) continue;
        for (;;) {
          const ssize_t n = ::recv(clients_[c].fd, buf.data(), buf.size(), 0);
          if (n <= 0) break;
          forward(false, c, std::vector<std::uint8_t>(buf.begin(), buf.begin() + n));
        }
      }
      attack();
    }
  }

  std::uint16_t hub_port_;
  Impairments imp_;
  linux_target::SodiumAuthenticator auth_;
  linux_target::SodiumAuthenticator wrong_;
  std::mt19937 rng_;
  int front_ = -1;
  std::vector<Client> clients_;
  std::vector<Held> captured_;
  Held held_;
  std::vector<std::uint8_t> forged_proposal_;
  std::chrono::steady_clock::time_point next_replay_{}, next_forge_{}, next_nan_{};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::thread thread_;
  std::atomic<std::size_t> replayed_{0}, forged_{0}, nans_{0};
};

}  // namespace coop::test
