#include "coop/linux/key_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace coop {
namespace {

using linux_target::KeyFileError;

class KeyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/coop_key_test_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    path_ = dir_ + "/key";
  }
  void TearDown() override {
    ::unlink(path_.c_str());
    ::rmdir(dir_.c_str());
  }
  void write(const std::string& text, mode_t mode) {
    ::unlink(path_.c_str());
    std::ofstream(path_) << text;
    ASSERT_EQ(::chmod(path_.c_str(), mode), 0);
  }
  std::string dir_, path_;
};

const std::string kHex64 = "00112233445566778899aabbccddeeff00112233445566778899AABBCCDDEEFF";

TEST_F(KeyFileTest, LoadsSixtyFourHexDigitsWithMode0600) {
  write(kHex64 + "\n", 0600);
  linux_target::Key k{};
  ASSERT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kOk);
  EXPECT_EQ(k[0], 0x00);
  EXPECT_EQ(k[1], 0x11);
  EXPECT_EQ(k[31], 0xFF);
}

TEST_F(KeyFileTest, RefusesAMissingFile) {
  linux_target::Key k{};
  EXPECT_EQ(linux_target::loadKeyFile((dir_ + "/nope").c_str(), k), KeyFileError::kMissing);
}

TEST_F(KeyFileTest, RefusesGroupOrWorldReadableFiles) {
  linux_target::Key k{};
  for (mode_t mode : {0640u, 0604u, 0660u, 0644u, 0610u}) {
    write(kHex64, mode);
    EXPECT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kPermissions) << mode;
  }
  write(kHex64, 0400);
  EXPECT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kOk);
}

TEST_F(KeyFileTest, RefusesShortAndMalformedKeys) {
  linux_target::Key k{};
  k.fill(0x5A);
  write(kHex64.substr(0, 62), 0600);
  EXPECT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kShort);
  write("", 0600);
  EXPECT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kShort);
  write(kHex64 + "00", 0600);
  EXPECT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kMalformed);
  write("zz" + kHex64.substr(2), 0600);
  EXPECT_EQ(linux_target::loadKeyFile(path_.c_str(), k), KeyFileError::kMalformed);
  EXPECT_EQ(k[0], 0x5A) << "key written on error";
}

TEST_F(KeyFileTest, KeygenWritesALoadableFreshKeyAndNeverOverwrites) {
  ASSERT_EQ(linux_target::writeNewKeyFile(path_.c_str()), KeyFileError::kOk);
  struct stat st {};
  ASSERT_EQ(::stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  linux_target::Key a{};
  ASSERT_EQ(linux_target::loadKeyFile(path_.c_str(), a), KeyFileError::kOk);
  EXPECT_NE(linux_target::writeNewKeyFile(path_.c_str()), KeyFileError::kOk);
  linux_target::Key b{};
  ASSERT_EQ(linux_target::loadKeyFile(path_.c_str(), b), KeyFileError::kOk);
  EXPECT_EQ(a, b);
  ::unlink(path_.c_str());
  ASSERT_EQ(linux_target::writeNewKeyFile(path_.c_str()), KeyFileError::kOk);
  ASSERT_EQ(linux_target::loadKeyFile(path_.c_str(), b), KeyFileError::kOk);
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace coop
