#pragma once
// Rate limit of the hub's replies to addresses it has not authenticated in
// this session (join replies). A join reply (an agreement, 344 bytes) answers
// a proposal (94 bytes) whose tag is valid but whose hub session is unknown:
// after a hub restart that is a genuine robot learning the new session, but
// it may also be a captured proposal replayed with a forged source address,
// which would make the hub send 3.7 times the forger's traffic to the forged
// address. So each source address gets at most `burst` replies at once and
// `rate_hz` per second after that (a token bucket); the rest are dropped and
// counted. A genuine robot, which proposes every cycle, gets its reply at
// once (the bucket is full) and, if that one is lost, within 1/rate_hz s.
//
// The table is bounded: an address's entry is reused only once its bucket has
// refilled (it has sent nothing for burst/rate_hz s), so forgetting an entry
// never grants more than it would have had; when every entry is in use, a new
// address gets no reply (counted as limited) until one frees up.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "coop/hub/endpoint.hpp"

namespace coop::hub {

class ReplyLimiter {
 public:
  /// burst >= 1 replies at once, then rate_hz per second, for each of at most
  /// `sources` addresses at a time.
  ReplyLimiter(double rate_hz, double burst, std::size_t sources);

  /// Whether a reply to `to` may be sent at now_ns (and takes its token).
  bool allow(const Endpoint& to, std::int64_t now_ns);

 private:
  struct Entry {
    Endpoint source;
    double tokens = 0;
    std::int64_t updated_ns = 0;
  };
  double tokensAt(const Entry& e, std::int64_t now_ns) const;

  double rate_hz_;
  double burst_;
  std::size_t capacity_;
  std::vector<Entry> entries_;
};

}  // namespace coop::hub
