#include "coop/linux/key_file.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>

namespace coop::linux_target {

const char* describe(KeyFileError e) {
  switch (e) {
    case KeyFileError::kOk:
      return "ok";
    case KeyFileError::kMissing:
      return "the key file does not exist or cannot be read";
    case KeyFileError::kPermissions:
      return "the key file is accessible by group or others (run: chmod 600 FILE)";
    case KeyFileError::kNotRegular:
      return "the key file is not a regular file";
    case KeyFileError::kShort:
      return "the key file holds fewer than 64 hex digits (32 bytes); make one with coop-keygen";
    case KeyFileError::kMalformed:
      return "the key file must hold exactly 64 hex digits and an optional newline";
  }
  return "unknown key file error";
}

KeyFileError loadKeyFile(const char* path, Key& key) {
  if (sodium_init() < 0) return KeyFileError::kMissing;
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return KeyFileError::kMissing;
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    return KeyFileError::kMissing;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return KeyFileError::kNotRegular;
  }
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    ::close(fd);
    return KeyFileError::kPermissions;
  }
  char text[2 * kKeyBytes + 3] = {};
  std::size_t n = 0;
  while (n < sizeof text) {
    const ssize_t got = ::read(fd, text + n, sizeof text - n);
    if (got <= 0) break;
    n += static_cast<std::size_t>(got);
  }
  ::close(fd);
  // Strip one trailing newline (LF or CRLF).
  if (n > 0 && text[n - 1] == '\n') --n;
  if (n > 0 && text[n - 1] == '\r') --n;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    const bool hex = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
    if (!hex) return KeyFileError::kMalformed;
  }
  if (n < 2 * kKeyBytes) return KeyFileError::kShort;
  if (n > 2 * kKeyBytes) return KeyFileError::kMalformed;
  Key out{};
  std::size_t bin_len = 0;
  if (sodium_hex2bin(out.data(), out.size(), text, n, nullptr, &bin_len, nullptr) != 0 ||
      bin_len != kKeyBytes)
    return KeyFileError::kMalformed;
  key = out;
  sodium_memzero(out.data(), out.size());
  sodium_memzero(text, sizeof text);
  return KeyFileError::kOk;
}

KeyFileError writeNewKeyFile(const char* path) {
  if (sodium_init() < 0) return KeyFileError::kMissing;
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
  if (fd < 0) return KeyFileError::kPermissions;
  Key key{};
  crypto_auth_keygen(key.data());
  char text[2 * kKeyBytes + 2] = {};
  sodium_bin2hex(text, sizeof text, key.data(), key.size());
  text[2 * kKeyBytes] = '\n';
  const std::size_t len = 2 * kKeyBytes + 1;
  const bool ok = ::write(fd, text, len) == static_cast<ssize_t>(len) && ::fsync(fd) == 0;
  ::close(fd);
  sodium_memzero(key.data(), key.size());
  sodium_memzero(text, sizeof text);
  if (!ok) {
    ::unlink(path);
    return KeyFileError::kMissing;
  }
  return KeyFileError::kOk;
}

}  // namespace coop::linux_target
