// coop-keygen: writes a new random pre-shared key file (64 hex digits, mode 0600).
// Usage: coop-keygen FILE   (an existing FILE is never overwritten)
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "coop/cli/cli.hpp"
#include "coop/linux/key_file.hpp"

int main(int argc, char** argv) {
  coop::cli::App app("coop-keygen",
                      "Writes a new 32-byte key as 64 hex digits to FILE, mode 0600 (an\n"
                      "existing FILE is never overwritten). Copy it to every robot and the\n"
                      "hub (same mode, owned by the user that runs them).");
  std::string path;
  app.positional("FILE", path, "the key file to create").required().file();
  if (const auto rc = app.parse(argc, argv)) return *rc;
  const coop::linux_target::KeyFileError e = coop::linux_target::writeNewKeyFile(path.c_str());
  if (e != coop::linux_target::KeyFileError::kOk) {
    std::fprintf(stderr, "coop-keygen: cannot create %s (it may already exist): %s\n", path.c_str(),
                 std::strerror(errno));
    return 1;
  }
  std::printf("wrote %s\n", path.c_str());
  return 0;
}
