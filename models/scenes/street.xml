<!-- Scene 'street' (FORMATS.md §3): a straight two-lane road along x. Geometry in
     models/README.md; only the ground collides. -->
<mujoco model="street">
  <compiler angle="radian" autolimits="true"/>
  <visual>
    <global offwidth="1920" offheight="1080" azimuth="120" elevation="-25"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <quality shadowsize="4096"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.9 0.95 1"
             width="256" height="256"/>
    <texture name="grass" type="2d" builtin="checker" rgb1="0.33 0.5 0.28" rgb2="0.3 0.46 0.26"
             width="256" height="256"/>
    <material name="grass" texture="grass" texrepeat="60 60"/>
    <material name="asphalt" rgba="0.22 0.22 0.24 1"/>
    <material name="marking" rgba="0.95 0.95 0.95 1"/>
    <material name="kerb" rgba="0.6 0.6 0.6 1"/>
    <material name="sidewalk" rgba="0.75 0.74 0.7 1"/>
  </asset>
  <default>
    <!-- scene decoration is visual only: nothing but the ground ever collides -->
    <default class="visual">
      <geom contype="0" conaffinity="0" group="0"/>
    </default>
  </default>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 20" dir="-0.3 0.4 -1" castshadow="true"/>
    <!-- the only colliding geom: the ground at z = 0 (collides with ego wheels 2 and chassis 4;
         friction 1 < tyre 1.05, and MuJoCo takes the larger) -->
    <geom name="ground" type="plane" pos="10 0 0" size="60 60 0.1" material="grass"
          contype="1" conaffinity="6" condim="3" friction="1 0.005 0.0001"/>
    <!-- road along x: y in [-0.6, 0.6], lane centres y = -0.3 (driving +x) and +0.3 -->
    <geom name="road" class="visual" type="box" pos="10 0 0.0005" size="40 0.6 0.0005" material="asphalt"/>
    <!-- centre line y = 0 (broken by the crosswalk), edge lines inside the kerbs -->
    <geom name="centre_line_w" class="visual" type="box" pos="-12.75 0 0.0013" size="17.25 0.01 0.0003" material="marking"/>
    <geom name="centre_line_e" class="visual" type="box" pos="27.75 0 0.0013" size="22.25 0.01 0.0003" material="marking"/>
    <geom name="edge_line_s" class="visual" type="box" pos="10 -0.57 0.0013" size="40 0.01 0.0003" material="marking"/>
    <geom name="edge_line_n" class="visual" type="box" pos="10 0.57 0.0013" size="40 0.01 0.0003" material="marking"/>
    <!-- crosswalk across x in [4.5, 5.5] -->
    <geom name="crosswalk_bar0" class="visual" type="box" pos="5 -0.5 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_bar1" class="visual" type="box" pos="5 -0.3 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_bar2" class="visual" type="box" pos="5 -0.1 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_bar3" class="visual" type="box" pos="5 0.1 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_bar4" class="visual" type="box" pos="5 0.3 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_bar5" class="visual" type="box" pos="5 0.5 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <!-- kerbs at |y| = 0.6 (0.06 wide, 0.03 high), sidewalks beyond to |y| = 1.8 -->
    <geom name="kerb_n" class="visual" type="box" pos="10 0.63 0.015" size="40 0.03 0.015" material="kerb"/>
    <geom name="kerb_s" class="visual" type="box" pos="10 -0.63 0.015" size="40 0.03 0.015" material="kerb"/>
    <geom name="sidewalk_n" class="visual" type="box" pos="10 1.23 0.01" size="40 0.57 0.01" material="sidewalk"/>
    <geom name="sidewalk_s" class="visual" type="box" pos="10 -1.23 0.01" size="40 0.57 0.01" material="sidewalk"/>
  </worldbody>
</mujoco>
