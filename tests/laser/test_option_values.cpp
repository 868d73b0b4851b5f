// The laser tools' option values: whole, finite, in range, with the expected
// count; anything else throws OptionError naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "option_values.hpp"

namespace coop::laser {
namespace {

std::string errorOf(void (*call)()) {
  try {
    call();
  } catch (const OptionError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionValues, NumbersAreReadWhole) {
  EXPECT_DOUBLE_EQ(parseNumber("0.25", "--noise", 0.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(parseNumber("1e-3", "--noise", 0.0, 1.0), 1e-3);
  EXPECT_THROW(parseNumber("0.25m", "--noise", 0.0, 1.0), OptionError);
  EXPECT_THROW(parseNumber("", "--noise", 0.0, 1.0), OptionError);
  EXPECT_THROW(parseNumber("nan", "--noise", 0.0, 1.0), OptionError);
  EXPECT_THROW(parseNumber("inf", "--duration", 0.0, 1e9), OptionError);
  EXPECT_THROW(parseNumber("1e999", "--duration", 0.0, 1e9), OptionError);
  EXPECT_THROW(parseNumber("-0.1", "--noise", 0.0, 1.0), OptionError);
  EXPECT_THROW(parseNumber("1.5", "--noise", 0.0, 1.0), OptionError);
}

TEST(OptionValues, IntegersAreWholeAndInRange) {
  EXPECT_EQ(parseInteger("20", "--background", 0, 1000000), 20);
  EXPECT_EQ(parseInteger("0", "--background", 0, 1000000), 0);
  EXPECT_THROW(parseInteger("2.5", "--background", 0, 1000000), OptionError);
  EXPECT_THROW(parseInteger("-1", "--background", 0, 1000000), OptionError);
  EXPECT_THROW(parseInteger("99999999999999999999", "--background", 0, 1000000), OptionError);
  EXPECT_THROW(parseInteger("65536", "--listen port", 0, 65535), OptionError);
  EXPECT_THROW(parseInteger("", "--listen port", 0, 65535), OptionError);
}

TEST(OptionValues, ListsHaveExactlyTheirCount) {
  const Vec3d v = parseVector("0.478,0,1.2", "--mount-origin");
  EXPECT_DOUBLE_EQ(v.x(), 0.478);
  EXPECT_DOUBLE_EQ(v.y(), 0.0);
  EXPECT_DOUBLE_EQ(v.z(), 1.2);
  EXPECT_EQ(parseNumberList("-1,-1,0,1,1,2", "--roi", 6).size(), 6u);
  EXPECT_THROW(parseVector("1,2,3x", "--mount-origin"), OptionError);  // trailing garbage
  EXPECT_THROW(parseVector("1,2", "--mount-origin"), OptionError);
  EXPECT_THROW(parseVector("1,2,3,4", "--mount-origin"), OptionError);
  EXPECT_THROW(parseVector("1,,3", "--mount-origin"), OptionError);
  EXPECT_THROW(parseVector("1,2,", "--mount-origin"), OptionError);
  EXPECT_THROW(parseVector("1,nan,3", "--mount-origin"), OptionError);
  EXPECT_THROW(parseVector("1 2 3", "--mount-origin"), OptionError);
}

TEST(OptionValues, TheMessageNamesTheOptionAndTheValue) {
  const std::string message = errorOf([] { parseVector("1,2,3x", "--mount-origin"); });
  EXPECT_NE(message.find("--mount-origin"), std::string::npos) << message;
  EXPECT_NE(message.find("'1,2,3x'"), std::string::npos) << message;
  EXPECT_NE(message.find("3 finite numbers"), std::string::npos) << message;
}

}  // namespace
}  // namespace coop::laser
