<mujoco model="wright-beam">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="3.90625e-06" gravity="0 0 0"/>

  <statistic extent="1" center="0 0 0"/>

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
    <geom name="floor" size="2 2 0.1" pos="0 0 -0.5" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 3"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="1000000000"/>
      <geom name="hub" size="0.2" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
      <frame name="blade0">
        <body name="blade0/root">
          <inertial pos="0.00390625 0 0" mass="0.0078125" diaginertia="1.5625e-06 8.20986e-07 8.20986e-07"/>
          <geom name="blade0/root" size="0.00390625 0.05 0.01" pos="0.00390625 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="blade0/seg00" pos="0.0078125 0 0">
            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
            <joint name="blade0/seg00/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
            <joint name="blade0/seg00/torsion" stiffness="64" axis="1 0 0"/>
            <joint name="blade0/seg00/flap" stiffness="64" axis="0 -1 0"/>
            <joint name="blade0/seg00/lag" stiffness="64"/>
            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <body name="blade0/seg01" pos="0.015625 0 0">
              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
              <joint name="blade0/seg01/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
              <joint name="blade0/seg01/torsion" stiffness="64" axis="1 0 0"/>
              <joint name="blade0/seg01/flap" stiffness="64" axis="0 -1 0"/>
              <joint name="blade0/seg01/lag" stiffness="64"/>
              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
              <body name="blade0/seg02" pos="0.015625 0 0">
                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                <joint name="blade0/seg02/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                <joint name="blade0/seg02/torsion" stiffness="64" axis="1 0 0"/>
                <joint name="blade0/seg02/flap" stiffness="64" axis="0 -1 0"/>
                <joint name="blade0/seg02/lag" stiffness="64"/>
                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                <body name="blade0/seg03" pos="0.015625 0 0">
                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                  <joint name="blade0/seg03/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                  <joint name="blade0/seg03/torsion" stiffness="64" axis="1 0 0"/>
                  <joint name="blade0/seg03/flap" stiffness="64" axis="0 -1 0"/>
                  <joint name="blade0/seg03/lag" stiffness="64"/>
                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                  <body name="blade0/seg04" pos="0.015625 0 0">
                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                    <joint name="blade0/seg04/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                    <joint name="blade0/seg04/torsion" stiffness="64" axis="1 0 0"/>
                    <joint name="blade0/seg04/flap" stiffness="64" axis="0 -1 0"/>
                    <joint name="blade0/seg04/lag" stiffness="64"/>
                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                    <body name="blade0/seg05" pos="0.015625 0 0">
                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                      <joint name="blade0/seg05/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                      <joint name="blade0/seg05/torsion" stiffness="64" axis="1 0 0"/>
                      <joint name="blade0/seg05/flap" stiffness="64" axis="0 -1 0"/>
                      <joint name="blade0/seg05/lag" stiffness="64"/>
                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                      <body name="blade0/seg06" pos="0.015625 0 0">
                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                        <joint name="blade0/seg06/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                        <joint name="blade0/seg06/torsion" stiffness="64" axis="1 0 0"/>
                        <joint name="blade0/seg06/flap" stiffness="64" axis="0 -1 0"/>
                        <joint name="blade0/seg06/lag" stiffness="64"/>
                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                        <body name="blade0/seg07" pos="0.015625 0 0">
                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                          <joint name="blade0/seg07/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                          <joint name="blade0/seg07/torsion" stiffness="64" axis="1 0 0"/>
                          <joint name="blade0/seg07/flap" stiffness="64" axis="0 -1 0"/>
                          <joint name="blade0/seg07/lag" stiffness="64"/>
                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                          <body name="blade0/seg08" pos="0.015625 0 0">
                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                            <joint name="blade0/seg08/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                            <joint name="blade0/seg08/torsion" stiffness="64" axis="1 0 0"/>
                            <joint name="blade0/seg08/flap" stiffness="64" axis="0 -1 0"/>
                            <joint name="blade0/seg08/lag" stiffness="64"/>
                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                            <body name="blade0/seg09" pos="0.015625 0 0">
                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                              <joint name="blade0/seg09/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                              <joint name="blade0/seg09/torsion" stiffness="64" axis="1 0 0"/>
                              <joint name="blade0/seg09/flap" stiffness="64" axis="0 -1 0"/>
                              <joint name="blade0/seg09/lag" stiffness="64"/>
                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                              <body name="blade0/seg10" pos="0.015625 0 0">
                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                <joint name="blade0/seg10/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                <joint name="blade0/seg10/torsion" stiffness="64" axis="1 0 0"/>
                                <joint name="blade0/seg10/flap" stiffness="64" axis="0 -1 0"/>
                                <joint name="blade0/seg10/lag" stiffness="64"/>
                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                <body name="blade0/seg11" pos="0.015625 0 0">
                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                  <joint name="blade0/seg11/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                  <joint name="blade0/seg11/torsion" stiffness="64" axis="1 0 0"/>
                                  <joint name="blade0/seg11/flap" stiffness="64" axis="0 -1 0"/>
                                  <joint name="blade0/seg11/lag" stiffness="64"/>
                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                  <body name="blade0/seg12" pos="0.015625 0 0">
                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                    <joint name="blade0/seg12/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                    <joint name="blade0/seg12/torsion" stiffness="64" axis="1 0 0"/>
                                    <joint name="blade0/seg12/flap" stiffness="64" axis="0 -1 0"/>
                                    <joint name="blade0/seg12/lag" stiffness="64"/>
                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                    <body name="blade0/seg13" pos="0.015625 0 0">
                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                      <joint name="blade0/seg13/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                      <joint name="blade0/seg13/torsion" stiffness="64" axis="1 0 0"/>
                                      <joint name="blade0/seg13/flap" stiffness="64" axis="0 -1 0"/>
                                      <joint name="blade0/seg13/lag" stiffness="64"/>
                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                      <body name="blade0/seg14" pos="0.015625 0 0">
                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                        <joint name="blade0/seg14/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                        <joint name="blade0/seg14/torsion" stiffness="64" axis="1 0 0"/>
                                        <joint name="blade0/seg14/flap" stiffness="64" axis="0 -1 0"/>
                                        <joint name="blade0/seg14/lag" stiffness="64"/>
                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                        <body name="blade0/seg15" pos="0.015625 0 0">
                                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                          <joint name="blade0/seg15/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                          <joint name="blade0/seg15/torsion" stiffness="64" axis="1 0 0"/>
                                          <joint name="blade0/seg15/flap" stiffness="64" axis="0 -1 0"/>
                                          <joint name="blade0/seg15/lag" stiffness="64"/>
                                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                          <body name="blade0/seg16" pos="0.015625 0 0">
                                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                            <joint name="blade0/seg16/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                            <joint name="blade0/seg16/torsion" stiffness="64" axis="1 0 0"/>
                                            <joint name="blade0/seg16/flap" stiffness="64" axis="0 -1 0"/>
                                            <joint name="blade0/seg16/lag" stiffness="64"/>
                                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                            <body name="blade0/seg17" pos="0.015625 0 0">
                                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                              <joint name="blade0/seg17/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                              <joint name="blade0/seg17/torsion" stiffness="64" axis="1 0 0"/>
                                              <joint name="blade0/seg17/flap" stiffness="64" axis="0 -1 0"/>
                                              <joint name="blade0/seg17/lag" stiffness="64"/>
                                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                              <body name="blade0/seg18" pos="0.015625 0 0">
                                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                <joint name="blade0/seg18/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                <joint name="blade0/seg18/torsion" stiffness="64" axis="1 0 0"/>
                                                <joint name="blade0/seg18/flap" stiffness="64" axis="0 -1 0"/>
                                                <joint name="blade0/seg18/lag" stiffness="64"/>
                                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                <body name="blade0/seg19" pos="0.015625 0 0">
                                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                  <joint name="blade0/seg19/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/torsion" stiffness="64" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/flap" stiffness="64" axis="0 -1 0"/>
                                                  <joint name="blade0/seg19/lag" stiffness="64"/>
                                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                  <body name="blade0/seg20" pos="0.015625 0 0">
                                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                    <joint name="blade0/seg20/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/torsion" stiffness="64" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/flap" stiffness="64" axis="0 -1 0"/>
                                                    <joint name="blade0/seg20/lag" stiffness="64"/>
                                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                    <body name="blade0/seg21" pos="0.015625 0 0">
                                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                      <joint name="blade0/seg21/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/torsion" stiffness="64" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/flap" stiffness="64" axis="0 -1 0"/>
                                                      <joint name="blade0/seg21/lag" stiffness="64"/>
                                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                      <body name="blade0/seg22" pos="0.015625 0 0">
                                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                        <joint name="blade0/seg22/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/torsion" stiffness="64" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/flap" stiffness="64" axis="0 -1 0"/>
                                                        <joint name="blade0/seg22/lag" stiffness="64"/>
                                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                        <body name="blade0/seg23" pos="0.015625 0 0">
                                                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                          <joint name="blade0/seg23/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/torsion" stiffness="64" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/flap" stiffness="64" axis="0 -1 0"/>
                                                          <joint name="blade0/seg23/lag" stiffness="64"/>
                                                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                          <body name="blade0/seg24" pos="0.015625 0 0">
                                                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                            <joint name="blade0/seg24/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/torsion" stiffness="64" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/flap" stiffness="64" axis="0 -1 0"/>
                                                            <joint name="blade0/seg24/lag" stiffness="64"/>
                                                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                            <body name="blade0/seg25" pos="0.015625 0 0">
                                                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                              <joint name="blade0/seg25/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/torsion" stiffness="64" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/flap" stiffness="64" axis="0 -1 0"/>
                                                              <joint name="blade0/seg25/lag" stiffness="64"/>
                                                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                              <body name="blade0/seg26" pos="0.015625 0 0">
                                                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                <joint name="blade0/seg26/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/torsion" stiffness="64" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/flap" stiffness="64" axis="0 -1 0"/>
                                                                <joint name="blade0/seg26/lag" stiffness="64"/>
                                                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                <body name="blade0/seg27" pos="0.015625 0 0">
                                                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                  <joint name="blade0/seg27/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/torsion" stiffness="64" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/flap" stiffness="64" axis="0 -1 0"/>
                                                                  <joint name="blade0/seg27/lag" stiffness="64"/>
                                                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                  <body name="blade0/seg28" pos="0.015625 0 0">
                                                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                    <joint name="blade0/seg28/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/torsion" stiffness="64" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/flap" stiffness="64" axis="0 -1 0"/>
                                                                    <joint name="blade0/seg28/lag" stiffness="64"/>
                                                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                    <body name="blade0/seg29" pos="0.015625 0 0">
                                                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                      <joint name="blade0/seg29/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/torsion" stiffness="64" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/flap" stiffness="64" axis="0 -1 0"/>
                                                                      <joint name="blade0/seg29/lag" stiffness="64"/>
                                                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                      <body name="blade0/seg30" pos="0.015625 0 0">
                                                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                        <joint name="blade0/seg30/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/torsion" stiffness="64" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/flap" stiffness="64" axis="0 -1 0"/>
                                                                        <joint name="blade0/seg30/lag" stiffness="64"/>
                                                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                        <body name="blade0/seg31" pos="0.015625 0 0">
                                                                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                          <joint name="blade0/seg31/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/torsion" stiffness="64" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/flap" stiffness="64" axis="0 -1 0"/>
                                                                          <joint name="blade0/seg31/lag" stiffness="64"/>
                                                                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                          <body name="blade0/seg32" pos="0.015625 0 0">
                                                                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                            <joint name="blade0/seg32/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/torsion" stiffness="64" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/flap" stiffness="64" axis="0 -1 0"/>
                                                                            <joint name="blade0/seg32/lag" stiffness="64"/>
                                                                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                            <body name="blade0/seg33" pos="0.015625 0 0">
                                                                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                              <joint name="blade0/seg33/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/torsion" stiffness="64" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/flap" stiffness="64" axis="0 -1 0"/>
                                                                              <joint name="blade0/seg33/lag" stiffness="64"/>
                                                                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                              <body name="blade0/seg34" pos="0.015625 0 0">
                                                                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                <joint name="blade0/seg34/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/torsion" stiffness="64" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/flap" stiffness="64" axis="0 -1 0"/>
                                                                                <joint name="blade0/seg34/lag" stiffness="64"/>
                                                                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                <body name="blade0/seg35" pos="0.015625 0 0">
                                                                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                  <joint name="blade0/seg35/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/torsion" stiffness="64" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/flap" stiffness="64" axis="0 -1 0"/>
                                                                                  <joint name="blade0/seg35/lag" stiffness="64"/>
                                                                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                  <body name="blade0/seg36" pos="0.015625 0 0">
                                                                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                    <joint name="blade0/seg36/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/torsion" stiffness="64" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/flap" stiffness="64" axis="0 -1 0"/>
                                                                                    <joint name="blade0/seg36/lag" stiffness="64"/>
                                                                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                    <body name="blade0/seg37" pos="0.015625 0 0">
                                                                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                      <joint name="blade0/seg37/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/torsion" stiffness="64" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/flap" stiffness="64" axis="0 -1 0"/>
                                                                                      <joint name="blade0/seg37/lag" stiffness="64"/>
                                                                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                      <body name="blade0/seg38" pos="0.015625 0 0">
                                                                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                        <joint name="blade0/seg38/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/torsion" stiffness="64" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/flap" stiffness="64" axis="0 -1 0"/>
                                                                                        <joint name="blade0/seg38/lag" stiffness="64"/>
                                                                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                        <body name="blade0/seg39" pos="0.015625 0 0">
                                                                                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                          <joint name="blade0/seg39/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/torsion" stiffness="64" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/flap" stiffness="64" axis="0 -1 0"/>
                                                                                          <joint name="blade0/seg39/lag" stiffness="64"/>
                                                                                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                          <body name="blade0/seg40" pos="0.015625 0 0">
                                                                                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                            <joint name="blade0/seg40/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/torsion" stiffness="64" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/flap" stiffness="64" axis="0 -1 0"/>
                                                                                            <joint name="blade0/seg40/lag" stiffness="64"/>
                                                                                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                            <body name="blade0/seg41" pos="0.015625 0 0">
                                                                                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                              <joint name="blade0/seg41/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/torsion" stiffness="64" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/flap" stiffness="64" axis="0 -1 0"/>
                                                                                              <joint name="blade0/seg41/lag" stiffness="64"/>
                                                                                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                              <body name="blade0/seg42" pos="0.015625 0 0">
                                                                                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                <joint name="blade0/seg42/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                <joint name="blade0/seg42/lag" stiffness="64"/>
                                                                                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                <body name="blade0/seg43" pos="0.015625 0 0">
                                                                                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                  <joint name="blade0/seg43/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                  <joint name="blade0/seg43/lag" stiffness="64"/>
                                                                                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                  <body name="blade0/seg44" pos="0.015625 0 0">
                                                                                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                    <joint name="blade0/seg44/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                    <joint name="blade0/seg44/lag" stiffness="64"/>
                                                                                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                    <body name="blade0/seg45" pos="0.015625 0 0">
                                                                                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                      <joint name="blade0/seg45/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                      <joint name="blade0/seg45/lag" stiffness="64"/>
                                                                                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                      <body name="blade0/seg46" pos="0.015625 0 0">
                                                                                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                        <joint name="blade0/seg46/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                        <joint name="blade0/seg46/lag" stiffness="64"/>
                                                                                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                        <body name="blade0/seg47" pos="0.015625 0 0">
                                                                                                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                          <joint name="blade0/seg47/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                          <joint name="blade0/seg47/lag" stiffness="64"/>
                                                                                                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                          <body name="blade0/seg48" pos="0.015625 0 0">
                                                                                                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                            <joint name="blade0/seg48/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                            <joint name="blade0/seg48/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                            <joint name="blade0/seg48/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                            <joint name="blade0/seg48/lag" stiffness="64"/>
                                                                                                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                            <body name="blade0/seg49" pos="0.015625 0 0">
                                                                                                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                              <joint name="blade0/seg49/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                              <joint name="blade0/seg49/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                              <joint name="blade0/seg49/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                              <joint name="blade0/seg49/lag" stiffness="64"/>
                                                                                                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                              <body name="blade0/seg50" pos="0.015625 0 0">
                                                                                                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                <joint name="blade0/seg50/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                <joint name="blade0/seg50/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                <joint name="blade0/seg50/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                <joint name="blade0/seg50/lag" stiffness="64"/>
                                                                                                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                <body name="blade0/seg51" pos="0.015625 0 0">
                                                                                                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                  <joint name="blade0/seg51/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                  <joint name="blade0/seg51/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                  <joint name="blade0/seg51/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                  <joint name="blade0/seg51/lag" stiffness="64"/>
                                                                                                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                  <body name="blade0/seg52" pos="0.015625 0 0">
                                                                                                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                    <joint name="blade0/seg52/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                    <joint name="blade0/seg52/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                    <joint name="blade0/seg52/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                    <joint name="blade0/seg52/lag" stiffness="64"/>
                                                                                                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                    <body name="blade0/seg53" pos="0.015625 0 0">
                                                                                                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                      <joint name="blade0/seg53/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                      <joint name="blade0/seg53/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                      <joint name="blade0/seg53/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                      <joint name="blade0/seg53/lag" stiffness="64"/>
                                                                                                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                      <body name="blade0/seg54" pos="0.015625 0 0">
                                                                                                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                        <joint name="blade0/seg54/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                        <joint name="blade0/seg54/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                        <joint name="blade0/seg54/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                        <joint name="blade0/seg54/lag" stiffness="64"/>
                                                                                                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                        <body name="blade0/seg55" pos="0.015625 0 0">
                                                                                                                          <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                          <joint name="blade0/seg55/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                          <joint name="blade0/seg55/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                          <joint name="blade0/seg55/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                          <joint name="blade0/seg55/lag" stiffness="64"/>
                                                                                                                          <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                          <body name="blade0/seg56" pos="0.015625 0 0">
                                                                                                                            <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                            <joint name="blade0/seg56/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                            <joint name="blade0/seg56/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                            <joint name="blade0/seg56/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                            <joint name="blade0/seg56/lag" stiffness="64"/>
                                                                                                                            <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                            <body name="blade0/seg57" pos="0.015625 0 0">
                                                                                                                              <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                              <joint name="blade0/seg57/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                              <joint name="blade0/seg57/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                              <joint name="blade0/seg57/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                              <joint name="blade0/seg57/lag" stiffness="64"/>
                                                                                                                              <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                              <body name="blade0/seg58" pos="0.015625 0 0">
                                                                                                                                <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                                <joint name="blade0/seg58/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                                <joint name="blade0/seg58/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                                <joint name="blade0/seg58/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                                <joint name="blade0/seg58/lag" stiffness="64"/>
                                                                                                                                <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                                <body name="blade0/seg59" pos="0.015625 0 0">
                                                                                                                                  <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                                  <joint name="blade0/seg59/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                                  <joint name="blade0/seg59/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                                  <joint name="blade0/seg59/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                                  <joint name="blade0/seg59/lag" stiffness="64"/>
                                                                                                                                  <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                                  <body name="blade0/seg60" pos="0.015625 0 0">
                                                                                                                                    <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                                    <joint name="blade0/seg60/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                                    <joint name="blade0/seg60/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                                    <joint name="blade0/seg60/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                                    <joint name="blade0/seg60/lag" stiffness="64"/>
                                                                                                                                    <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                                    <body name="blade0/seg61" pos="0.015625 0 0">
                                                                                                                                      <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                                      <joint name="blade0/seg61/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                                      <joint name="blade0/seg61/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                                      <joint name="blade0/seg61/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                                      <joint name="blade0/seg61/lag" stiffness="64"/>
                                                                                                                                      <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                                      <body name="blade0/seg62" pos="0.015625 0 0">
                                                                                                                                        <inertial pos="0.0078125 0 0" mass="0.015625" diaginertia="3.125e-06 1.88039e-06 1.88039e-06"/>
                                                                                                                                        <joint name="blade0/seg62/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                                        <joint name="blade0/seg62/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                                        <joint name="blade0/seg62/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                                        <joint name="blade0/seg62/lag" stiffness="64"/>
                                                                                                                                        <geom size="0.0078125 0.05 0.01" pos="0.0078125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                                        <body name="blade0/seg63" pos="0.015625 0 0">
                                                                                                                                          <inertial pos="0.00390625 0 0" mass="0.0078125" diaginertia="1.5625e-06 8.20986e-07 8.20986e-07"/>
                                                                                                                                          <joint name="blade0/seg63/axial" type="slide" stiffness="64000000" axis="1 0 0"/>
                                                                                                                                          <joint name="blade0/seg63/torsion" stiffness="64" axis="1 0 0"/>
                                                                                                                                          <joint name="blade0/seg63/flap" stiffness="64" axis="0 -1 0"/>
                                                                                                                                          <joint name="blade0/seg63/lag" stiffness="64"/>
                                                                                                                                          <geom size="0.00390625 0.05 0.01" pos="0.00390625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                                          <site name="blade0/tip" size="0.01" pos="0.0078125 0 0"/>
                                                                                                                                        </body>
                                                                                                                                      </body>
                                                                                                                                    </body>
                                                                                                                                  </body>
                                                                                                                                </body>
                                                                                                                              </body>
                                                                                                                            </body>
                                                                                                                          </body>
                                                                                                                        </body>
                                                                                                                      </body>
                                                                                                                    </body>
                                                                                                                  </body>
                                                                                                                </body>
                                                                                                              </body>
                                                                                                            </body>
                                                                                                          </body>
                                                                                                        </body>
                                                                                                      </body>
                                                                                                    </body>
                                                                                                  </body>
                                                                                                </body>
                                                                                              </body>
                                                                                            </body>
                                                                                          </body>
                                                                                        </body>
                                                                                      </body>
                                                                                    </body>
                                                                                  </body>
                                                                                </body>
                                                                              </body>
                                                                            </body>
                                                                          </body>
                                                                        </body>
                                                                      </body>
                                                                    </body>
                                                                  </body>
                                                                </body>
                                                              </body>
                                                            </body>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </frame>
    </body>
  </worldbody>

  <actuator>
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="2e+10" biasprm="0 0 -2e+10"/>
  </actuator>
</mujoco>
