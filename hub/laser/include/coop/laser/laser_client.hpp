#pragma once
// A SCIP 2.0 sensor client: opens a transport, runs the handshake
// (QT, VV, PP, BM, then MD continuous), delivers scans from a background
// thread, and reopens a lost connection with exponential back-off. The hub
// asks isStale() to flag the obstacles as stale while no valid scan has
// arrived for longer than the timeout.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "coop/laser/scan.hpp"
#include "coop/laser/scip_decoder.hpp"
#include "coop/laser/transport.hpp"

namespace coop::laser {

struct LaserClientConfig {
  double stale_timeout_s = 0.3;    ///< no valid scan for longer: stale
  double reply_timeout_s = 1.0;    ///< handshake: wait this long for each reply
  double silence_timeout_s = 1.0;  ///< streaming: no byte for this long -> reconnect
  double no_scan_restart_s = 2.0;  ///< streaming: no valid scan for this long -> reconnect
  double backoff_initial_s = 0.1;  ///< first retry delay after a failure
  double backoff_max_s = 2.0;      ///< the delay doubles up to this
  int start_step = -1;             ///< first step; -1: the sensor's AMIN
  int end_step = -1;               ///< last step; -1: the sensor's AMAX
  int cluster = 1;                 ///< steps per value
};

struct LaserClientStats {
  std::uint64_t connects = 0;            ///< transports opened
  std::uint64_t connect_failures = 0;    ///< open() failed
  std::uint64_t handshake_failures = 0;  ///< a reply missing, wrong or an error status
  std::uint64_t disconnects = 0;         ///< streaming connections lost
  std::uint64_t scans = 0;               ///< valid scans delivered
  DecoderStats decoder;                  ///< the decoder's counters
};

class LaserClient {
 public:
  using ScanCallback = std::function<void(const Scan&)>;

  explicit LaserClient(std::unique_ptr<Transport> transport, LaserClientConfig config = {});
  ~LaserClient();
  LaserClient(const LaserClient&) = delete;
  LaserClient& operator=(const LaserClient&) = delete;

  /// Called from the client's thread for each valid scan. Set before start().
  void setScanCallback(ScanCallback callback) { callback_ = std::move(callback); }

  void start();
  /// Stops the thread (sends QT if connected) and closes the transport.
  void stop();

  /// The newest scan and its sequence number (1, 2, ...); false before the first.
  bool latestScan(Scan& out, std::uint64_t& seq) const;
  /// Waits up to timeout_s for a scan with a sequence number > after_seq.
  bool waitForScan(Scan& out, std::uint64_t& seq, std::uint64_t after_seq, double timeout_s) const;

  /// True when no valid scan arrived during the last stale_timeout_s seconds
  /// (and before the first scan).
  bool isStale() const { return isStale(steadySecondsNow()); }
  bool isStale(double now_s) const;
  /// Steady-clock time of the newest valid scan [s] (0 before the first).
  double lastScanTime() const { return last_scan_time_.load(); }
  bool streaming() const { return streaming_.load(); }

  /// Sensor geometry from PP (valid once streaming() was true).
  SensorParams params() const;
  /// VV fields (VEND, PROD, FIRM, PROT, SERI).
  std::map<std::string, std::string> version() const;
  LaserClientStats stats() const;

  static double steadySecondsNow();

 private:
  void run();
  bool sleepFor(double seconds);  ///< false when stopping
  bool handshake();
  bool awaitReply(const std::string& command, ScipReply& reply);
  void stream();
  void pump(int timeout_ms);  ///< one read + decode; throws on connection loss
  void deliver(const RawScan& raw);

  std::unique_ptr<Transport> transport_;
  LaserClientConfig config_;
  ScanCallback callback_;
  ScipDecoder decoder_;
  std::vector<ScipFrame> frames_;

  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> streaming_{false};
  std::atomic<double> last_scan_time_{0.0};
  mutable std::mutex mutex_;
  mutable std::condition_variable scan_cv_;
  std::condition_variable stop_cv_;
  Scan latest_;
  std::uint64_t seq_ = 0;
  SensorParams params_;
  std::map<std::string, std::string> version_;
  LaserClientStats stats_;
};

}  // namespace coop::laser
