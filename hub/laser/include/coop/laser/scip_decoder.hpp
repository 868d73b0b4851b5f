#pragma once
// Incremental SCIP 2.0 decoder: feed it bytes as they arrive from any
// transport (TCP, serial, a file, a fuzzer) and it returns complete frames.
//
// A SCIP 2.0 frame is a sequence of LF-terminated lines ending in an empty line:
//   echo line      the command as the sensor received it, e.g. "MD0000108001000"
//   status line    two characters + checksum, e.g. "00P" (accepted), "99b" (data)
//   [timestamp]    scans only: 4 encoded characters + checksum (ms, 24 bits)
//   payload lines  scans: the data block, at most 64 characters + checksum each;
//                  replies (VV, PP, ...): "NAME:value;" + checksum of "NAME:value"
//   empty line
// Robustness: a line with a bad checksum drops its frame (counted), a line that
// does not fit the frame's structure aborts it, and parsing restarts at the
// next frame (an echo line found at the end of a broken line, as left by a
// truncated frame, or else the line after the next empty line).
// Depends on the standard library only (the fuzz target builds it with clang).

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace coop::laser {

/// One decoded measurement frame (MD/GD: 3-character ranges; MS/GS: 2-character).
struct RawScan {
  std::string command;                ///< "MD", "GD", "MS" or "GS"
  int start_step = 0;                 ///< first step requested
  int end_step = 0;                   ///< last step requested
  int cluster = 1;                    ///< steps grouped per value (00 is read as 1)
  int remaining = -1;                 ///< MD/MS: scans left (0 = continuous); GD/GS: -1
  std::uint32_t timestamp_ms = 0;     ///< sensor time stamp [ms], wraps at 2^24
  std::vector<std::uint32_t> values;  ///< raw values [mm]; < DMIN are error codes
};

/// Any other frame: the reply to VV, PP, II, BM, QT, RS, or an MD/GD
/// acknowledgement or error status.
struct ScipReply {
  std::string echo;                ///< the echo line
  std::string command;             ///< its first two characters
  std::string status;              ///< two status characters ("00", "99", errors)
  std::vector<std::string> lines;  ///< further lines, checksum removed (info lines keep
                                   ///< "NAME:value", without the ';')
};

struct ScipFrame {
  enum class Kind : std::uint8_t { kScan, kReply };
  Kind kind = Kind::kReply;
  RawScan scan;     ///< valid when kind == kScan
  ScipReply reply;  ///< valid when kind == kReply
};

/// Running counters (never reset by reset()).
struct DecoderStats {
  std::uint64_t bytes = 0;            ///< bytes fed
  std::uint64_t scans = 0;            ///< scan frames delivered
  std::uint64_t replies = 0;          ///< reply frames delivered
  std::uint64_t checksum_errors = 0;  ///< lines whose checksum was wrong
  std::uint64_t dropped_scans = 0;    ///< scan frames lost (checksum, truncation, bad data)
  std::uint64_t resyncs = 0;          ///< frames abandoned for structural reasons or garbage
  std::uint64_t error_status = 0;     ///< frames with a status other than "00"/"99"
};

class ScipDecoder {
 public:
  /// max_line: longest accepted line without its LF; longer lines are garbage.
  explicit ScipDecoder(std::size_t max_line = 512);

  /// Feeds bytes; appends each frame completed by them to out.
  void feed(std::string_view bytes, std::vector<ScipFrame>& out);

  /// Forgets any partial line and frame (call after reopening a connection).
  void reset();

  const DecoderStats& stats() const { return stats_; }

 private:
  enum class State : std::uint8_t { kEcho, kStatus, kTimestamp, kData, kReplyLines, kSkip };

  void onLine(std::string_view line, std::vector<ScipFrame>& out);
  void startFrame(std::string_view echo);
  void abortFrame(std::string_view line, bool checksum_error);
  void finishScan(std::vector<ScipFrame>& out);
  bool isScanFrame() const { return scan_chars_ > 0; }

  std::size_t max_line_;
  std::string line_;
  bool line_overflow_ = false;
  State state_ = State::kEcho;
  ScipFrame frame_;
  std::size_t scan_chars_ = 0;     ///< characters per value (0: not a scan command)
  std::size_t expected_data_ = 0;  ///< data characters the echo announces
  std::string data_;               ///< data block collected so far
  std::size_t reply_lines_ = 0;
  DecoderStats stats_;
};

/// Sensor geometry read from the PP reply (SCIP 2.0 names).
struct SensorParams {
  std::string model;       ///< MODL
  std::uint32_t dmin = 0;  ///< DMIN: shortest valid range [mm]
  std::uint32_t dmax = 0;  ///< DMAX: longest valid range [mm]
  int ares = 0;            ///< ARES: steps per full turn
  int amin = 0;            ///< AMIN: first measurable step
  int amax = 0;            ///< AMAX: last measurable step
  int afrt = 0;            ///< AFRT: step of the front direction (angle 0)
  int scan_rpm = 0;        ///< SCAN: motor speed [rpm]

  /// The UTM-30LX's values (the emulator's defaults).
  static SensorParams utm30lx();
  /// Scan period [s] = 60 / rpm.
  double scanPeriod() const { return scan_rpm > 0 ? 60.0 / scan_rpm : 0.0; }
};

/// "NAME:value" lines of a reply (VV, PP, II) as a map.
std::map<std::string, std::string> infoFields(const ScipReply& reply);

/// Reads DMIN, DMAX, ARES, AMIN, AMAX, AFRT, SCAN (and MODL) from a PP reply.
/// Returns false (out untouched) unless the status is "00", every numeric
/// field is present and the geometry is consistent (amin <= afrt <= amax < ares, dmin < dmax).
bool parseParams(const ScipReply& reply, SensorParams& out);

}  // namespace coop::laser
