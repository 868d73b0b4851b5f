// libFuzzer target: the SCIP 2.0 decoder must never crash, hang or read out of
// bounds on any byte stream, however it is split into reads, and whatever it
// delivers must be self-consistent.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "coop/laser/scip_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  coop::laser::ScipDecoder whole(128);
  coop::laser::ScipDecoder split(128);
  std::vector<coop::laser::ScipFrame> a, b;
  whole.feed(bytes, a);
  // The same bytes in uneven pieces must give the same frames.
  std::size_t at = 0, piece = 1;
  while (at < size) {
    const std::size_t n = piece < size - at ? piece : size - at;
    split.feed(bytes.substr(at, n), b);
    at += n;
    piece = piece * 3 % 17 + 1;
  }
  if (a.size() != b.size()) std::abort();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].kind != b[i].kind) std::abort();
    if (a[i].kind == coop::laser::ScipFrame::Kind::kScan) {
      const auto& s = a[i].scan;
      if (s.values != b[i].scan.values || s.end_step < s.start_step || s.cluster < 1) std::abort();
      for (const std::uint32_t v : s.values) {
        if (v >= (1u << 18)) std::abort();  // 3 characters hold 18 bits
      }
    } else {
      coop::laser::SensorParams p;
      (void)coop::laser::parseParams(a[i].reply, p);
    }
  }
  return 0;
}
