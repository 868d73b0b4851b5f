#pragma once
// The pre-shared key file: 64 hexadecimal digits (32 bytes) and an optional
// newline, owned by the user that runs the program, mode 0600 or 0400.
// A missing, short, malformed or group/world-accessible file is refused.

#include <cstddef>

#include "coop/linux/sodium_authenticator.hpp"

namespace coop::linux_target {

enum class KeyFileError {
  kOk = 0,
  kMissing,      ///< cannot open or stat the file
  kPermissions,  ///< readable or writable by group or others
  kNotRegular,   ///< not a regular file
  kShort,        ///< fewer than 64 hex digits
  kMalformed,    ///< not hex, or more than 64 digits
};

/// A sentence describing the error, for the refusal message.
const char* describe(KeyFileError e);

/// Reads the key file at path into key (untouched on error).
KeyFileError loadKeyFile(const char* path, Key& key);

/// Writes a fresh random key to path (created with mode 0600; an existing file
/// is never overwritten: kPermissions is returned then).
KeyFileError writeNewKeyFile(const char* path);

}  // namespace coop::linux_target
