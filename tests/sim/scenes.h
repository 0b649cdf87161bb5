// Small inline MJCF models shared by the sim and render tests.
#pragma once

namespace lagea::test {

// A box on a plane, a named camera on each side, and a free-falling ball.
inline constexpr const char* kTwoCameraScene = R"(
<mujoco>
  <visual><global offwidth="64" offheight="64"/><quality shadowsize="0" offsamples="0"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.8 0.8 0.8 1"/>
    <body name="box" pos="0 0 0.2">
      <geom type="box" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    </body>
    <body name="ball" pos="0.3 0 0.5">
      <joint name="ball_free" type="free"/>
      <geom type="sphere" size="0.05" rgba="0.1 0.1 0.9 1"/>
      <site name="ball_site"/>
    </body>
    <camera name="front" pos="0 -1 0.5" xyaxes="1 0 0 0 0.45 0.9"/>
    <camera name="top" pos="0 0 2" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
)";

}  // namespace lagea::test
