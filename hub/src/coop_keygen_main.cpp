// coop-keygen: writes a new random pre-shared key file (64 hex digits, mode 0600).
// Usage: coop-keygen FILE   (an existing FILE is never overwritten)
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "coop/linux/key_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2 || std::strcmp(argv[1], "--help") == 0) {
    std::fputs(
        "usage: coop-keygen FILE\n  writes a new 32-byte key as 64 hex digits, mode 0600;\n"
        "  copy it to every robot and the hub (same mode, owned by the user that runs them)\n",
        argc == 2 ? stdout : stderr);
    return argc == 2 ? 0 : 2;
  }
  const coop::linux_target::KeyFileError e = coop::linux_target::writeNewKeyFile(argv[1]);
  if (e != coop::linux_target::KeyFileError::kOk) {
    std::fprintf(stderr, "coop-keygen: cannot create %s (it may already exist): %s\n", argv[1],
                 std::strerror(errno));
    return 1;
  }
  std::printf("wrote %s\n", argv[1]);
  return 0;
}
