#include "coop/linux/udp_transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

namespace coop::linux_target {

std::int64_t MonotonicClock::nowNs() const {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

Status UdpTransport::open(const char* host, std::uint16_t port) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  if (host == nullptr || port == 0 || ::inet_pton(AF_INET, host, &sa.sin_addr) != 1)
    return Status::kInvalidArgument;
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Status::kInvalidArgument;
  // connect() also filters: only datagrams from the hub's address reach us.
  if (::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    ::close(fd);
    return Status::kInvalidArgument;
  }
  fd_ = fd;
  return Status::kOk;
}

std::uint16_t UdpTransport::localPort() const {
  if (fd_ < 0) return 0;
  sockaddr_in sa{};
  socklen_t len = sizeof sa;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len) != 0) return 0;
  return ntohs(sa.sin_port);
}

Status UdpTransport::send(const std::uint8_t* data, std::size_t size) {
  if (fd_ < 0) return Status::kInvalidArgument;
  // ECONNREFUSED (the hub is down) and a full buffer are losses, as on any network.
  const ssize_t n = ::send(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL);
  return n == static_cast<ssize_t>(size) ? Status::kOk : Status::kInvalidArgument;
}

std::size_t UdpTransport::receive(std::uint8_t* buf, std::size_t capacity,
                                  std::int64_t timeout_ns) {
  if (fd_ < 0) return 0;
  MonotonicClock clock;
  const std::int64_t deadline = clock.nowNs() + (timeout_ns > 0 ? timeout_ns : 0);
  for (;;) {
    const ssize_t n = ::recv(fd_, buf, capacity, MSG_DONTWAIT);
    if (n > 0) return static_cast<std::size_t>(n);
    // ECONNREFUSED after a send to a closed port: nothing to read, keep waiting.
    const std::int64_t left = deadline - clock.nowNs();
    if (left <= 0) return 0;
    timespec ts{static_cast<time_t>(left / 1000000000LL), static_cast<long>(left % 1000000000LL)};
    pollfd pfd{fd_, POLLIN, 0};
    const int r = ::ppoll(&pfd, 1, &ts, nullptr);
    if (r < 0 && errno != EINTR) return 0;
  }
}

}  // namespace coop::linux_target
