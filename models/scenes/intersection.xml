<!-- Scene 'intersection' (FORMATS.md §3): the street's road along x crossed at the
     origin by the same road along y. Geometry in models/README.md; only the ground
     collides. -->
<mujoco model="intersection">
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
    <geom name="ground" type="plane" pos="0 0 0" size="40 40 0.1" material="grass"
          contype="1" conaffinity="6" condim="3" friction="1 0.005 0.0001"/>
    <!-- road along x (lane centres y = -0.3 driving +x, y = +0.3 driving -x) crossed at the
         origin by the same road along y (lane centres x = +0.3 driving +y, x = -0.3) -->
    <geom name="road_x" class="visual" type="box" pos="0 0 0.0005" size="30 0.6 0.0005" material="asphalt"/>
    <geom name="road_y_n" class="visual" type="box" pos="0 15.3 0.0005" size="0.6 14.7 0.0005" material="asphalt"/>
    <geom name="road_y_s" class="visual" type="box" pos="0 -15.3 0.0005" size="0.6 14.7 0.0005" material="asphalt"/>
    <!-- centre lines from the crosswalks outward -->
    <geom name="centre_line_e" class="visual" type="box" pos="16 0 0.0013" size="14 0.01 0.0003" material="marking"/>
    <geom name="centre_line_w" class="visual" type="box" pos="-16 0 0.0013" size="14 0.01 0.0003" material="marking"/>
    <geom name="centre_line_n" class="visual" type="box" pos="0 16 0.0013" size="0.01 14 0.0003" material="marking"/>
    <geom name="centre_line_s" class="visual" type="box" pos="0 -16 0.0013" size="0.01 14 0.0003" material="marking"/>
    <!-- crosswalks on all four arms, 1.0 to 2.0 from the centre -->
    <geom name="crosswalk_e_bar0" class="visual" type="box" pos="1.5 -0.5 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_e_bar1" class="visual" type="box" pos="1.5 -0.3 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_e_bar2" class="visual" type="box" pos="1.5 -0.1 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_e_bar3" class="visual" type="box" pos="1.5 0.1 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_e_bar4" class="visual" type="box" pos="1.5 0.3 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_e_bar5" class="visual" type="box" pos="1.5 0.5 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_w_bar0" class="visual" type="box" pos="-1.5 -0.5 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_w_bar1" class="visual" type="box" pos="-1.5 -0.3 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_w_bar2" class="visual" type="box" pos="-1.5 -0.1 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_w_bar3" class="visual" type="box" pos="-1.5 0.1 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_w_bar4" class="visual" type="box" pos="-1.5 0.3 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_w_bar5" class="visual" type="box" pos="-1.5 0.5 0.0013" size="0.5 0.05 0.0003" material="marking"/>
    <geom name="crosswalk_n_bar0" class="visual" type="box" pos="-0.5 1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_n_bar1" class="visual" type="box" pos="-0.3 1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_n_bar2" class="visual" type="box" pos="-0.1 1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_n_bar3" class="visual" type="box" pos="0.1 1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_n_bar4" class="visual" type="box" pos="0.3 1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_n_bar5" class="visual" type="box" pos="0.5 1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_s_bar0" class="visual" type="box" pos="-0.5 -1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_s_bar1" class="visual" type="box" pos="-0.3 -1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_s_bar2" class="visual" type="box" pos="-0.1 -1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_s_bar3" class="visual" type="box" pos="0.1 -1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_s_bar4" class="visual" type="box" pos="0.3 -1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <geom name="crosswalk_s_bar5" class="visual" type="box" pos="0.5 -1.5 0.0013" size="0.05 0.5 0.0003" material="marking"/>
    <!-- each corner: kerbs along both roads at 0.6 from their centre lines, an L of
         sidewalk out to 1.8 -->
    <geom name="kerb_ne_x" class="visual" type="box" pos="15.3 0.63 0.015" size="14.7 0.03 0.015" material="kerb"/>
    <geom name="kerb_ne_y" class="visual" type="box" pos="0.63 15.33 0.015" size="0.03 14.67 0.015" material="kerb"/>
    <geom name="sidewalk_ne_x" class="visual" type="box" pos="15.33 1.23 0.01" size="14.67 0.57 0.01" material="sidewalk"/>
    <geom name="sidewalk_ne_y" class="visual" type="box" pos="1.23 15.9 0.01" size="0.57 14.1 0.01" material="sidewalk"/>
    <geom name="kerb_nw_x" class="visual" type="box" pos="-15.3 0.63 0.015" size="14.7 0.03 0.015" material="kerb"/>
    <geom name="kerb_nw_y" class="visual" type="box" pos="-0.63 15.33 0.015" size="0.03 14.67 0.015" material="kerb"/>
    <geom name="sidewalk_nw_x" class="visual" type="box" pos="-15.33 1.23 0.01" size="14.67 0.57 0.01" material="sidewalk"/>
    <geom name="sidewalk_nw_y" class="visual" type="box" pos="-1.23 15.9 0.01" size="0.57 14.1 0.01" material="sidewalk"/>
    <geom name="kerb_sw_x" class="visual" type="box" pos="-15.3 -0.63 0.015" size="14.7 0.03 0.015" material="kerb"/>
    <geom name="kerb_sw_y" class="visual" type="box" pos="-0.63 -15.33 0.015" size="0.03 14.67 0.015" material="kerb"/>
    <geom name="sidewalk_sw_x" class="visual" type="box" pos="-15.33 -1.23 0.01" size="14.67 0.57 0.01" material="sidewalk"/>
    <geom name="sidewalk_sw_y" class="visual" type="box" pos="-1.23 -15.9 0.01" size="0.57 14.1 0.01" material="sidewalk"/>
    <geom name="kerb_se_x" class="visual" type="box" pos="15.3 -0.63 0.015" size="14.7 0.03 0.015" material="kerb"/>
    <geom name="kerb_se_y" class="visual" type="box" pos="0.63 -15.33 0.015" size="0.03 14.67 0.015" material="kerb"/>
    <geom name="sidewalk_se_x" class="visual" type="box" pos="15.33 -1.23 0.01" size="14.67 0.57 0.01" material="sidewalk"/>
    <geom name="sidewalk_se_y" class="visual" type="box" pos="1.23 -15.9 0.01" size="0.57 14.1 0.01" material="sidewalk"/>
  </worldbody>
</mujoco>
