<!--
  MuSHR-like car (https://mushr.io), hand-written MJCF for MuJoCo 2.2.2. No meshes.

  Facts matched: 5.8 kg total, wheelbase 0.2965 m, track 0.23 m, wheel radius 0.05 m, chassis box
  0.44 x 0.27 x 0.1 m. State: freejoint root (7 + 6), steering rack hinge, left/right knuckle hinges
  tied to the rack by polynomial joint equalities (approximate Ackermann: the inner wheel turns more,
  k = track / (2 wheelbase) = 0.388), 4 wheel hinges: nq = 14, nv = 13.

  Controls (in this order):
    0 steering  position servo on the rack, rad, ctrlrange -0.38 0.38
    1 throttle  velocity servo on the fixed tendon "drive" = sum over the 4 wheels of
                (wheel_radius / 4) * wheel angle, so the tendon velocity is the mean wheel rim
                speed: a command c gives about c m/s on flat ground. ctrlrange -1 1 (m/s).

  Throttle servo: kv = 100 N/(m/s) on the tendon (the total drive force at the rims), force
  limited to +-40 N: 0 -> 0.9 m/s in 0.2 s on flat ground, climbs a 0.39 slope at about 0.7 m/s.
  At zero throttle it brakes (force -kv v) but does not hold the car on a slope.

  Wheels are spheres (radius 0.05, friction 1) with a softer contact than MuJoCo's default
  (solref 0.04 1, and solmix 1000 so the wheel's solref wins when mixed with the ground's): the
  few mm of give stand in for a suspension, keeping all 4 wheels loaded on uneven ground (with the
  default 0.02 one wheel of the rigid car lifts on a twisted surface and, the drive tendon being
  an open differential, spins freely). Ground geoms with priority > 0 (the friction scene's
  patches) use their own contact parameters, so they repeat solref 0.04 1.

  The root body "robot" (origin at the wheel axles' height) starts at rest on z = 0 ground: its
  qpos0 z (0.04937) is the measured rest height, so a zero-control simulation barely moves it.
  Robot geoms have contype 1, conaffinity 0: they collide with world geoms (default contype =
  conaffinity = 1) but never with each other.

  Used by the scenes in examples/scenarios/mujoco (they include this file; MuJoCo 2.2.2 resolves
  include paths relative to the directory of the main model file, so this file includes nothing).
-->
<mujoco model="mushr">
  <compiler angle="radian"/>
  <option timestep="0.01"/>

  <worldbody>
    <body name="robot" pos="0 0 0.04937">
      <freejoint name="root"/>
      <!-- chassis: 0.44 x 0.27 x 0.1 m, bottom 0.04 m above the ground; it covers the wheels in plan -->
      <geom name="chassis" type="box" size="0.22 0.135 0.05" pos="0 0 0.04" mass="4.779"
            contype="1" conaffinity="0" rgba="0.2 0.2 0.25 1"/>

      <!-- rear wheels -->
      <body name="wheel_rl_body" pos="-0.14825 0.115 0">
        <joint name="wheel_rl" type="hinge" axis="0 1 0" damping="0.0001" armature="0.0005"/>
        <geom name="wheel_rl" type="sphere" size="0.05" mass="0.25" friction="1 0.005 0.0001" solref="0.04 1" solmix="1000"
              contype="1" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="wheel_rr_body" pos="-0.14825 -0.115 0">
        <joint name="wheel_rr" type="hinge" axis="0 1 0" damping="0.0001" armature="0.0005"/>
        <geom name="wheel_rr" type="sphere" size="0.05" mass="0.25" friction="1 0.005 0.0001" solref="0.04 1" solmix="1000"
              contype="1" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
      </body>

      <!-- steering rack: a near-massless hinge whose angle is the nominal (bicycle) steering angle -->
      <body name="steer_rack_body" pos="0.14825 0 0">
        <inertial pos="0 0 0" mass="0.001" diaginertia="1e-6 1e-6 1e-6"/>
        <joint name="steer_rack" type="hinge" axis="0 0 1" limited="true" range="-0.38 0.38"
               damping="0.35" armature="0.005"/>
      </body>

      <!-- front knuckles (steered) with their wheels -->
      <body name="knuckle_fl" pos="0.14825 0.115 0">
        <inertial pos="0 0 0" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
        <joint name="steer_left" type="hinge" axis="0 0 1" damping="0.01" armature="0.001"/>
        <body name="wheel_fl_body">
          <joint name="wheel_fl" type="hinge" axis="0 1 0" damping="0.0001" armature="0.0005"/>
          <geom name="wheel_fl" type="sphere" size="0.05" mass="0.25" friction="1 0.005 0.0001" solref="0.04 1" solmix="1000"
                contype="1" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
      <body name="knuckle_fr" pos="0.14825 -0.115 0">
        <inertial pos="0 0 0" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
        <joint name="steer_right" type="hinge" axis="0 0 1" damping="0.01" armature="0.001"/>
        <body name="wheel_fr_body">
          <joint name="wheel_fr" type="hinge" axis="0 1 0" damping="0.0001" armature="0.0005"/>
          <geom name="wheel_fr" type="sphere" size="0.05" mass="0.25" friction="1 0.005 0.0001" solref="0.04 1" solmix="1000"
                contype="1" conaffinity="0" rgba="0.1 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <!-- steer_left = rack + k rack^2, steer_right = rack - k rack^2, k = 0.23 / (2 * 0.2965) -->
    <joint name="ackermann_left" joint1="steer_left" joint2="steer_rack" polycoef="0 1 0.388 0 0"/>
    <joint name="ackermann_right" joint1="steer_right" joint2="steer_rack" polycoef="0 1 -0.388 0 0"/>
  </equality>

  <tendon>
    <!-- coef = wheel radius / 4: the tendon velocity is the mean wheel rim speed (m/s) -->
    <fixed name="drive">
      <joint joint="wheel_fl" coef="0.0125"/>
      <joint joint="wheel_fr" coef="0.0125"/>
      <joint joint="wheel_rl" coef="0.0125"/>
      <joint joint="wheel_rr" coef="0.0125"/>
    </fixed>
  </tendon>

  <actuator>
    <position name="steering" joint="steer_rack" kp="8" ctrllimited="true" ctrlrange="-0.38 0.38"
              forcelimited="true" forcerange="-2 2"/>
    <velocity name="throttle" tendon="drive" kv="100" ctrllimited="true" ctrlrange="-1 1"
              forcelimited="true" forcerange="-40 40"/>
  </actuator>
</mujoco>
