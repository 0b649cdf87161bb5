#include "core/nearest.h"

#include <gtest/gtest.h>

namespace lagea {
namespace {

TEST(NearestName, TyposFindTheirNameAndStrangersNone) {
  std::vector<std::string> commands = {"render", "train", "eval", "plot", "reflect", "sweep"};
  EXPECT_EQ(nearest_name("trian", commands), "train");  // a swap is one edit
  EXPECT_EQ(nearest_name("evl", commands), "eval");
  EXPECT_EQ(nearest_name("sweeep", commands), "sweep");
  EXPECT_EQ(nearest_name("xyzzy", commands), "");
  EXPECT_EQ(nearest_name("rollout", commands), "");
  EXPECT_EQ(nearest_name("sac.gama", {"sac.gamma", "sac.tau", "shaping.reward.gamma"}),
            "sac.gamma");
  EXPECT_EQ(did_you_mean("rech", {"reach", "push"}), " (did you mean 'reach'?)");
  EXPECT_EQ(did_you_mean("zzzz", {"reach", "push"}), "");
}

}  // namespace
}  // namespace lagea
