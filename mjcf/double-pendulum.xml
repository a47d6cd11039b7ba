<mujoco model="double-pendulum">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.00780321" gravity="0 0 0"/>

  <statistic extent="8" center="0 0 0"/>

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
    <geom name="floor" size="16 16 0.1" pos="0 0 -4" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 24"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="1000000000"/>
      <geom name="hub" size="8" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
      <frame name="blade0">
        <body name="blade0/seg00">
          <inertial pos="2 0 0" mass="0.5" diaginertia="0.833333 0.833333 1.33333"/>
          <joint name="blade0/seg00/axial" type="slide" stiffness="39.4784" axis="1 0 0"/>
          <joint name="blade0/seg00/torsion" stiffness="65.7974" axis="1 0 0"/>
          <joint name="blade0/seg00/flap" stiffness="855.366" axis="0 -1 0"/>
          <joint name="blade0/seg00/lag" stiffness="894.844"/>
          <geom size="2 2 1" pos="2 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
          <body name="blade0/seg01" pos="4 0 0">
            <inertial pos="2 0 0" mass="0.5" diaginertia="0.833333 0.833333 1.33333"/>
            <joint name="blade0/seg01/axial" type="slide" stiffness="39.4784" axis="1 0 0"/>
            <joint name="blade0/seg01/torsion" stiffness="65.7974" axis="1 0 0"/>
            <joint name="blade0/seg01/flap" stiffness="855.366" axis="0 -1 0"/>
            <joint name="blade0/seg01/lag" stiffness="894.844"/>
            <geom size="2 2 1" pos="2 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
            <site name="blade0/tip" size="0.01" pos="4 0 0"/>
          </body>
        </body>
      </frame>
    </body>
  </worldbody>

  <actuator>
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="2e+10" biasprm="0 0 -2e+10"/>
  </actuator>
</mujoco>
