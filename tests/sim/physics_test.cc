#include "sim/physics.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/scenes.h"

namespace lagea::sim {
namespace {

TEST(PhysicsTest, LoadsInlineXmlAndSteps) {
  auto physics = Physics::from_xml(test::kTwoCameraScene);
  const int ball = physics.body_id("ball");
  const double z0 = physics.body_pos(ball)[2];
  physics.step(100);
  physics.forward();
  EXPECT_LT(physics.body_pos(ball)[2], z0);  // gravity pulls the free ball down
  EXPECT_NEAR(physics.data()->time, 100 * physics.model()->opt.timestep, 1e-12);
}

TEST(PhysicsTest, BrokenXmlIsAClearErrorWithMujocosMessage) {
  try {
    Physics::from_xml("<mujoco><worldbody><geom type='box' size='1'/></worldbody></mujo>");
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("cannot load in-memory XML"), std::string::npos) << msg;
    EXPECT_NE(msg.find("XML_ERROR_MISMATCHED_ELEMENT"), std::string::npos)
        << msg;  // MuJoCo's own words
  }
}

TEST(PhysicsTest, InvalidModelValueIsAClearError) {
  try {
    Physics::from_xml("<mujoco><worldbody><geom type='sphere' size='-1'/></worldbody></mujoco>");
    FAIL() << "expected lagea::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos) << e.what();
  }
}

TEST(PhysicsTest, MissingFileIsAClearError) {
  EXPECT_THROW(Physics::from_file("/nonexistent/scene.xml"), Error);
}

TEST(PhysicsTest, MissingNamesFailLoudly) {
  auto physics = Physics::from_xml(test::kTwoCameraScene);
  EXPECT_GE(physics.camera_id("front"), 0);
  EXPECT_GE(physics.site_id("ball_site"), 0);
  EXPECT_GE(physics.joint_id("ball_free"), 0);
  try {
    physics.camera_id("corner9");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "the scene has no camera named 'corner9'");
  }
  EXPECT_THROW(physics.body_id("nope"), Error);
  EXPECT_THROW(physics.site_id("nope"), Error);
  EXPECT_THROW(physics.joint_id("nope"), Error);
  EXPECT_THROW(physics.mocap_id("box"), Error);  // exists, but is not a mocap body
}

TEST(PhysicsTest, DivergenceIsReportedNotIgnored) {
  auto physics = Physics::from_xml(test::kTwoCameraScene);
  EXPECT_FALSE(physics.step(5));
  physics.data()->qvel[0] = 1e30;  // an impossible velocity makes MuJoCo flag bad qacc/qvel
  EXPECT_TRUE(physics.step(5));
  EXPECT_TRUE(physics.diverged());
  const double stopped = physics.data()->time;
  EXPECT_TRUE(physics.step(5));  // steps nothing until reset
  EXPECT_EQ(physics.data()->time, stopped);
  physics.reset();
  EXPECT_FALSE(physics.diverged());
  EXPECT_FALSE(physics.step(5));
}

TEST(PhysicsTest, CloneSharesModelAndCopiesState) {
  auto physics = Physics::from_xml(test::kTwoCameraScene);
  physics.step(10);
  auto copy = physics.clone();
  EXPECT_EQ(copy.model(), physics.model());
  EXPECT_EQ(copy.data()->time, physics.data()->time);
  copy.step(10);
  EXPECT_GT(copy.data()->time, physics.data()->time);
}

}  // namespace
}  // namespace lagea::sim
