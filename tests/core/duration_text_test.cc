// Progress lines' durations: whole seconds, so no remainder ever reads "60s" (fit-encoder once
// printed "~1m60s left").
#include "core/duration_text.h"

#include <gtest/gtest.h>

namespace lagea {
namespace {

TEST(DurationText, WholeSecondsMinutesAndHours) {
  EXPECT_EQ(duration_text(0), "0s");
  EXPECT_EQ(duration_text(59.99), "59s");
  EXPECT_EQ(duration_text(119.7), "1m59s");
  EXPECT_EQ(duration_text(120), "2m00s");
  EXPECT_EQ(duration_text(3599.9), "59m59s");
  EXPECT_EQ(duration_text(7500), "2h05m");
  EXPECT_EQ(duration_text(-3), "0s");
}

}  // namespace
}  // namespace lagea
