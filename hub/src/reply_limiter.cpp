#include "coop/hub/reply_limiter.hpp"

#include <algorithm>

#include "coop/hub/hub_error.hpp"

namespace coop::hub {

ReplyLimiter::ReplyLimiter(double rate_hz, double burst, std::size_t sources)
    : rate_hz_(rate_hz), burst_(burst), capacity_(sources) {
  if (!(rate_hz > 0) || !(burst >= 1) || sources == 0)
    throw HubError("reply limiter: rate > 0, burst >= 1 and at least one source");
  entries_.reserve(sources);
}

double ReplyLimiter::tokensAt(const Entry& e, std::int64_t now_ns) const {
  const double elapsed_s = static_cast<double>(std::max<std::int64_t>(0, now_ns - e.updated_ns)) * 1e-9;
  return std::min(burst_, e.tokens + elapsed_s * rate_hz_);
}

bool ReplyLimiter::allow(const Endpoint& to, std::int64_t now_ns) {
  Entry* entry = nullptr;
  for (Entry& e : entries_)
    if (e.source == to) entry = &e;
  if (entry == nullptr) {
    if (entries_.size() < capacity_) {
      entries_.push_back(Entry{to, burst_, now_ns});
      entry = &entries_.back();
    } else {
      // Reuse an entry whose bucket is full again: that address is owed
      // nothing, so forgetting it grants nothing.
      for (Entry& e : entries_)
        if (tokensAt(e, now_ns) >= burst_) {
          e = Entry{to, burst_, now_ns};
          entry = &e;
          break;
        }
      if (entry == nullptr) return false;
    }
  }
  entry->tokens = tokensAt(*entry, now_ns);
  entry->updated_ns = now_ns;
  if (entry->tokens < 1.0) return false;
  entry->tokens -= 1.0;
  return true;
}

}  // namespace coop::hub
