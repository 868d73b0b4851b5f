#pragma once
// One command-line convention for every coop program (Linux side; heap and
// exceptions allowed here, never in kinematics/ or firmware/include).
//
// The parser is CLI11 (Debian's libcli11-dev), compiled once inside coop::cli:
// this header does not include it, so a program's file compiles in a second
// instead of CLI11's ten. It gives typed options with whole-text conversion
// ("2.5" is not an integer, "1x" is not a number) and a generated --help.
// This layer adds what every program here promises:
//   --help, -h   the usage on stdout, exit 0
//   --version    "PROGRAM VERSION (git COMMIT)" on stdout, exit 0
//   misuse       ONE line on stderr naming the bad option or value, exit 2
//                (unknown option, missing value, bad number, an option twice)
//   file names   .file() refuses a value that looks like an option ("-x",
//                "--version"), so no file is ever created from a typo
//
// Usage (a whole program):
//
//   #include "coop/cli/cli.hpp"
//   int main(int argc, char** argv) {
//     coop::cli::App app("coop-thing", "Does the thing to FILE.");
//     std::string file;
//     double rate = 100.0;
//     double base[4] = {0, 0, 0, 0};
//     app.positional("FILE", file, "the input").required().file();
//     app.option("--rate", rate, "rounds per second (default 100)").range(0.1, 1e4);
//     app.numbers("--base", base, 4, "'X Y Z YAW' robot base [m, rad]");
//     if (const auto rc = app.parse(argc, argv)) return *rc;  // 0 after --help, 2 on misuse
//     if (app.given("--base") && rate > 500) return app.fail("--rate: at most 500 with --base");
//     ...
//   }
//
// Link coop::cli (CMake). The version and commit are generated at build time
// (firmware/targets/linux/cli/CMakeLists.txt), so a rebuild after a commit reports the new commit.

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace coop::cli {

/// The project version ("0.1.0").
const char* projectVersion();
/// The git commit the program was built from ("9d62bc7a1b2c", "+dirty" when
/// the tree had changes, "unknown" outside a git checkout).
const char* gitCommit();
/// "PROGRAM 0.1.0 (git 9d62bc7a1b2c)".
std::string versionLine(const std::string& program);

/// Exactly `count` finite numbers separated by spaces and/or commas
/// ("0.478 0 1.2", "0.478,0,1.2"); false on anything else (too few, too many,
/// trailing text, NaN, inf). out is written only on success.
bool parseNumbers(const std::string& text, double* out, std::size_t count);

/// A handle to one option, for its constraints (each returns *this).
class Option {
 public:
  explicit Option(CLI::Option* o) : o_(o) {}
  Option& required();
  /// A finite number in [lo, hi] (for every value of a list option).
  Option& range(double lo, double hi);
  /// One of these words.
  Option& choices(const std::vector<std::string>& words);
  /// A file name: not empty, not starting with '-'.
  Option& file();
  /// Any other check: returns an empty string when the value is good, else
  /// the reason ("expected HOST:PORT").
  Option& check(std::function<std::string(const std::string&)> reason);

 private:
  CLI::Option* o_;
};

class App {
 public:
  App(const std::string& program, const std::string& description);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // Options ("--name" or "-n,--name"); each may be given at most once, except
  // the list options, which collect every occurrence.
  Option option(const std::string& names, std::string& value, const std::string& help);
  Option option(const std::string& names, double& value, const std::string& help);
  Option option(const std::string& names, int& value, const std::string& help);
  Option option(const std::string& names, long& value, const std::string& help);
  Option option(const std::string& names, std::vector<int>& values, const std::string& help);
  Option option(const std::string& names, std::vector<double>& values, const std::string& help);
  Option option(const std::string& names, std::vector<std::string>& values,
                const std::string& help);
  /// A flag without a value.
  Option flag(const std::string& names, bool& value, const std::string& help);
  /// One argument of exactly `count` numbers (parseNumbers) into out[0..count).
  Option numbers(const std::string& names, double* out, std::size_t count,
                 const std::string& help);

  // Positional arguments, in the order they are declared.
  Option positional(const std::string& name, std::string& value, const std::string& help);
  Option positional(const std::string& name, std::vector<std::string>& values,
                    const std::string& help);
  Option positional(const std::string& name, std::vector<double>& values,
                    const std::string& help);

  /// Text after the options in --help (examples, where the details are).
  void footer(const std::string& text);

  /// Parses argv. Returns nothing when the program should go on; otherwise
  /// the exit status: 0 after --help or --version (printed on stdout), 2
  /// after one line on stderr ("coop-hub: --config: 1 required TEXT missing").
  std::optional<int> parse(int argc, const char* const* argv);
  std::optional<int> parse(int argc, char** argv) {
    return parse(argc, const_cast<const char* const*>(argv));
  }

  /// Whether the option was on the command line.
  bool given(const std::string& name) const;

  /// For checks after parsing (option combinations): prints
  /// "PROGRAM: MESSAGE (PROGRAM --help lists the options)" on stderr; returns 2.
  int fail(const std::string& message) const;

  const std::string& program() const { return program_; }
  std::string help() const;

 private:
  std::string program_;
  std::unique_ptr<CLI::App> app_;
};

}  // namespace coop::cli
