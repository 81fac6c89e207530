<!--
  A 1/10-scale Ackermann car of the F1TENTH / MuSHR class. models/README.md has the table of
  every parameter and its source, and the measurements; keep the three (this file, car.yaml,
  README) in step: tests/twin/car/car_config_test.cc checks that car.yaml matches this file.

  Frame: x forward, y left, z up. Body "car" has its origin at the centre of the REAR AXLE at
  wheel-centre height; site "rear_axle" marks it (the planner's ego reference point).

  Drive train: all four wheels are driven through open differentials (Traxxas Slash 4x4 of
  F1TENTH, Redcat Blackout of MuSHR), modelled as one fixed tendon "drive" = the mean of the
  four wheel spin angles (an open differential: the shaft turns at the mean wheel speed and its
  torque splits equally). A velocity servo on that tendon is the VESC speed loop (SET_RPM), its
  force limit the motor current limit. gear = wheel radius, so the actuator's control is the
  wheel surface speed (m/s) and its force the total tractive force at the tyres (N).

  Steering: a virtual joint "steering" carries the bicycle-model angle δ (rear-axle turning
  radius L / tan δ); joint-equality quartics turn it into the two Ackermann knuckle angles (as
  MuSHR's MJCF does). The servo is a position actuator with a stall-torque force limit and
  joint damping = stall torque / no-load rate, so a large step slews at 3.2 rad/s and a small
  one settles with time constant damping / kp = 0.02 s.

  Collision bits (contype / conaffinity): 1 ground, 2 ego wheel, 4 ego chassis, 8 agent.
  Wheels and chassis collide with the ground and with agents, never with each other; agents
  (composed by twin/world/world_xml.cc) collide only with the ego. Every ego collision geom lies
  inside the footprint box "chassis" (0.58 x 0.31) for any steering angle, so an ego-agent
  contact implies zero footprint clearance.
-->
<mujoco model="ddplan_car">
  <compiler angle="radian" autolimits="true"/>

  <!-- 500 Hz semi-implicit Euler, elliptic friction cone: timestep study in models/README.md -->
  <option timestep="0.002" integrator="Euler" cone="elliptic" gravity="0 0 -9.81"/>

  <default>
    <default class="wheel">
      <!-- ellipsoid tyre (radius 0.05, half-width 0.0225): one contact point under the wheel
           centre, so the car rolls and steers without the cylinder's two-point scrub.
           μ = 1.05 (F1TENTH gym 1.0489); condim 3: sliding friction only -->
      <geom type="ellipsoid" size="0.05 0.0225 0.05" friction="1.05 0.005 0.0001" condim="3"
            contype="2" conaffinity="9" group="3" rgba="0.2 0.2 0.2 0.5"/>
      <!-- free-spinning hub: no bearing drag (the VESC speed loop holds the speed anyway) -->
      <joint type="hinge" axis="0 1 0" damping="0"/>
    </default>
    <default class="tyre_visual">
      <geom type="cylinder" size="0.05 0.0225" euler="1.5707963 0 0" contype="0"
            conaffinity="0" group="1" mass="0" rgba="0.08 0.08 0.08 1"/>
    </default>
    <default class="knuckle">
      <!-- mechanical stops beyond the largest Ackermann angle 0.4883 -->
      <joint type="hinge" axis="0 0 1" limited="true" range="-0.55 0.55" damping="0"/>
    </default>
  </default>

  <worldbody>
    <!-- wheel-centre height = wheel radius 0.05: the car starts resting on z = 0 -->
    <body name="car" pos="0 0 0.05">
      <freejoint name="car_free"/>
      <site name="rear_axle" pos="0 0 0" size="0.01" rgba="1 0 0 1"/>
      <!-- chassis 3.15 kg, so the car totals 3.60 kg with its CG 0.17145 ahead of the rear
           axle (lr) and 0.074 above ground; yaw inertia so the car totals 0.04712 kg·m² -->
      <inertial pos="0.169737 0 0.027429" mass="3.15" diaginertia="0.008 0.024 0.028248"/>
      <!-- footprint 0.58 x 0.31 centred on the wheelbase (overhangs 0.1249), 0.03–0.15 above
           the ground -->
      <geom name="chassis" type="box" pos="0.1651 0 0.04" size="0.29 0.155 0.06"
            contype="4" conaffinity="9" rgba="0.15 0.35 0.8 1"/>
      <!-- looks only (no contact, no mass; the inertial above is the body's): a cabin with a
           windscreen facing forward and a vivid blue roof disc, so the
           ego reads as the ego in a clip: blue is its own, no agent or future is blue -->
      <geom name="ego_cabin" type="box" pos="0.13 0 0.125" size="0.12 0.11 0.025" contype="0"
            conaffinity="0" group="1" mass="0" rgba="0.1 0.22 0.55 1"/>
      <geom name="ego_windscreen" type="box" pos="0.252 0 0.122" size="0.004 0.1 0.02"
            contype="0" conaffinity="0" group="1" mass="0" rgba="0.75 0.9 1 1"/>
      <geom name="ego_marker" type="cylinder" pos="0.12 0 0.153" size="0.06 0.003" contype="0"
            conaffinity="0" group="1" mass="0" rgba="0.1 0.25 1 1"/>

      <body name="rl_wheel" pos="0 0.12 0">
        <joint name="rl_spin" class="wheel"/>
        <inertial pos="0 0 0" mass="0.1" diaginertia="7.9375e-05 1.25e-04 7.9375e-05"/>
        <geom name="rl_tyre" class="wheel"/>
        <geom class="tyre_visual"/>
      </body>
      <body name="rr_wheel" pos="0 -0.12 0">
        <joint name="rr_spin" class="wheel"/>
        <inertial pos="0 0 0" mass="0.1" diaginertia="7.9375e-05 1.25e-04 7.9375e-05"/>
        <geom name="rr_tyre" class="wheel"/>
        <geom class="tyre_visual"/>
      </body>

      <!-- the servo's output: δ of the bicycle model. armature 1e-3 kg·m² stands for the servo
           and linkage inertia (without it the 1e-5 body makes kp explicit-unstable at 1 ms) -->
      <body name="steer" pos="0.3302 0 0">
        <joint name="steering" type="hinge" axis="0 0 1" range="-0.45 0.45" damping="0.28125"
               armature="0.001"/>
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-05 1e-05 1e-05"/>
      </body>

      <body name="fl_knuckle" pos="0.3302 0.12 0">
        <joint name="fl_steer" class="knuckle"/>
        <inertial pos="0 0 0" mass="0.02" diaginertia="1e-05 1e-05 1e-05"/>
        <body name="fl_wheel">
          <joint name="fl_spin" class="wheel"/>
          <inertial pos="0 0 0" mass="0.1" diaginertia="7.9375e-05 1.25e-04 7.9375e-05"/>
          <geom name="fl_tyre" class="wheel"/>
          <geom class="tyre_visual"/>
        </body>
      </body>
      <body name="fr_knuckle" pos="0.3302 -0.12 0">
        <joint name="fr_steer" class="knuckle"/>
        <inertial pos="0 0 0" mass="0.02" diaginertia="1e-05 1e-05 1e-05"/>
        <body name="fr_wheel">
          <joint name="fr_spin" class="wheel"/>
          <inertial pos="0 0 0" mass="0.1" diaginertia="7.9375e-05 1.25e-04 7.9375e-05"/>
          <geom name="fr_tyre" class="wheel"/>
          <geom class="tyre_visual"/>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <!-- open differentials: the drive shaft turns at the mean wheel speed, torque splits 1/4 -->
    <fixed name="drive">
      <joint joint="rl_spin" coef="0.25"/>
      <joint joint="rr_spin" coef="0.25"/>
      <joint joint="fl_spin" coef="0.25"/>
      <joint joint="fr_spin" coef="0.25"/>
    </fixed>
  </tendon>

  <equality>
    <!-- Ackermann: least-squares quartic (no constant term) of atan(L tanδ / (L ∓ T/2 tanδ)),
         L 0.3302, T 0.24, fitted over |δ| ≤ 0.45; error ≤ 1.3e-4 rad for |δ| ≤ 0.4189.
         solref 0.005 s: a stiff linkage (≥ 2 timesteps, so still stable at 2 ms) -->
    <joint name="ackermann_left" joint1="fl_steer" joint2="steering"
           polycoef="0 1.001110 0.364304 0.106430 -0.089721" solref="0.005 1"/>
    <joint name="ackermann_right" joint1="fr_steer" joint2="steering"
           polycoef="0 1.001110 -0.364304 0.106430 0.089721" solref="0.005 1"/>
  </equality>

  <actuator>
    <!-- VESC speed loop (SET_RPM): ctrl = wheel surface speed (m/s) = ERPM / 4614, ±5.039 m/s
         is the ERPM limit ±23250; kv 75 N/(m/s) gives a 0.05 s small-signal lag on the
         3.8 kg effective mass; force limit 23.07 N = 35 A · Kt 2.7284e-3 N·m/A · 12.0794 /
         0.05 m (motor current limit through the gear ratio to the tyres) -->
    <velocity name="drive" tendon="drive" gear="0.05" kv="75" ctrlrange="-5.039 5.039"
              forcerange="-23.07 23.07"/>
    <!-- steering servo: stall torque 0.9 N·m, no-load rate 0.9 / 0.28125 = 3.2 rad/s,
         kp = damping / 0.02 s -->
    <position name="steer" joint="steering" kp="14.0625" ctrlrange="-0.4189 0.4189"
              forcerange="-0.9 0.9"/>
  </actuator>
</mujoco>
