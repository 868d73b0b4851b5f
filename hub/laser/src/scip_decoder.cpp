#include "coop/laser/scip_decoder.hpp"

#include <cstdlib>

#include "coop/laser/scip_encoding.hpp"

namespace coop::laser {
namespace {

bool allDigits(std::string_view s) {
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return !s.empty();
}

int toInt(std::string_view s) {
  int v = 0;
  for (const char c : s) v = v * 10 + (c - '0');
  return v;
}

/// Characters per value for a scan command, 0 for any other command.
std::size_t charsPerValue(std::string_view command) {
  if (command == "MD" || command == "GD") return 3;
  if (command == "MS" || command == "GS") return 2;
  return 0;
}

/// Length of an echo line of a scan command without the optional ";string".
std::size_t echoLength(std::string_view command) {
  return command[0] == 'M' ? 15 : 12;  // Mx: +interval(1)+scans(2)
}

/// Parses the numeric fields of a scan echo line (string part after ';' ignored).
bool parseScanEcho(std::string_view echo, RawScan& scan) {
  if (echo.size() < 12) return false;
  const std::string_view command = echo.substr(0, 2);
  if (charsPerValue(command) == 0) return false;
  std::string_view body = echo.substr(2);
  const std::size_t semi = body.find(';');
  if (semi != std::string_view::npos) body = body.substr(0, semi);
  const std::size_t want = echoLength(command) - 2;
  if (body.size() != want || !allDigits(body)) return false;
  scan.command = std::string(command);
  scan.start_step = toInt(body.substr(0, 4));
  scan.end_step = toInt(body.substr(4, 4));
  scan.cluster = toInt(body.substr(8, 2));
  if (scan.cluster == 0) scan.cluster = 1;
  scan.remaining = command[0] == 'M' ? toInt(body.substr(11, 2)) : -1;
  return scan.end_step >= scan.start_step;
}

/// True when the line looks like the echo of a scan command (used to resync).
bool isScanEcho(std::string_view line) {
  RawScan tmp;
  return parseScanEcho(line, tmp);
}

/// If a broken line ends in a scan echo (a truncated frame followed by the next
/// frame), returns that echo; otherwise an empty view.
std::string_view trailingScanEcho(std::string_view line) {
  for (const std::size_t len : {std::size_t{15}, std::size_t{12}}) {
    if (line.size() > len) {
      const std::string_view tail = line.substr(line.size() - len);
      if (echoLength(tail.substr(0, 2)) == len && isScanEcho(tail)) return tail;
    }
  }
  return {};
}

}  // namespace

ScipDecoder::ScipDecoder(std::size_t max_line) : max_line_(max_line) { line_.reserve(max_line); }

void ScipDecoder::reset() {
  line_.clear();
  line_overflow_ = false;
  if ((state_ == State::kTimestamp || state_ == State::kData) && isScanFrame()) {
    ++stats_.dropped_scans;
  }
  state_ = State::kEcho;
  data_.clear();
}

void ScipDecoder::feed(std::string_view bytes, std::vector<ScipFrame>& out) {
  stats_.bytes += bytes.size();
  for (const char c : bytes) {
    if (c == '\n') {
      std::string_view line(line_);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // tolerate CRLF
      if (line_overflow_) {
        abortFrame({}, false);
        state_ = State::kSkip;
      } else {
        onLine(line, out);
      }
      line_.clear();
      line_overflow_ = false;
    } else if (!line_overflow_) {
      if (line_.size() >= max_line_) {
        line_overflow_ = true;
        line_.clear();
      } else {
        line_.push_back(c);
      }
    }
  }
}

void ScipDecoder::startFrame(std::string_view echo) {
  frame_ = ScipFrame{};
  frame_.reply.echo = std::string(echo);
  frame_.reply.command = std::string(echo.substr(0, 2));
  scan_chars_ = 0;
  data_.clear();
  reply_lines_ = 0;
  RawScan scan;
  if (parseScanEcho(echo, scan)) {
    scan_chars_ = charsPerValue(scan.command);
    const auto steps = static_cast<std::size_t>(scan.end_step - scan.start_step + 1);
    const auto cluster = static_cast<std::size_t>(scan.cluster);
    expected_data_ = (steps + cluster - 1) / cluster * scan_chars_;
    frame_.scan = std::move(scan);
  }
  state_ = State::kStatus;
}

void ScipDecoder::abortFrame(std::string_view line, bool checksum_error) {
  if (checksum_error) ++stats_.checksum_errors;
  if (state_ != State::kEcho && state_ != State::kSkip) {
    if (isScanFrame() && state_ != State::kReplyLines) ++stats_.dropped_scans;
    if (!checksum_error) ++stats_.resyncs;
  }
  // A truncated frame runs into the next one: restart at an echo at the end of
  // the broken line, or else skip to the next empty line.
  const std::string_view echo = trailingScanEcho(line);
  if (!echo.empty()) {
    startFrame(echo);
  } else if (isScanEcho(line)) {
    startFrame(line);
  } else {
    state_ = State::kSkip;
  }
}

void ScipDecoder::finishScan(std::vector<ScipFrame>& out) {
  RawScan& scan = frame_.scan;
  const std::size_t n = data_.size() / scan_chars_;
  scan.values.resize(n);
  const std::string_view data(data_);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t v = 0;
    if (!scip::decode(data.substr(i * scan_chars_, scan_chars_), v)) {
      ++stats_.dropped_scans;
      ++stats_.resyncs;
      state_ = State::kSkip;
      return;
    }
    scan.values[i] = v;
  }
  frame_.kind = ScipFrame::Kind::kScan;
  ++stats_.scans;
  out.push_back(std::move(frame_));
  frame_ = ScipFrame{};
  state_ = State::kEcho;
}

void ScipDecoder::onLine(std::string_view line, std::vector<ScipFrame>& out) {
  switch (state_) {
    case State::kSkip:
      if (line.empty()) {
        state_ = State::kEcho;
      } else if (isScanEcho(line)) {
        // An echo right after garbage: the previous frame lost its empty line.
        startFrame(line);
      }
      return;

    case State::kEcho:
      if (line.empty()) return;  // stray empty line between frames
      if (!isScanEcho(line)) {
        const std::string_view echo = trailingScanEcho(line);
        if (!echo.empty()) {
          line = echo;  // garbage before an echo
          ++stats_.resyncs;
        } else if (charsPerValue(line.substr(0, 2)) != 0) {
          ++stats_.resyncs;  // a broken scan echo
          state_ = State::kSkip;
          return;
        }
      }
      startFrame(line);
      return;

    case State::kStatus: {
      if (line.size() != 3) {
        if (isScanFrame()) {
          abortFrame(line, false);
          return;
        }
        // The "echo" before was garbage; this line may be the real echo.
        ++stats_.resyncs;
        state_ = State::kEcho;
        onLine(line, out);
        return;
      }
      if (!scip::lineChecksumOk(line)) {
        abortFrame(line, true);
        return;
      }
      frame_.reply.status = std::string(line.substr(0, 2));
      const bool data_status =
          isScanFrame() && ((frame_.reply.status == "99" && frame_.scan.command[0] == 'M') ||
                            (frame_.reply.status == "00" && frame_.scan.command[0] == 'G'));
      if (data_status) {
        state_ = State::kTimestamp;
      } else {
        if (frame_.reply.status != "00" && frame_.reply.status != "99") ++stats_.error_status;
        state_ = State::kReplyLines;
      }
      return;
    }

    case State::kTimestamp: {
      std::uint32_t ts = 0;
      if (line.size() != 5) {
        abortFrame(line, false);
        return;
      }
      if (!scip::lineChecksumOk(line)) {
        abortFrame(line, true);
        return;
      }
      if (!scip::decode(line.substr(0, 4), ts)) {
        abortFrame(line, false);
        return;
      }
      frame_.scan.timestamp_ms = ts;
      state_ = State::kData;
      return;
    }

    case State::kData: {
      const std::size_t left = expected_data_ - data_.size();
      if (left == 0) {
        if (line.empty()) {
          finishScan(out);
        } else {
          abortFrame(line, false);
        }
        return;
      }
      const std::size_t want = left < scip::kDataLineChars ? left : scip::kDataLineChars;
      if (line.size() != want + 1) {
        abortFrame(line, false);
        return;
      }
      if (!scip::lineChecksumOk(line)) {
        abortFrame(line, true);
        return;
      }
      data_.append(line.substr(0, want));
      return;
    }

    case State::kReplyLines:
      if (line.empty()) {
        frame_.kind = ScipFrame::Kind::kReply;
        ++stats_.replies;
        out.push_back(std::move(frame_));
        frame_ = ScipFrame{};
        state_ = State::kEcho;
        return;
      }
      if (++reply_lines_ > 64) {
        abortFrame(line, false);
        return;
      }
      {
        // Info lines are "NAME:value;" + the checksum of "NAME:value".
        std::string_view payload = line.substr(0, line.size() - 1);
        if (payload.size() >= 2 && payload.back() == ';') payload.remove_suffix(1);
        if (line.size() < 2 || scip::checksum(payload) != line.back()) {
          abortFrame(line, true);
          return;
        }
        frame_.reply.lines.emplace_back(payload);
      }
      return;
  }
}

SensorParams SensorParams::utm30lx() {
  SensorParams p;
  p.model = "UTM-30LX";
  p.dmin = 23;
  p.dmax = 60000;
  p.ares = 1440;
  p.amin = 0;
  p.amax = 1080;
  p.afrt = 540;
  p.scan_rpm = 2400;
  return p;
}

std::map<std::string, std::string> infoFields(const ScipReply& reply) {
  std::map<std::string, std::string> fields;
  for (const std::string& line : reply.lines) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    fields[line.substr(0, colon)] = line.substr(colon + 1);
  }
  return fields;
}

bool parseParams(const ScipReply& reply, SensorParams& out) {
  if (reply.status != "00") return false;
  const auto fields = infoFields(reply);
  SensorParams p;
  long values[7] = {};
  const char* names[7] = {"DMIN", "DMAX", "ARES", "AMIN", "AMAX", "AFRT", "SCAN"};
  for (int i = 0; i < 7; ++i) {
    const auto it = fields.find(names[i]);
    if (it == fields.end() || it->second.size() > 9 || !allDigits(it->second)) return false;
    values[i] = std::strtol(it->second.c_str(), nullptr, 10);
  }
  const auto model = fields.find("MODL");
  if (model != fields.end()) p.model = model->second;
  p.dmin = static_cast<std::uint32_t>(values[0]);
  p.dmax = static_cast<std::uint32_t>(values[1]);
  p.ares = static_cast<int>(values[2]);
  p.amin = static_cast<int>(values[3]);
  p.amax = static_cast<int>(values[4]);
  p.afrt = static_cast<int>(values[5]);
  p.scan_rpm = static_cast<int>(values[6]);
  if (p.ares <= 0 || p.dmin >= p.dmax || p.amin > p.afrt || p.afrt > p.amax ||
      p.amax >= p.ares * 2 || p.scan_rpm <= 0) {
    return false;
  }
  out = p;
  return true;
}

}  // namespace coop::laser
