// coop::cli: the parsing rules every program relies on (the programs
// themselves are run by cli_convention.sh).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coop/cli/cli.hpp"

namespace {

// Runs app.parse on {"prog", args...}.
std::optional<int> parse(coop::cli::App& app, std::vector<const char*> args) {
  args.insert(args.begin(), "prog");
  return app.parse(static_cast<int>(args.size()), args.data());
}

TEST(CliNumbers, ExactCountOfFiniteNumbers) {
  double v[3] = {9, 9, 9};
  EXPECT_TRUE(coop::cli::parseNumbers("0.478 0 1.2", v, 3));
  EXPECT_DOUBLE_EQ(v[0], 0.478);
  EXPECT_DOUBLE_EQ(v[2], 1.2);
  EXPECT_TRUE(coop::cli::parseNumbers("1,-2,3e-1", v, 3));
  EXPECT_DOUBLE_EQ(v[1], -2.0);
  EXPECT_DOUBLE_EQ(v[2], 0.3);
  for (const char* bad : {"1 2", "1 2 3 4", "1 2 3x", "1 nan 3", "1 inf 3", "", "1,,2,3", "1 2,"}) {
    double w[3] = {7, 7, 7};
    EXPECT_FALSE(coop::cli::parseNumbers(bad, w, 3)) << bad;
    EXPECT_EQ(w[0], 7.0) << bad << ": written on failure";
  }
}

TEST(CliApp, TypedOptionsAndRanges) {
  coop::cli::App app("prog", "test");
  double rate = 1;
  int id = 0;
  app.option("--rate", rate, "").range(0.5, 10);
  app.option("--id", id, "").range(1, 255);
  EXPECT_FALSE(parse(app, {"--rate", "2.5", "--id=7"}).has_value());
  EXPECT_DOUBLE_EQ(rate, 2.5);
  EXPECT_EQ(id, 7);
  EXPECT_TRUE(app.given("--rate"));
}

TEST(CliApp, MisuseExitsWithTwo) {
  const std::vector<std::vector<const char*>> bad = {
      {"--rate"},                 // missing value
      {"--rate", "nan"},          // not finite
      {"--rate", "3x"},           // trailing text
      {"--rate", "20"},           // outside the range
      {"--id", "2.5"},            // not an integer
      {"--rate", "1", "--rate", "2"},  // given twice
      {"--bogus"},                // unknown option
      {"extra"},                  // unexpected positional
  };
  for (const auto& args : bad) {
    coop::cli::App app("prog", "test");
    double rate = 1;
    int id = 0;
    app.option("--rate", rate, "").range(0.5, 10);
    app.option("--id", id, "");
    const auto rc = parse(app, args);
    ASSERT_TRUE(rc.has_value()) << args[0];
    EXPECT_EQ(*rc, 2) << args[0];
  }
}

TEST(CliApp, HelpAndVersionExitWithZero) {
  for (const char* arg : {"--help", "-h", "--version"}) {
    coop::cli::App app("prog", "test");
    const auto rc = parse(app, {arg});
    ASSERT_TRUE(rc.has_value());
    EXPECT_EQ(*rc, 0) << arg;
  }
  EXPECT_EQ(coop::cli::versionLine("prog").rfind("prog ", 0), 0u);
  EXPECT_NE(coop::cli::versionLine("prog").find("(git "), std::string::npos);
}

TEST(CliApp, FileNamesThatLookLikeOptionsAreRefused) {
  for (const std::vector<const char*>& args :
       {std::vector<const char*>{"--", "-x"}, std::vector<const char*>{"--", "--version"}}) {
    coop::cli::App app("prog", "test");
    std::string file;
    app.positional("FILE", file, "").required().file();
    const auto rc = parse(app, args);
    ASSERT_TRUE(rc.has_value());
    EXPECT_EQ(*rc, 2);
  }
  coop::cli::App app("prog", "test");
  std::string file;
  app.positional("FILE", file, "").required().file();
  EXPECT_FALSE(parse(app, {"key.txt"}).has_value());
  EXPECT_EQ(file, "key.txt");
}

TEST(CliApp, NumbersAndListsAndChoices) {
  coop::cli::App app("prog", "test");
  double base[4] = {0, 0, 0, 0};
  std::vector<int> robots;
  std::string planner = "coop";
  app.numbers("--base", base, 4, "");
  app.option("--robots", robots, "").range(2, 8);
  app.option("--planner", planner, "").choices({"coop", "hold"});
  EXPECT_FALSE(
      parse(app, {"--base", "1 2 3 -0.5", "--robots", "2", "--robots", "8", "--planner", "hold"})
          .has_value());
  EXPECT_DOUBLE_EQ(base[3], -0.5);
  EXPECT_EQ(robots, (std::vector<int>{2, 8}));
  EXPECT_EQ(planner, "hold");
  for (const std::vector<const char*>& args :
       {std::vector<const char*>{"--base", "1 2 3"}, std::vector<const char*>{"--robots", "9"},
        std::vector<const char*>{"--planner", "fast"}}) {
    coop::cli::App other("prog", "test");
    double b[4];
    std::vector<int> r;
    std::string p;
    other.numbers("--base", b, 4, "");
    other.option("--robots", r, "").range(2, 8);
    other.option("--planner", p, "").choices({"coop", "hold"});
    const auto rc = parse(other, args);
    ASSERT_TRUE(rc.has_value()) << args[0];
    EXPECT_EQ(*rc, 2) << args[0];
  }
}

}  // namespace
