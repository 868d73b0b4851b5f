#include "coop/cli/cli.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace coop::cli {

std::string versionLine(const std::string& program) {
  return program + " " + projectVersion() + " (git " + gitCommit() + ")";
}

bool parseNumbers(const std::string& text, double* out, std::size_t count) {
  std::vector<double> v(count);
  const char* p = text.c_str();
  for (std::size_t i = 0; i < count; ++i) {
    // Between two numbers: spaces, at most one comma, spaces.
    while (*p == ' ') ++p;
    if (i > 0 && *p == ',') ++p;
    while (*p == ' ') ++p;
    if (*p == '\0' || *p == ',') return false;
    char* end = nullptr;
    v[i] = std::strtod(p, &end);
    if (end == p || !std::isfinite(v[i])) return false;
    p = end;
    if (i + 1 < count && *p != ' ' && *p != ',') return false;
  }
  while (*p == ' ') ++p;
  if (*p != '\0') return false;
  for (std::size_t i = 0; i < count; ++i) out[i] = v[i];
  return true;
}

namespace {

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

Option& Option::required() {
  o_->required();
  return *this;
}

Option& Option::range(double lo, double hi) {
  o_->check(CLI::Validator(
      [lo, hi](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !std::isfinite(v))
          return "'" + value + "' is not a finite number";
        if (v < lo || v > hi) return value + " is outside [" + show(lo) + ", " + show(hi) + "]";
        return {};
      },
      "in [" + show(lo) + ", " + show(hi) + "]"));
  return *this;
}

Option& Option::choices(const std::vector<std::string>& words) {
  o_->check(CLI::IsMember(words));
  return *this;
}

Option& Option::file() {
  o_->check(CLI::Validator(
      [](std::string& value) -> std::string {
        if (value.empty()) return "an empty file name";
        if (value[0] == '-') return "'" + value + "' looks like an option, not a file name";
        return {};
      },
      ""));
  return *this;
}

Option& Option::check(std::function<std::string(const std::string&)> reason) {
  o_->check(CLI::Validator([reason](std::string& value) { return reason(value); }, ""));
  return *this;
}

App::App(const std::string& program, const std::string& description)
    : program_(program), app_(std::make_unique<CLI::App>(description, program)) {
  app_->set_help_flag("-h,--help", "print this help and exit");
  app_->set_version_flag("--version", versionLine(program),
                         "print the version and git commit, and exit");
  // A second --period-ms is a mistake, not "the last one wins".
  app_->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  app_->allow_extras(false);
}

App::~App() = default;

Option App::option(const std::string& names, std::string& value, const std::string& help) {
  return Option(app_->add_option(names, value, help));
}
Option App::option(const std::string& names, double& value, const std::string& help) {
  // Whole-text conversion, and never NaN or inf (CLI11 converts "nan").
  return Option(app_->add_option(names, value, help)->check(CLI::Validator(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double d = std::strtod(v.c_str(), &end);
        return v.empty() || *end != '\0' || !std::isfinite(d) ? "'" + v + "' is not a finite number"
                                                              : std::string();
      },
      "")));
}
Option App::option(const std::string& names, int& value, const std::string& help) {
  return Option(app_->add_option(names, value, help));
}
Option App::option(const std::string& names, long& value, const std::string& help) {
  return Option(app_->add_option(names, value, help));
}
Option App::option(const std::string& names, std::vector<int>& values, const std::string& help) {
  return Option(app_->add_option(names, values, help)->multi_option_policy(
      CLI::MultiOptionPolicy::TakeAll));
}
Option App::option(const std::string& names, std::vector<double>& values,
                   const std::string& help) {
  return Option(app_->add_option(names, values, help)->multi_option_policy(
      CLI::MultiOptionPolicy::TakeAll));
}
Option App::option(const std::string& names, std::vector<std::string>& values,
                   const std::string& help) {
  return Option(app_->add_option(names, values, help)->multi_option_policy(
      CLI::MultiOptionPolicy::TakeAll));
}
Option App::flag(const std::string& names, bool& value, const std::string& help) {
  return Option(app_->add_flag(names, value, help));
}
Option App::numbers(const std::string& names, double* out, std::size_t count,
                    const std::string& help) {
  // The name the messages use: the last of "-b,--base".
  const std::string shown = names.substr(names.rfind(',') == std::string::npos ? 0 : names.rfind(',') + 1);
  CLI::Option* o = app_->add_option_function<std::string>(
      names,
      [out, count, shown](const std::string& text) {
        if (!parseNumbers(text, out, count))
          throw CLI::ValidationError(shown, "expected " + std::to_string(count) +
                                                " finite numbers, got '" + text + "'");
      },
      help);
  o->type_name("'" + std::to_string(count) + " NUMBERS'");
  return Option(o);
}

Option App::positional(const std::string& name, std::string& value, const std::string& help) {
  return Option(app_->add_option(name, value, help));
}
Option App::positional(const std::string& name, std::vector<std::string>& values,
                       const std::string& help) {
  return Option(app_->add_option(name, values, help)->multi_option_policy(
      CLI::MultiOptionPolicy::TakeAll));
}
Option App::positional(const std::string& name, std::vector<double>& values,
                       const std::string& help) {
  return Option(app_->add_option(name, values, help)->multi_option_policy(
      CLI::MultiOptionPolicy::TakeAll));
}

void App::footer(const std::string& text) { app_->footer(text); }

std::string App::help() const { return app_->help(); }

std::optional<int> App::parse(int argc, const char* const* argv) {
  try {
    app_->parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_->help() << std::flush;
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_->help() << std::flush;
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << std::endl;
    return 0;
  } catch (const CLI::RequiredError& e) {
    // CLI11 checks required options before unexpected arguments; the
    // unexpected one is the more useful message ("--confg" for "--config").
    for (const std::string& extra : app_->remaining(false))
      if (extra != "--") return fail("The following argument was not expected: " + extra);
    return fail(e.what());
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }
  return std::nullopt;
}

bool App::given(const std::string& name) const { return app_->count(name) > 0; }

int App::fail(const std::string& message) const {
  // One line: CLI11's message for several unexpected arguments spans lines.
  std::string line = message;
  for (char& c : line)
    if (c == '\n') c = ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::fprintf(stderr, "%s: %s (%s --help lists the options)\n", program_.c_str(), line.c_str(),
               program_.c_str());
  return 2;
}

}  // namespace coop::cli
