#include "coop/laser/transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "coop/laser/error.hpp"

namespace coop::laser {
namespace {

/// Shared read/write over a file descriptor.
class FdTransport : public Transport {
 public:
  ~FdTransport() override { FdTransport::close(); }
  void close() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool isOpen() const override { return fd_ >= 0; }

  void write(std::string_view bytes) override {
    std::size_t done = 0;
    while (done < bytes.size()) {
      if (fd_ < 0) throw LaserError(describe() + ": not open");
      const ssize_t n = writeSome(bytes.data() + done, bytes.size() - done);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) {
        pollfd pfd{fd_, POLLOUT, 0};
        ::poll(&pfd, 1, 100);
        continue;
      }
      if (n <= 0) fail("write");
      done += static_cast<std::size_t>(n);
    }
  }

  std::size_t read(char* buffer, std::size_t size, int timeout_ms) override {
    if (fd_ < 0) throw LaserError(describe() + ": not open");
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, timeout_ms);
    if (ready < 0) {
      if (errno == EINTR) return 0;
      fail("poll");
    }
    if (ready == 0) return 0;
    const ssize_t n = ::read(fd_, buffer, size);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return 0;
    if (n == 0) {
      close();
      throw LaserError(describe() + ": connection closed by the sensor");
    }
    if (n < 0) fail("read");
    return static_cast<std::size_t>(n);
  }

 protected:
  virtual ssize_t writeSome(const char* data, std::size_t n) { return ::write(fd_, data, n); }
  [[noreturn]] void fail(const char* what) {
    const std::string err = std::strerror(errno);
    close();
    throw LaserError(describe() + ": " + what + ": " + err);
  }
  int fd_ = -1;
};

class TcpTransport final : public FdTransport {
 public:
  TcpTransport(std::string host, std::uint16_t port, int timeout_ms)
      : host_(std::move(host)), port_(port), timeout_ms_(timeout_ms) {}

  std::string describe() const override { return "tcp:" + host_ + ":" + std::to_string(port_); }

  void open() override {
    close();
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* res = nullptr;
    const std::string service = std::to_string(port_);
    if (::getaddrinfo(host_.c_str(), service.c_str(), &hints, &res) != 0 || res == nullptr) {
      throw LaserError(describe() + ": cannot resolve host");
    }
    const int fd = ::socket(res->ai_family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) {
      ::freeaddrinfo(res);
      throw LaserError(describe() + ": socket: " + std::strerror(errno));
    }
    const int rc = ::connect(fd, res->ai_addr, res->ai_addrlen);
    ::freeaddrinfo(res);
    if (rc != 0 && errno != EINPROGRESS) {
      const std::string err = std::strerror(errno);
      ::close(fd);
      throw LaserError(describe() + ": connect: " + err);
    }
    if (rc != 0) {
      pollfd pfd{fd, POLLOUT, 0};
      int soerr = 0;
      socklen_t len = sizeof soerr;
      if (::poll(&pfd, 1, timeout_ms_) <= 0 ||
          ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &soerr, &len) != 0 || soerr != 0) {
        ::close(fd);
        throw LaserError(describe() + ": connect: " + (soerr ? std::strerror(soerr) : "timed out"));
      }
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    fd_ = fd;
  }

 protected:
  ssize_t writeSome(const char* data, std::size_t n) override {
    return ::send(fd_, data, n, MSG_NOSIGNAL);
  }

 private:
  std::string host_;
  std::uint16_t port_;
  int timeout_ms_;
};

speed_t baudConstant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 500000:
      return B500000;
    case 750000:
      return B500000;  // not in termios; CDC devices ignore the rate
    default:
      throw LaserError("serial: unsupported baud rate " + std::to_string(baud));
  }
}

class SerialTransport final : public FdTransport {
 public:
  SerialTransport(std::string device, int baud) : device_(std::move(device)), baud_(baud) {
    (void)baudConstant(baud_);  // validate early
  }

  std::string describe() const override { return "serial:" + device_; }

  void open() override {
    close();
    const int fd = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw LaserError(describe() + ": open: " + std::strerror(errno));
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
      const std::string err = std::strerror(errno);
      ::close(fd);
      throw LaserError(describe() + ": not a terminal: " + err);
    }
    ::cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    const speed_t speed = baudConstant(baud_);
    ::cfsetispeed(&tio, speed);
    ::cfsetospeed(&tio, speed);
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
      const std::string err = std::strerror(errno);
      ::close(fd);
      throw LaserError(describe() + ": tcsetattr: " + err);
    }
    ::tcflush(fd, TCIOFLUSH);
    fd_ = fd;
  }

 private:
  std::string device_;
  int baud_;
};

std::uint16_t parsePort(const std::string& s) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v <= 0 || v > 65535) throw LaserError("bad port: " + s);
  return static_cast<std::uint16_t>(v);
}

}  // namespace

std::unique_ptr<Transport> makeTcpTransport(const std::string& host, std::uint16_t port,
                                            int connect_timeout_ms) {
  return std::make_unique<TcpTransport>(host, port, connect_timeout_ms);
}

std::unique_ptr<Transport> makeSerialTransport(const std::string& device, int baud) {
  return std::make_unique<SerialTransport>(device, baud);
}

std::unique_ptr<Transport> makeTransport(const std::string& endpoint) {
  std::string rest = endpoint;
  bool serial = !rest.empty() && rest[0] == '/';
  if (rest.rfind("serial:", 0) == 0) {
    serial = true;
    rest = rest.substr(7);
  } else if (rest.rfind("tcp:", 0) == 0) {
    rest = rest.substr(4);
  }
  if (serial) {
    const std::size_t colon = rest.rfind(':');
    if (colon != std::string::npos) {
      const std::string b = rest.substr(colon + 1);
      char* end = nullptr;
      const long baud = std::strtol(b.c_str(), &end, 10);
      if (b.empty() || *end != '\0' || baud <= 0) throw LaserError("bad baud rate: " + b);
      return makeSerialTransport(rest.substr(0, colon), static_cast<int>(baud));
    }
    return makeSerialTransport(rest.empty() ? kDefaultSerialDevice : rest);
  }
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos) {
    return makeTcpTransport(rest.empty() ? kDefaultSensorHost : rest, kDefaultSensorPort);
  }
  return makeTcpTransport(rest.substr(0, colon), parsePort(rest.substr(colon + 1)));
}

}  // namespace coop::laser
