#include "coop/hub/udp_hub.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include "coop/hub/hub_error.hpp"
#include "coop/hub/status.hpp"
#include "coop/linux/key_file.hpp"
#include "coop/linux/sodium_authenticator.hpp"

namespace coop::hub {

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

struct UdpHub::Impl {
  explicit Impl(const linux_target::Key& key) : auth(key) {}
  linux_target::SodiumAuthenticator auth;
};

namespace {

/// Longest sleep of the receive loop: the resolution of robot timeouts [ns].
constexpr std::int64_t kWakeNs = 5000000;

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

void writeRoundLine(std::FILE* f, const wire::Agreement& a) {
  std::fprintf(f, "%llu,%u,%u,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,",
               static_cast<unsigned long long>(a.hub_session), a.round, a.flags,
               static_cast<double>(a.w_T_obj_d.p[0]), static_cast<double>(a.w_T_obj_d.p[1]),
               static_cast<double>(a.w_T_obj_d.p[2]), static_cast<double>(a.w_T_obj_d.q[0]),
               static_cast<double>(a.w_T_obj_d.q[1]), static_cast<double>(a.w_T_obj_d.q[2]),
               static_cast<double>(a.w_T_obj_d.q[3]));
  for (std::size_t i = 0; i < a.entry_count; ++i)
    std::fprintf(f, "%s%u:%u:%u:%u", i == 0 ? "" : ";", a.entries[i].robot_id,
                 a.entries[i].robot_session, a.entries[i].cycle, a.entries[i].flags);
  // The obstacles: kind:x:y:z;... (kind 0 point, 1 line along its direction).
  std::fputc(',', f);
  for (std::size_t i = 0; i < a.obstacle_count; ++i)
    std::fprintf(f, "%s%u:%.9g:%.9g:%.9g", i == 0 ? "" : ";",
                 static_cast<unsigned>(a.obstacles[i].kind),
                 static_cast<double>(a.obstacles[i].p[0]), static_cast<double>(a.obstacles[i].p[1]),
                 static_cast<double>(a.obstacles[i].p[2]));
  std::fputc('\n', f);
}

}  // namespace

UdpHub::UdpHub(const HubConfig& config, Log log) : config_(config), log_(std::move(log)) {
  linux_target::Key key{};
  const linux_target::KeyFileError kerr = linux_target::loadKeyFile(config_.key_file.c_str(), key);
  if (kerr != linux_target::KeyFileError::kOk)
    throw HubError("refusing to start: key file '" + config_.key_file +
                   "': " + linux_target::describe(kerr));
  impl_ = std::make_unique<Impl>(key);
  key.fill(0);

  in_addr addr{};
  if (::inet_pton(AF_INET, config_.listen_address.c_str(), &addr) != 1)
    throw HubError("listen_address '" + config_.listen_address + "' is not an IPv4 address");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw HubError(errnoText("socket"));
  const timeval wake{0, static_cast<suseconds_t>(kWakeNs / 1000)};
  (void)::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &wake, sizeof wake);
  const int one = 1;
  (void)::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr = addr;
  sa.sin_port = htons(config_.listen_port);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    const std::string msg =
        errnoText("bind " + config_.listen_address + ":" + std::to_string(config_.listen_port));
    ::close(fd_);
    throw HubError(msg);
  }
  socklen_t len = sizeof sa;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len);
  port_ = ntohs(sa.sin_port);

  if (!config_.round_log.empty()) {
    round_log_ = std::fopen(config_.round_log.c_str(), "w");
    if (round_log_ == nullptr) throw HubError(errnoText("round_log " + config_.round_log));
    // Line-buffered: a hub killed with SIGKILL leaves every round it sent in the log.
    std::setvbuf(round_log_, nullptr, _IOLBF, 1 << 16);
  }
  HubCore::RoundLog rl;
  if (round_log_ != nullptr)
    rl = [f = round_log_](const wire::Agreement& a) { writeRoundLine(f, a); };
  const std::uint64_t session = linux_target::randomSessionId();
  core_ = std::make_unique<HubCore>(config_, impl_->auth, session, log_, rl);
  if (config_.laser.enabled())
    laser_ = std::make_unique<LaserFeed>(config_.laser, config_.robot_bases, log_);

  if (!config_.port_file.empty()) {
    // Written last and renamed into place, so a reader never sees a partial file.
    const std::string tmp = config_.port_file + ".tmp";
    {
      std::ofstream pf(tmp);
      pf << port_ << "\n";
      if (!pf) throw HubError("cannot write port_file " + tmp);
    }
    if (std::rename(tmp.c_str(), config_.port_file.c_str()) != 0)
      throw HubError(errnoText("rename port_file"));
  }
  std::string ids;
  for (std::uint8_t id : config_.robots) ids += (ids.empty() ? "" : ",") + std::to_string(id);
  log_("coop-hub session=" + std::to_string(session) + " listening on " + config_.listen_address +
       ":" + std::to_string(port_) + " robots=" + ids +
       " robot_timeout_ms=" + std::to_string(config_.robot_timeout_ns / 1000000) +
       (laser_ ? " laser=" + config_.laser.sensor : std::string(" laser=none")));
}

UdpHub::~UdpHub() {
  if (laser_) laser_->stop();
  if (fd_ >= 0) ::close(fd_);
  if (round_log_ != nullptr) std::fclose(round_log_);
}

void UdpHub::run(const std::atomic<bool>& stop) {
  constexpr unsigned kBatch = 16;
  std::array<std::array<std::uint8_t, wire::kMaxDatagramBytes>, kBatch> bufs{};
  std::array<sockaddr_in, kBatch> from{};
  std::array<iovec, kBatch> iov{};
  std::array<mmsghdr, kBatch> msgs{};
  std::vector<Outgoing> out;
  out.reserve(64);
  std::vector<mmsghdr> smsgs;
  std::vector<iovec> siov;
  std::vector<sockaddr_in> sto;

  const auto stats_period = static_cast<std::int64_t>(config_.stats_interval_s * 1e9);
  std::int64_t next_stats = monotonicNs() + stats_period;
  std::int64_t next_flush = 0;
  std::uint64_t wakeups = 0;    // receive calls that returned datagrams
  std::uint64_t datagrams = 0;  // datagrams they returned
  const std::int64_t t0 = monotonicNs();
  const auto status_period = static_cast<std::int64_t>(config_.status_interval_s * 1e9);
  std::int64_t next_status = t0;
  bool status_failing = false;
  if (laser_) laser_->start();
  // The newest scan (if any) becomes the obstacle list before the datagrams
  // that follow are answered.
  auto pollLaser = [&]() {
    if (laser_) laser_->update(*core_, config_.obstacles, laser::LaserClient::steadySecondsNow());
  };

  auto flush = [&]() {
    if (out.empty()) return;
    smsgs.assign(out.size(), mmsghdr{});
    siov.assign(out.size(), iovec{});
    sto.assign(out.size(), sockaddr_in{});
    for (std::size_t i = 0; i < out.size(); ++i) {
      sto[i].sin_family = AF_INET;
      sto[i].sin_addr.s_addr = htonl(out[i].to.address);
      sto[i].sin_port = htons(out[i].to.port);
      siov[i].iov_base = out[i].bytes.data();
      siov[i].iov_len = out[i].bytes.size();
      smsgs[i].msg_hdr.msg_name = &sto[i];
      smsgs[i].msg_hdr.msg_namelen = sizeof(sockaddr_in);
      smsgs[i].msg_hdr.msg_iov = &siov[i];
      smsgs[i].msg_hdr.msg_iovlen = 1;
    }
    std::size_t done = 0;
    while (done < out.size()) {
      const int n = ::sendmmsg(fd_, smsgs.data() + done, static_cast<unsigned>(out.size() - done),
                               MSG_DONTWAIT);
      if (n <= 0) {
        if (errno == EINTR) continue;
        break;  // a full socket buffer drops the rest, as the network would
      }
      done += static_cast<std::size_t>(n);
    }
    out.clear();
  };

  while (!stop.load(std::memory_order_relaxed)) {
    // One blocking recvmmsg per wake-up (MSG_WAITFORONE: then whatever else is
    // queued). SO_RCVTIMEO bounds the wait, so timeouts and the stop flag are
    // seen within kWakeNs even when no robot talks.
    for (;;) {
      for (unsigned i = 0; i < kBatch; ++i) {
        iov[i].iov_base = bufs[i].data();
        iov[i].iov_len = bufs[i].size();
        msgs[i] = mmsghdr{};
        msgs[i].msg_hdr.msg_name = &from[i];
        msgs[i].msg_hdr.msg_namelen = sizeof(sockaddr_in);
        msgs[i].msg_hdr.msg_iov = &iov[i];
        msgs[i].msg_hdr.msg_iovlen = 1;
      }
      const int n = ::recvmmsg(fd_, msgs.data(), kBatch, MSG_WAITFORONE, nullptr);
      pollLaser();
      if (n <= 0) break;
      ++wakeups;
      datagrams += static_cast<std::uint64_t>(n);
      const std::int64_t now = monotonicNs();
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        Endpoint ep{ntohl(from[k].sin_addr.s_addr), ntohs(from[k].sin_port)};
        // A datagram longer than the buffer arrives cut (MSG_TRUNC): its size check fails.
        core_->onDatagram(bufs[k].data(), msgs[k].msg_len, ep, now, out);
      }
      flush();
      if (static_cast<unsigned>(n) < kBatch) break;
    }
    const std::int64_t now = monotonicNs();
    core_->tick(now, out);
    flush();
    if (stats_period > 0 && now >= next_stats) {
      std::string line = core_->statsLine();
      if (laser_)
        line += " laser_scans=" + std::to_string(laser_->clientStats().scans) +
                " laser_stale=" + (laser_->stale() ? "1" : "0") +
                " tracks=" + std::to_string(laser_->tracks().size());
      log_(line);
      core_->rearmDropLog();
      next_stats = now + stats_period;
    }
    if (!config_.status_file.empty() && now >= next_status) {
      try {
        writeFileAtomically(config_.status_file,
                            statusJson(*core_, laser_.get(), config_.robot_bases,
                                       static_cast<double>(now - t0) * 1e-9));
        status_failing = false;
      } catch (const HubError& e) {
        // A full disk must not stop the hub; logged once per failing streak.
        if (!status_failing) log_(std::string("status_file: ") + e.what());
        status_failing = true;
      }
      next_status = now + status_period;
    }
    if (round_log_ != nullptr && now >= next_flush) {
      std::fflush(round_log_);
      next_flush = now + 20000000LL;
    }
  }
  if (round_log_ != nullptr) std::fflush(round_log_);
  if (laser_) {
    const laser::LaserClientStats st = laser_->clientStats();
    log_("laser final scans=" + std::to_string(st.scans) + " connects=" +
         std::to_string(st.connects) + " disconnects=" + std::to_string(st.disconnects) +
         " checksum_errors=" + std::to_string(st.decoder.checksum_errors) +
         " dropped_scans=" + std::to_string(st.decoder.dropped_scans));
    laser_->stop();
  }
  log_("final " + core_->statsLine() + " wakeups=" + std::to_string(wakeups) +
       " datagrams=" + std::to_string(datagrams));
}

}  // namespace coop::hub
