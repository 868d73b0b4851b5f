#pragma once
// A SCIP 2.0 sensor emulator: answers VV, PP, II, BM, QT, RS, MD/GD/MS/GS as a
// UTM-30LX does (its PP values by default) and streams MD scans of a Scene
// every scan period (25 ms). It serves one TCP client at a time (as the
// sensor does) or an already-open file descriptor (a pseudo-terminal, to test
// the serial transport). Faults can be injected for the robustness tests.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "coop/laser/scene.hpp"

namespace coop::laser {

/// Fault injection; "every N" counts scans sent (0 = never).
struct FaultOptions {
  int bad_checksum_every = 0;  ///< corrupt one data line's checksum in every Nth scan
  int truncate_every = 0;      ///< cut every Nth scan frame in the middle of a line
  int error_status_every = 0;  ///< replace every Nth scan by an error-status frame ("50")
  int disconnect_every = 0;    ///< close the connection after every N scans
  double down_s = 0.0;         ///< after such a disconnect, refuse clients for this long [s]
};

struct SimOptions {
  SensorParams params = SensorParams::utm30lx();
  double scan_period_s = 0.025;  ///< one scan per period (UTM-30LX: 25 ms)
  FaultOptions faults;
  bool verbose = false;  ///< log commands and connections to stderr
};

class ScipSimulator {
 public:
  ScipSimulator(Scene scene, SimOptions options);
  ~ScipSimulator();
  ScipSimulator(const ScipSimulator&) = delete;
  ScipSimulator& operator=(const ScipSimulator&) = delete;

  /// Listens on host:port (port 0: any free port, see port()) and serves
  /// clients in a background thread. Throws LaserError when it cannot bind.
  void listenTcp(const std::string& host, std::uint16_t port);
  /// Serves an open descriptor (e.g. a pty master) in a background thread;
  /// the simulator closes it on stop().
  void serveFd(int fd);
  /// Stops serving and joins the thread (idempotent).
  void stop();

  std::uint16_t port() const { return port_; }
  /// Scene time [s]: seconds since the simulator was constructed (the sensor
  /// time stamp is this in ms, modulo 2^24).
  double sceneTime() const;
  std::uint64_t scansSent() const { return scans_sent_.load(); }
  std::uint64_t connections() const { return connections_.load(); }
  /// Replaces the scene (thread-safe); the mount pose is taken from it too.
  void setScene(const Scene& scene);
  /// Serves these ranges instead of rendering the scene (thread-safe): the
  /// range [m] seen at each step 0, 1, ... (+inf: nothing hit). An outside
  /// renderer (the MuJoCo simulator's ray caster) publishes every scan this
  /// way; noise and the sensor's range limits still apply. Empty: the scene again.
  void setExternalRanges(std::vector<double> range_by_step);
  /// Closes the current client connection now (a cable pulled).
  void dropClient() { drop_requested_ = true; }

  /// Renders one MD/GD data block: the value [mm] per group of `cluster` steps
  /// from start to end (the minimum of each group), error code 1 where nothing
  /// is hit, at scene time t.
  std::vector<std::uint32_t> render(int start, int end, int cluster, double t);

 private:
  enum class Served : std::uint8_t { kPeerClosed, kDropped, kStopped };
  void acceptLoop();
  Served serveConnection(int fd);
  bool handleCommand(int fd, const std::string& cmd);
  bool sendScan(int fd);

  Scene scene_;
  std::vector<double> external_ranges_;  ///< by step; empty: render scene_
  SimOptions options_;
  std::mutex scene_mutex_;
  std::mt19937 rng_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> drop_requested_{false};
  std::atomic<std::uint64_t> scans_sent_{0};
  std::atomic<std::uint64_t> connections_{0};
  int listen_fd_ = -1;
  int serve_fd_ = -1;
  std::uint16_t port_ = 0;
  double t0_ = 0.0;

  // Per-connection streaming state.
  bool laser_on_ = false;
  bool streaming_ = false;
  std::string stream_cmd_;  ///< "MD" or "MS"
  int stream_start_ = 0, stream_end_ = 0, stream_cluster_ = 1, stream_skip_ = 0;
  int stream_left_ = 0;      ///< scans left; 0 = continuous
  std::string stream_tail_;  ///< ";string" part of the command, echoed
  double next_scan_ = 0.0;
  bool drop_after_send_ = false;
};

/// Seconds on the steady clock (the clock of Scan::host_time_s).
double steadySeconds();

}  // namespace coop::laser
