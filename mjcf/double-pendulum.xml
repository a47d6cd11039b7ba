<mujoco model="double-pendulum">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.00780321" gravity="0 0 0"/>

  <statistic extent="8" center="0 0 0"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <default>
    <default class="blade0/main"/>
  </default>

  <worldbody>
    <light name="sun" pos="0 0 24"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="1000000000"/>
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
