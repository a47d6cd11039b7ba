<mujoco model="hammond-1974-undamped">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.0005" gravity="0 0 0"/>

  <statistic extent="5.9048" center="0 0 0"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/>
  </visual>

  <default>
    <default class="blade0/main"/>
    <default class="blade1/main"/>
    <default class="blade2/main"/>
    <default class="blade3/main"/>
  </default>

  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.45 0.6 0.75" rgb2="0.05 0.05 0.1" width="128" height="768"/>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.18 0.22 0.26" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="10 10" reflectance="0.05"/>
  </asset>

  <worldbody>
    <geom name="floor" size="11.8096 11.8096 0.1" pos="0 0 -2.9524" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 17.7144"/>
    <body name="support">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="support/x" type="slide" stiffness="1.24048e+06" armature="8026.6" axis="1 0 0"/>
      <joint name="support/y" type="slide" stiffness="1.24048e+06" armature="3283.6" axis="0 1 0"/>
      <geom name="airframe" size="1.18096 0.354288 0.236192" type="box" contype="0" conaffinity="0" rgba="0.35 0.4 0.3 1" density="0"/>
      <body name="rotor">
        <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
        <joint name="drive" armature="1000000000"/>
        <geom name="hub" size="0.2" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
        <frame name="blade0" pos="0.3048 0 0">
          <body name="blade0/seg00">
            <inertial pos="3.04636 0 0" mass="94.9" diaginertia="1.0847e-06 203.996 203.996"/>
            <joint name="blade0/hinge/lag"/>
            <geom size="2.8 0.05 0.01" pos="2.8 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <site name="blade0/tip" size="0.01" pos="5.6 0 0"/>
          </body>
        </frame>
        <frame name="blade1" pos="0 0.3048 0" quat="0.7071067811865476 0 0 0.7071067811865475">
          <body name="blade1/seg00">
            <inertial pos="3.04636 0 0" mass="94.9" diaginertia="1.0847e-06 203.996 203.996"/>
            <joint name="blade1/hinge/lag"/>
            <geom size="2.8 0.05 0.01" pos="2.8 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <site name="blade1/tip" size="0.01" pos="5.6 0 0"/>
          </body>
        </frame>
        <frame name="blade2" pos="-0.3048 0 0" quat="0 0 0 1">
          <body name="blade2/seg00">
            <inertial pos="3.04636 0 0" mass="94.9" diaginertia="1.0847e-06 203.996 203.996"/>
            <joint name="blade2/hinge/lag"/>
            <geom size="2.8 0.05 0.01" pos="2.8 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <site name="blade2/tip" size="0.01" pos="5.6 0 0"/>
          </body>
        </frame>
        <frame name="blade3" pos="0 -0.3048 0" quat="-0.7071067811865475 0 0 0.7071067811865476">
          <body name="blade3/seg00">
            <inertial pos="3.04636 0 0" mass="94.9" diaginertia="1.0847e-06 203.996 203.996"/>
            <joint name="blade3/hinge/lag"/>
            <geom size="2.8 0.05 0.01" pos="2.8 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <site name="blade3/tip" size="0.01" pos="5.6 0 0"/>
          </body>
        </frame>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="2e+10" biasprm="0 0 -2e+10"/>
  </actuator>
</mujoco>
