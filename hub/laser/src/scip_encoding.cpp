#include "coop/laser/scip_encoding.hpp"

namespace coop::laser::scip {

char checksum(std::string_view payload) {
  unsigned sum = 0;
  for (const char c : payload) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3Fu) + 0x30u);
}

bool lineChecksumOk(std::string_view line) {
  if (line.size() < 2) return false;
  return checksum(line.substr(0, line.size() - 1)) == line.back();
}

bool decode(std::string_view chars, std::uint32_t& out) {
  if (chars.empty() || chars.size() > 4) return false;
  std::uint32_t v = 0;
  for (const char c : chars) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x30u || u > 0x6Fu) return false;
    v = (v << 6) | (u - 0x30u);
  }
  out = v;
  return true;
}

std::string encode(std::uint32_t value, std::size_t n_chars) {
  std::string s(n_chars, '0');
  for (std::size_t i = 0; i < n_chars; ++i) {
    const std::size_t shift = 6 * (n_chars - 1 - i);
    s[i] = static_cast<char>(((value >> shift) & 0x3Fu) + 0x30u);
  }
  return s;
}

void appendLine(std::string& out, std::string_view payload) {
  out.append(payload);
  out.push_back(checksum(payload));
  out.push_back('\n');
}

void appendDataBlock(std::string& out, std::string_view payload) {
  for (std::size_t at = 0; at < payload.size(); at += kDataLineChars) {
    appendLine(out, payload.substr(at, kDataLineChars));
  }
}

}  // namespace coop::laser::scip
