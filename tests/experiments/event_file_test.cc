// TFRecord framing, the column-to-tag rules and event files written, read back and trimmed as a
// resumed run trims them (the independent reader is tests/cli/read_events.py).
#include "experiments/event_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "experiments/run_dir.h"
#include "experiments/scalar_tags.h"
#include "experiments/tfrecord.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(TfRecord, Crc32cOfTheStandardCheckString) {
  EXPECT_EQ(crc32c("123456789"), 0xE3069283u);  // the CRC-32C catalogue's check value
  EXPECT_EQ(crc32c(""), 0u);
}

TEST(TfRecord, RecordsReadBackAndATornTailIsDropped) {
  fs::path dir = fresh_dir("tfrecord_test");
  std::string bytes = tfrecord("first") + tfrecord(std::string(300, 'x'));
  write_file_atomic(dir / "r", bytes + tfrecord("torn").substr(0, 14));
  auto records = read_tfrecords(dir / "r");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0], "first");
  EXPECT_EQ(records[1], std::string(300, 'x'));
  bytes[13] ^= 1;  // a flipped bit in the first record's data
  write_file_atomic(dir / "r", bytes);
  EXPECT_THROW(read_tfrecords(dir / "r"), Error);
}

TEST(ScalarTags, ColumnsGoToTheirNamespacesAndNewOnesAreNotDropped) {
  using enum CsvLogKind;
  EXPECT_EQ(scalar_tag(metrics, "step"), "");
  EXPECT_EQ(scalar_tag(metrics, "return"), "charts/episodic_return");
  EXPECT_EQ(scalar_tag(metrics, "success_any"), "charts/success_any");
  EXPECT_EQ(scalar_tag(metrics, "sps"), "charts/SPS");
  EXPECT_EQ(scalar_tag(metrics, "critic_loss"), "losses/qf_loss");
  EXPECT_EQ(scalar_tag(metrics, "alpha"), "losses/alpha");
  EXPECT_EQ(scalar_tag(metrics, "r_goal"), "shaping/r_goal");
  EXPECT_EQ(scalar_tag(metrics, "rho"), "shaping/rho");
  EXPECT_EQ(scalar_tag(metrics, "loss_bce"), "alignment/bce");
  EXPECT_EQ(scalar_tag(metrics, "fb_delivered"), "feedback/delivered");
  EXPECT_EQ(scalar_tag(eval, "success"), "eval/success");
  // columns a later change adds: timing columns by their names, anything else by the method's
  EXPECT_EQ(scalar_tag(metrics, "time/env_ms"), "time/env_ms");
  EXPECT_EQ(scalar_tag(metrics, "time_render"), "time/render");
  EXPECT_EQ(scalar_tag(metrics, "update_ms"), "time/update_ms");
  EXPECT_EQ(scalar_tag(metrics, "some_new_statistic"), "shaping/some_new_statistic");
}

TEST(EventFile, NamesSortInSessionOrderAndTrimKeepsWhatItIsTold) {
  fs::path dir = fresh_dir("event_file_test");
  std::vector<std::string> tags = {"", "charts/a", "eval/b"};
  {
    EventFile first(dir);
    first.text(0, "config", "    x = 1");
    first.scalars(100, tags, std::vector<double>{100, 1.5, NAN});
    first.scalars(200, tags, std::vector<double>{200, 2.5, 7});
  }
  EventFile second(dir);  // the same second: the next one
  auto files = event_files(dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1], second.path());
  EXPECT_EQ(read_tfrecords(files[0]).size(), 4u);  // version, text, two rows
  trim_event_files(
      dir, [](std::string_view tag, int64_t step) { return tag != "eval/b" && step <= 100; });
  EXPECT_EQ(read_tfrecords(files[0]).size(), 3u);  // version, text and the row of step 100
  EXPECT_EQ(read_tfrecords(files[1]).size(), 1u);
}

}  // namespace
}  // namespace lagea::experiments
