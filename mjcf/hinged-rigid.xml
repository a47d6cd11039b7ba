<mujoco model="hinged-rigid">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.0005" gravity="0 0 0"/>

  <statistic extent="5.9048" center="0 0 0"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/>
  </visual>

  <default>
    <default class="blade0/main"/>
  </default>

  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.45 0.6 0.75" rgb2="0.05 0.05 0.1" width="128" height="768"/>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.18 0.22 0.26" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="10 10" reflectance="0.05"/>
  </asset>

  <worldbody>
    <geom name="floor" size="11.8096 11.8096 0.1" pos="0 0 -2.9524" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 17.7144"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="1000000000"/>
      <geom name="hub" size="0.2" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
      <frame name="blade0" pos="0.3048 0 0">
        <body name="blade0/seg00">
          <inertial pos="3.04636 0 0" mass="94.9" diaginertia="1.0847e-06 203.996 203.996"/>
          <joint name="blade0/hinge/flap" axis="0 -1 0"/>
          <joint name="blade0/hinge/lag" damping="300"/>
          <geom size="2.8 0.05 0.01" pos="2.8 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
          <site name="blade0/tip" size="0.01" pos="5.6 0 0"/>
        </body>
      </frame>
    </body>
  </worldbody>

  <actuator>
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="2e+10" biasprm="0 0 -2e+10"/>
  </actuator>
</mujoco>
