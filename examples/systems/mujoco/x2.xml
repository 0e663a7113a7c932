<!--
  X2-like quadrotor (after the Skydio X2 of MuJoCo Menagerie), hand-written MJCF for MuJoCo 2.2.2.
  No meshes.

  One free body "robot" (qpos0 at z = 1 m, level): 1.325 kg, principal inertia
  (0.0607, 0.0365, 0.0254) kg m^2 given explicitly (the geoms below do not add mass). Collision
  shape: the one box geom "hull", 0.42 x 0.5 x 0.1 m (z from -0.03 to 0.07 in the body frame);
  the other geoms are visual only (contype = conaffinity = 0). nq + nv = 7 + 6 = 13.

  Controls (in this order): thrust1..thrust4, N, each in [0, 5] (hover: 1.325 * 9.81 / 4 = 3.25 N
  each), applied along the body z axis at the rotor sites (+-0.14, +-0.18). Each rotor also makes
  a yaw torque of 0.0201 m x thrust; diagonal rotors share a sign, so equal thrusts make no yaw.

  Air: density 1.225 kg/m^3 and viscosity 1.8e-5 Pa s (MuJoCo's body inertia-box drag model).
  The hull has contype 1, conaffinity 0: it collides with world geoms (contype = conaffinity = 1).
-->
<mujoco model="x2">
  <compiler angle="radian"/>
  <option timestep="0.01" density="1.225" viscosity="1.8e-5"/>

  <worldbody>
    <body name="robot" pos="0 0 1">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="1.325" diaginertia="0.0607 0.0365 0.0254"/>
      <!-- collision shape: one box 0.42 x 0.5 x 0.1 m around hull, arms and rotor discs (a single
           box keeps MuJoCo's collision cost low: 4.5x the steps/s of 10 small geoms in the
           pillars scene) -->
      <geom name="hull" type="box" size="0.21 0.25 0.05" pos="0 0 0.02" contype="1" conaffinity="0"
            rgba="0.3 0.3 0.35 0.15"/>
      <!-- visual only (contype = conaffinity = 0: never in contact): the two crossed arms -->
      <geom name="arms13_visual" type="capsule" fromto="-0.14 -0.18 0.04 0.14 0.18 0.04" size="0.02"
            contype="0" conaffinity="0" group="2" rgba="0.2 0.2 0.2 1"/>
      <geom name="arms24_visual" type="capsule" fromto="-0.14 0.18 0.04 0.14 -0.18 0.04" size="0.02"
            contype="0" conaffinity="0" group="2" rgba="0.2 0.2 0.2 1"/>
      <site name="rotor1" pos="-0.14 -0.18 0.05"/>
      <site name="rotor2" pos="-0.14 0.18 0.05"/>
      <site name="rotor3" pos="0.14 0.18 0.05"/>
      <site name="rotor4" pos="0.14 -0.18 0.05"/>
    </body>
  </worldbody>

  <actuator>
    <motor name="thrust1" site="rotor1" gear="0 0 1 0 0 -0.0201" ctrllimited="true" ctrlrange="0 5"/>
    <motor name="thrust2" site="rotor2" gear="0 0 1 0 0 0.0201" ctrllimited="true" ctrlrange="0 5"/>
    <motor name="thrust3" site="rotor3" gear="0 0 1 0 0 -0.0201" ctrllimited="true" ctrlrange="0 5"/>
    <motor name="thrust4" site="rotor4" gear="0 0 1 0 0 0.0201" ctrllimited="true" ctrlrange="0 5"/>
  </actuator>
</mujoco>
