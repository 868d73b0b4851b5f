#include "coop/laser/scip_simulator.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "coop/laser/error.hpp"
#include "coop/laser/scip_encoding.hpp"

namespace coop::laser {

double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

namespace {

bool allDigits(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

std::string fourDigits(int v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", v);
  return buf;
}

std::string twoDigits(int v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d", v);
  return buf;
}

/// Writes everything; false when the peer is gone.
bool writeAll(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == ENOTSOCK) {
      const ssize_t m = ::write(fd, data.data() + done, data.size() - done);
      if (m < 0 && errno == EINTR) continue;
      if (m <= 0) return false;
      done += static_cast<std::size_t>(m);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// echo, status (with checksum), info lines, empty line.
std::string replyFrame(const std::string& echo, const std::string& status,
                       const std::vector<std::string>& info = {}) {
  std::string out = echo + "\n";
  scip::appendLine(out, status);
  for (const std::string& line : info) {
    out += line + ";";
    out.push_back(scip::checksum(line));
    out.push_back('\n');
  }
  out.push_back('\n');
  return out;
}

}  // namespace

ScipSimulator::ScipSimulator(Scene scene, SimOptions options)
    : scene_(std::move(scene)), options_(std::move(options)), rng_(scene_.seed) {
  t0_ = steadySeconds();
}

ScipSimulator::~ScipSimulator() { stop(); }

double ScipSimulator::sceneTime() const { return steadySeconds() - t0_; }

void ScipSimulator::setScene(const Scene& scene) {
  std::lock_guard<std::mutex> lock(scene_mutex_);
  scene_ = scene;
}

void ScipSimulator::setExternalRanges(std::vector<double> range_by_step) {
  std::lock_guard<std::mutex> lock(scene_mutex_);
  external_ranges_ = std::move(range_by_step);
}

void ScipSimulator::listenTcp(const std::string& host, std::uint16_t port) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw LaserError(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw LaserError("emulator: not an IPv4 address: " + host);
  }
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, 4) != 0) {
    const std::string err = std::strerror(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw LaserError("emulator: cannot listen on " + host + ":" + std::to_string(port) + ": " +
                     err);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  stop_ = false;
  thread_ = std::thread([this] { acceptLoop(); });
}

void ScipSimulator::serveFd(int fd) {
  serve_fd_ = fd;
  stop_ = false;
  thread_ = std::thread([this] {
    // A terminal outlives its users: serve the next one after a client closes it.
    connections_++;
    while (!stop_) {
      (void)serveConnection(serve_fd_);
      if (!stop_) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
}

void ScipSimulator::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  if (serve_fd_ >= 0) ::close(serve_fd_);
  listen_fd_ = -1;
  serve_fd_ = -1;
}

void ScipSimulator::acceptLoop() {
  double refuse_until = 0.0;
  while (!stop_) {
    pollfd pfd{listen_fd_, POLLIN, 0};
    if (::poll(&pfd, 1, 50) <= 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    if (steadySeconds() < refuse_until) {
      ::close(fd);  // the sensor is "rebooting": connection refused at once
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    connections_++;
    if (options_.verbose) std::fprintf(stderr, "coop-scip-sim: client connected\n");
    const Served why = serveConnection(fd);
    ::close(fd);
    if (options_.verbose) std::fprintf(stderr, "coop-scip-sim: client gone\n");
    if (why == Served::kDropped) refuse_until = steadySeconds() + options_.faults.down_s;
  }
}

ScipSimulator::Served ScipSimulator::serveConnection(int fd) {
  laser_on_ = false;
  streaming_ = false;
  drop_requested_ = false;
  drop_after_send_ = false;
  int scans_this_connection = 0;
  std::string pending;
  char buf[512];
  while (!stop_) {
    int timeout_ms = 50;
    if (streaming_) {
      const double wait = next_scan_ - steadySeconds();
      timeout_ms = wait <= 0.0 ? 0 : std::min(50, static_cast<int>(wait * 1000.0) + 1);
    }
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, timeout_ms);
    if (ready > 0) {
      if (pfd.revents & (POLLERR | POLLNVAL)) return Served::kPeerClosed;
      if (pfd.revents & (POLLIN | POLLHUP)) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n <= 0) return Served::kPeerClosed;
        pending.append(buf, static_cast<std::size_t>(n));
        std::size_t at;
        while ((at = pending.find_first_of("\r\n")) != std::string::npos) {
          const std::string cmd = pending.substr(0, at);
          pending.erase(0, at + 1);
          if (cmd.empty()) continue;
          if (options_.verbose) std::fprintf(stderr, "coop-scip-sim: < %s\n", cmd.c_str());
          if (!handleCommand(fd, cmd)) return Served::kPeerClosed;
        }
        if (pending.size() > 256) pending.clear();  // no command is that long
      }
    }
    if (drop_requested_) return Served::kDropped;
    if (streaming_ && steadySeconds() >= next_scan_) {
      if (!sendScan(fd)) return Served::kPeerClosed;
      next_scan_ += options_.scan_period_s * (stream_skip_ + 1);  // MD's skip count
      const double now = steadySeconds();
      if (next_scan_ < now - options_.scan_period_s) next_scan_ = now + options_.scan_period_s;
      ++scans_this_connection;
      const int every = options_.faults.disconnect_every;
      if (every > 0 && scans_this_connection >= every) return Served::kDropped;
    }
  }
  return Served::kStopped;
}

std::vector<std::uint32_t> ScipSimulator::render(int start, int end, int cluster, double t) {
  std::lock_guard<std::mutex> lock(scene_mutex_);
  const SensorParams& p = options_.params;
  const int groups = (end - start + cluster) / cluster;
  std::vector<std::uint32_t> values(static_cast<std::size_t>(groups), 1u);
  std::normal_distribution<double> noise(0.0, scene_.noise_m > 0.0 ? scene_.noise_m : 1.0);
  const PlaneGeometry geometry = scene_.planeGeometry(t);
  for (int g = 0; g < groups; ++g) {
    std::uint32_t best = 0;
    for (int k = 0; k < cluster; ++k) {
      const int step = start + g * cluster + k;
      if (step > end) break;
      const double theta = (step - p.afrt) * (2.0 * Scan::kPiD / p.ares);
      double r = std::numeric_limits<double>::infinity();
      if (external_ranges_.empty())
        r = geometry.cast(theta);
      else if (step >= 0 && static_cast<std::size_t>(step) < external_ranges_.size())
        r = external_ranges_[static_cast<std::size_t>(step)];
      if (!std::isfinite(r)) continue;
      if (scene_.noise_m > 0.0) r += noise(rng_);
      const double mm = std::round(r * 1000.0);
      if (mm < p.dmin || mm > p.dmax) continue;
      const auto v = static_cast<std::uint32_t>(mm);
      if (best == 0 || v < best) best = v;
    }
    values[static_cast<std::size_t>(g)] = best == 0 ? 1u : best;
  }
  return values;
}

bool ScipSimulator::sendScan(int fd) {
  const std::uint64_t k = ++scans_sent_;
  const FaultOptions& f = options_.faults;
  std::string echo = stream_cmd_ + fourDigits(stream_start_) + fourDigits(stream_end_) +
                     twoDigits(stream_cluster_) + std::to_string(stream_skip_);
  if (stream_left_ > 0) {
    --stream_left_;
    echo += twoDigits(stream_left_);
    if (stream_left_ == 0) streaming_ = false;
  } else {
    echo += "00";
  }
  echo += stream_tail_;
  auto every = [k](int n) { return n > 0 && k % static_cast<std::uint64_t>(n) == 0; };
  if (every(f.error_status_every)) return writeAll(fd, replyFrame(echo, "50"));

  const double t = sceneTime();
  const std::vector<std::uint32_t> values =
      render(stream_start_, stream_end_, stream_cluster_ == 0 ? 1 : stream_cluster_, t);
  const std::size_t chars = stream_cmd_[1] == 'D' ? 3 : 2;
  std::string payload;
  payload.reserve(values.size() * chars);
  for (const std::uint32_t v : values) payload += scip::encode(v, chars);

  std::string frame = echo + "\n";
  scip::appendLine(frame, "99");
  scip::appendLine(frame, scip::encode(static_cast<std::uint32_t>(t * 1000.0) & 0xFFFFFFu, 4));
  const std::size_t data_begin = frame.size();
  scip::appendDataBlock(frame, payload);
  frame.push_back('\n');
  if (every(f.bad_checksum_every)) {
    // The checksum of the third data line (or the last one) is off by one.
    const std::size_t line = std::min<std::size_t>(2, payload.size() / scip::kDataLineChars);
    const std::size_t at =
        data_begin + line * (scip::kDataLineChars + 2) +
        std::min(scip::kDataLineChars, payload.size() - line * scip::kDataLineChars);
    frame[at] = frame[at] == 'o' ? '0' : static_cast<char>(frame[at] + 1);
  }
  if (every(f.truncate_every)) {
    // Cut in the middle of a data line: the frame loses its tail and its
    // empty line, and the next frame follows directly.
    frame.resize(data_begin +
                 (payload.size() / 2 / scip::kDataLineChars) * (scip::kDataLineChars + 2) + 20);
  }
  return writeAll(fd, frame);
}

bool ScipSimulator::handleCommand(int fd, const std::string& cmd) {
  const SensorParams& p = options_.params;
  const std::string op = cmd.substr(0, 2);
  if (op == "VV") {
    return writeAll(fd,
                    replyFrame(cmd, "00",
                               {"VEND:Hokuyo Automatic Co.,Ltd.",
                                "PROD:SOKUIKI Sensor TOP-URG UTM-30LX (coop-scip-sim)",
                                "FIRM:1.1.6(coop emulator)", "PROT:SCIP 2.0", "SERI:00000000"}));
  }
  if (op == "PP") {
    return writeAll(
        fd, replyFrame(cmd, "00",
                       {"MODL:" + p.model, "DMIN:" + std::to_string(p.dmin),
                        "DMAX:" + std::to_string(p.dmax), "ARES:" + std::to_string(p.ares),
                        "AMIN:" + std::to_string(p.amin), "AMAX:" + std::to_string(p.amax),
                        "AFRT:" + std::to_string(p.afrt), "SCAN:" + std::to_string(p.scan_rpm)}));
  }
  if (op == "II") {
    return writeAll(
        fd,
        replyFrame(cmd, "00",
                   {"MODL:" + p.model, std::string("LASR:") + (laser_on_ ? "ON" : "OFF"),
                    "SCSP:Initial(" + std::to_string(p.scan_rpm) + "[rpm])",
                    "MESM:Measuring by Normal Mode", "SBPS:Ethernet 100[Mbps]",
                    "TIME:" + scip::encode(
                                  static_cast<std::uint32_t>(sceneTime() * 1000.0) & 0xFFFFFFu, 4),
                    "STAT:Stable 000 no error."}));
  }
  if (op == "BM") {
    const bool was_on = laser_on_;
    laser_on_ = true;
    return writeAll(fd, replyFrame(cmd, was_on ? "02" : "00"));
  }
  if (op == "QT" || op == "RS") {
    laser_on_ = false;
    streaming_ = false;
    return writeAll(fd, replyFrame(cmd, "00"));
  }
  if (op == "MD" || op == "MS" || op == "GD" || op == "GS") {
    const bool multi = op[0] == 'M';
    std::string body = cmd.substr(2);
    std::string tail;
    const std::size_t semi = body.find(';');
    if (semi != std::string::npos) {
      tail = body.substr(semi);
      body = body.substr(0, semi);
    }
    const std::size_t want = multi ? 13 : 10;
    const char* status = nullptr;
    if (body.size() != want) status = "0C";  // wrong length
    const std::string s_start = body.substr(0, 4), s_end = body.size() > 4 ? body.substr(4, 4) : "";
    const std::string s_cluster = body.size() > 8 ? body.substr(8, 2) : "";
    int start = 0, end = 0, cluster = 1;
    if (!status && !allDigits(s_start)) status = "01";
    if (!status && !allDigits(s_end)) status = "02";
    if (!status && !allDigits(s_cluster)) status = "03";
    if (!status) {
      start = std::stoi(s_start);
      end = std::stoi(s_end);
      cluster = std::max(1, std::stoi(s_cluster));
      if (end > p.amax || start < p.amin)
        status = "04";
      else if (end < start)
        status = "05";
    }
    if (!status && multi && !allDigits(body.substr(10, 1))) status = "06";
    if (!status && multi && !allDigits(body.substr(11, 2))) status = "07";
    if (status) return writeAll(fd, replyFrame(cmd, status));
    if (multi) {
      stream_cmd_ = op;
      stream_start_ = start;
      stream_end_ = end;
      stream_cluster_ = std::stoi(s_cluster);
      stream_skip_ = std::stoi(body.substr(10, 1));
      stream_left_ = std::stoi(body.substr(11, 2));
      stream_tail_ = tail;
      laser_on_ = true;
      streaming_ = true;
      next_scan_ = steadySeconds() + options_.scan_period_s;
      return writeAll(fd, replyFrame(cmd, "00"));
    }
    if (!laser_on_) return writeAll(fd, replyFrame(cmd, "10"));  // laser off
    const double t = sceneTime();
    const auto values = render(start, end, cluster, t);
    const std::size_t chars = op[1] == 'D' ? 3 : 2;
    std::string payload;
    for (const std::uint32_t v : values) payload += scip::encode(v, chars);
    std::string frame = cmd + "\n";
    scip::appendLine(frame, "00");
    scip::appendLine(frame, scip::encode(static_cast<std::uint32_t>(t * 1000.0) & 0xFFFFFFu, 4));
    scip::appendDataBlock(frame, payload);
    frame.push_back('\n');
    return writeAll(fd, frame);
  }
  return writeAll(fd, replyFrame(cmd, "0E"));  // unknown command
}

}  // namespace coop::laser
