#pragma once
// SCIP 2.0 character encoding: every value is written as N characters of 6 bits
// each, big-endian, each character = bits + 0x30 (so '0'..'o'). Every response
// line ends in a checksum character: (sum of the line's bytes & 0x3F) + 0x30.
// Shared by the decoder and the emulator; depends on the standard library only
// so that the fuzz target can be built with another compiler.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace coop::laser::scip {

/// Checksum character of a line's payload (without the checksum itself).
char checksum(std::string_view payload);

/// True when the line's last character is the checksum of the bytes before it.
/// Lines shorter than 2 characters are never valid.
bool lineChecksumOk(std::string_view line_with_checksum);

/// Decodes n_chars (1..4) characters. Returns false (out untouched) when a
/// character lies outside the encoding's range '0'..'o'.
bool decode(std::string_view chars, std::uint32_t& out);

/// Encodes value in n_chars characters (value is truncated to 6 * n_chars bits).
std::string encode(std::uint32_t value, std::size_t n_chars);

/// Appends payload + checksum + '\n' to out.
void appendLine(std::string& out, std::string_view payload);

/// Appends a data block: payload split into lines of at most 64 characters,
/// each followed by its checksum and '\n' (the frame's empty line is not added).
void appendDataBlock(std::string& out, std::string_view payload);

/// Characters per data line before the checksum.
inline constexpr std::size_t kDataLineChars = 64;

}  // namespace coop::laser::scip
