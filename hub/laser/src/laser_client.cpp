#include "coop/laser/laser_client.hpp"

#include <chrono>
#include <cstdio>

#include "coop/laser/error.hpp"

namespace coop::laser {
namespace {

std::string fourDigits(int v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", v);
  return buf;
}

}  // namespace

double LaserClient::steadySecondsNow() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

LaserClient::LaserClient(std::unique_ptr<Transport> transport, LaserClientConfig config)
    : transport_(std::move(transport)), config_(config) {}

LaserClient::~LaserClient() { stop(); }

void LaserClient::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void LaserClient::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (transport_ && transport_->isOpen()) {
    try {
      transport_->write("QT\n");
    } catch (const LaserError&) {
    }
    transport_->close();
  }
  streaming_ = false;
}

bool LaserClient::isStale(double now_s) const {
  const double last = last_scan_time_.load();
  return last <= 0.0 || now_s - last > config_.stale_timeout_s;
}

bool LaserClient::latestScan(Scan& out, std::uint64_t& seq) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (seq_ == 0) return false;
  out = latest_;
  seq = seq_;
  return true;
}

bool LaserClient::waitForScan(Scan& out, std::uint64_t& seq, std::uint64_t after_seq,
                              double timeout_s) const {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool got = scan_cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                     [&] { return seq_ > after_seq; });
  if (!got) return false;
  out = latest_;
  seq = seq_;
  return true;
}

SensorParams LaserClient::params() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return params_;
}

std::map<std::string, std::string> LaserClient::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

LaserClientStats LaserClient::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool LaserClient::sleepFor(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  return !stop_cv_.wait_for(lock, std::chrono::duration<double>(seconds),
                            [&] { return stop_.load(); });
}

void LaserClient::run() {
  double backoff = config_.backoff_initial_s;
  while (!stop_) {
    bool opened = false;
    try {
      transport_->open();
      opened = true;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.connects;
      }
      decoder_.reset();
      if (handshake()) {
        backoff = config_.backoff_initial_s;
        stream();  // returns on stop, or throws / returns on a lost stream
      } else {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.handshake_failures;
      }
    } catch (const LaserError&) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!opened) {
        ++stats_.connect_failures;
      } else if (streaming_) {
        ++stats_.disconnects;
      } else {
        ++stats_.handshake_failures;
      }
    }
    const bool was_streaming = streaming_.exchange(false);
    if (transport_->isOpen() && !stop_) transport_->close();
    if (stop_) break;
    if (was_streaming) backoff = config_.backoff_initial_s;
    if (!sleepFor(backoff)) break;
    backoff = std::min(backoff * 2.0, config_.backoff_max_s);
  }
}

void LaserClient::pump(int timeout_ms) {
  char buffer[4096];
  const std::size_t n = transport_->read(buffer, sizeof buffer, timeout_ms);
  if (n == 0) return;
  decoder_.feed(std::string_view(buffer, n), frames_);
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.decoder = decoder_.stats();
}

bool LaserClient::awaitReply(const std::string& command, ScipReply& reply) {
  const double deadline = steadySecondsNow() + config_.reply_timeout_s;
  while (!stop_ && steadySecondsNow() < deadline) {
    frames_.clear();
    pump(50);
    for (ScipFrame& f : frames_) {
      if (f.kind == ScipFrame::Kind::kReply && f.reply.command == command) {
        reply = std::move(f.reply);
        return true;
      }
      // Scans of a stream still running from an earlier session are ignored.
    }
  }
  return false;
}

bool LaserClient::handshake() {
  ScipReply reply;
  // Older URG-04LX firmware starts in SCIP 1.1: "SCIP2.0" switches it (a
  // SCIP 2.0 sensor rejects the command; either reply is skipped below). Then
  // stop any stream left running and read the sensor's identity and geometry.
  transport_->write("SCIP2.0\nQT\n");
  if (!awaitReply("QT", reply)) return false;
  transport_->write("VV\n");
  if (!awaitReply("VV", reply) || reply.status != "00") return false;
  const auto version = infoFields(reply);
  transport_->write("PP\n");
  SensorParams params;
  if (!awaitReply("PP", reply) || !parseParams(reply, params)) return false;
  transport_->write("BM\n");
  if (!awaitReply("BM", reply) || (reply.status != "00" && reply.status != "02")) return false;
  const int start =
      config_.start_step >= 0 ? std::max(config_.start_step, params.amin) : params.amin;
  const int end = config_.end_step >= 0 ? std::min(config_.end_step, params.amax) : params.amax;
  const int cluster = std::max(1, std::min(99, config_.cluster));
  char cl[4];
  std::snprintf(cl, sizeof cl, "%02d", cluster);
  const std::string md = "MD" + fourDigits(start) + fourDigits(end) + cl + "000";
  transport_->write(md + "\n");
  if (!awaitReply("MD", reply) || reply.status != "00") return false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    params_ = params;
    version_ = version;
  }
  streaming_ = true;
  return true;
}

void LaserClient::deliver(const RawScan& raw) {
  const double now = steadySecondsNow();
  SensorParams params;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    params = params_;
  }
  Scan scan = Scan::fromRaw(raw, params, now);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = scan;
    ++seq_;
    ++stats_.scans;
  }
  last_scan_time_ = now;
  scan_cv_.notify_all();
  if (callback_) callback_(scan);
}

void LaserClient::stream() {
  double last_bytes = steadySecondsNow();
  double last_scan = last_bytes;
  while (!stop_) {
    frames_.clear();
    const std::uint64_t before = decoder_.stats().bytes;
    pump(50);
    const double now = steadySecondsNow();
    if (decoder_.stats().bytes != before) last_bytes = now;
    for (const ScipFrame& f : frames_) {
      if (f.kind == ScipFrame::Kind::kScan && f.scan.command == "MD") {
        deliver(f.scan);
        last_scan = now;
      }
    }
    if (now - last_bytes > config_.silence_timeout_s ||
        now - last_scan > config_.no_scan_restart_s) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.disconnects;
      return;  // reconnect: the stream stopped
    }
  }
}

}  // namespace coop::laser
