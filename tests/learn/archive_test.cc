#include "learn/archive.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace lagea::learn {
namespace {

namespace fs = std::filesystem;

class ArchiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lagea_archive_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "ckpt.bin").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write_sample() {
    ArchiveWriter w(path_);
    w.put("text", std::string_view("hello"));
    w.put_value("number", int64_t{42});
    w.put("big", std::string(100000, 'x'));
    w.commit();
  }
  std::string read_raw() {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write_raw(const std::string& bytes) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << bytes;
  }
  void expect_refused(const std::string& needle) {
    try {
      ArchiveReader r(path_);
      FAIL() << "accepted a damaged checkpoint";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(ArchiveTest, RoundTripsRecords) {
  write_sample();
  ArchiveReader r(path_);
  EXPECT_EQ(r.get("text"), "hello");
  EXPECT_EQ(r.get_value<int64_t>("number"), 42);
  EXPECT_EQ(r.get("big"), std::string(100000, 'x'));
  EXPECT_FALSE(r.has("missing"));
  EXPECT_THROW(r.get("missing"), Error);
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
}

TEST_F(ArchiveTest, UncommittedWriterLeavesNoCheckpoint) {
  {
    ArchiveWriter w(path_);
    w.put("text", std::string_view("partial"));
    EXPECT_TRUE(fs::exists(path_ + ".tmp"));
    EXPECT_FALSE(fs::exists(path_));
  }
  EXPECT_FALSE(fs::exists(path_));
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
}

TEST_F(ArchiveTest, RefusesTruncatedFile) {
  write_sample();
  std::string bytes = read_raw();
  write_raw(bytes.substr(0, bytes.size() - 10));
  expect_refused("truncated");
}

TEST_F(ArchiveTest, RefusesCorruptedByte) {
  write_sample();
  std::string bytes = read_raw();
  bytes[bytes.size() / 2] ^= 0x01;
  write_raw(bytes);
  expect_refused("corrupt");
}

TEST_F(ArchiveTest, RefusesForeignFile) {
  write_raw("this is not a checkpoint at all, just some text of some length");
  expect_refused("not a lagea checkpoint");
}

}  // namespace
}  // namespace lagea::learn
