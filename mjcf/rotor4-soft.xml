<mujoco model="rotor4-soft">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="1.23395e-05" gravity="0 0 0"/>

  <statistic extent="8" center="0 0 0"/>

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
    <geom name="floor" size="16 16 0.1" pos="0 0 -4" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 24"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="1000000000"/>
      <body name="hub">
        <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
        <joint name="hub/x" type="slide" stiffness="141289" axis="1 0 0"/>
        <joint name="hub/y" type="slide" stiffness="141289" axis="0 1 0"/>
        <joint name="hub/z" type="slide" stiffness="317899"/>
        <joint name="hub/rx" stiffness="6.02937e+06" axis="1 0 0"/>
        <joint name="hub/ry" stiffness="6.02937e+06" axis="0 1 0"/>
        <joint name="hub/rz" stiffness="1.88414e+07"/>
        <geom name="hub" size="0.4" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
        <frame name="blade0">
          <body name="blade0/root">
            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
            <geom name="blade0/root" size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
            <body name="blade0/seg00" pos="0.125 0 0">
              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
              <joint name="blade0/seg00/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
              <joint name="blade0/seg00/torsion" stiffness="755890" axis="1 0 0"/>
              <joint name="blade0/seg00/flap" stiffness="597750" axis="0 -1 0"/>
              <joint name="blade0/seg00/lag" stiffness="9.564e+06"/>
              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
              <body name="blade0/seg01" pos="0.25 0 0">
                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                <joint name="blade0/seg01/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                <joint name="blade0/seg01/torsion" stiffness="755890" axis="1 0 0"/>
                <joint name="blade0/seg01/flap" stiffness="597750" axis="0 -1 0"/>
                <joint name="blade0/seg01/lag" stiffness="9.564e+06"/>
                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                <body name="blade0/seg02" pos="0.25 0 0">
                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                  <joint name="blade0/seg02/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                  <joint name="blade0/seg02/torsion" stiffness="755890" axis="1 0 0"/>
                  <joint name="blade0/seg02/flap" stiffness="597750" axis="0 -1 0"/>
                  <joint name="blade0/seg02/lag" stiffness="9.564e+06"/>
                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                  <body name="blade0/seg03" pos="0.25 0 0">
                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                    <joint name="blade0/seg03/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                    <joint name="blade0/seg03/torsion" stiffness="755890" axis="1 0 0"/>
                    <joint name="blade0/seg03/flap" stiffness="597750" axis="0 -1 0"/>
                    <joint name="blade0/seg03/lag" stiffness="9.564e+06"/>
                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                    <body name="blade0/seg04" pos="0.25 0 0">
                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                      <joint name="blade0/seg04/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                      <joint name="blade0/seg04/torsion" stiffness="755890" axis="1 0 0"/>
                      <joint name="blade0/seg04/flap" stiffness="597750" axis="0 -1 0"/>
                      <joint name="blade0/seg04/lag" stiffness="9.564e+06"/>
                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                      <body name="blade0/seg05" pos="0.25 0 0">
                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                        <joint name="blade0/seg05/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                        <joint name="blade0/seg05/torsion" stiffness="755890" axis="1 0 0"/>
                        <joint name="blade0/seg05/flap" stiffness="597750" axis="0 -1 0"/>
                        <joint name="blade0/seg05/lag" stiffness="9.564e+06"/>
                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                        <body name="blade0/seg06" pos="0.25 0 0">
                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                          <joint name="blade0/seg06/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                          <joint name="blade0/seg06/torsion" stiffness="755890" axis="1 0 0"/>
                          <joint name="blade0/seg06/flap" stiffness="597750" axis="0 -1 0"/>
                          <joint name="blade0/seg06/lag" stiffness="9.564e+06"/>
                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                          <body name="blade0/seg07" pos="0.25 0 0">
                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                            <joint name="blade0/seg07/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                            <joint name="blade0/seg07/torsion" stiffness="755890" axis="1 0 0"/>
                            <joint name="blade0/seg07/flap" stiffness="597750" axis="0 -1 0"/>
                            <joint name="blade0/seg07/lag" stiffness="9.564e+06"/>
                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                            <body name="blade0/seg08" pos="0.25 0 0">
                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                              <joint name="blade0/seg08/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                              <joint name="blade0/seg08/torsion" stiffness="755890" axis="1 0 0"/>
                              <joint name="blade0/seg08/flap" stiffness="597750" axis="0 -1 0"/>
                              <joint name="blade0/seg08/lag" stiffness="9.564e+06"/>
                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                              <body name="blade0/seg09" pos="0.25 0 0">
                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                <joint name="blade0/seg09/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                <joint name="blade0/seg09/torsion" stiffness="755890" axis="1 0 0"/>
                                <joint name="blade0/seg09/flap" stiffness="597750" axis="0 -1 0"/>
                                <joint name="blade0/seg09/lag" stiffness="9.564e+06"/>
                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                <body name="blade0/seg10" pos="0.25 0 0">
                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                  <joint name="blade0/seg10/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                  <joint name="blade0/seg10/torsion" stiffness="755890" axis="1 0 0"/>
                                  <joint name="blade0/seg10/flap" stiffness="597750" axis="0 -1 0"/>
                                  <joint name="blade0/seg10/lag" stiffness="9.564e+06"/>
                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                  <body name="blade0/seg11" pos="0.25 0 0">
                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                    <joint name="blade0/seg11/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                    <joint name="blade0/seg11/torsion" stiffness="755890" axis="1 0 0"/>
                                    <joint name="blade0/seg11/flap" stiffness="597750" axis="0 -1 0"/>
                                    <joint name="blade0/seg11/lag" stiffness="9.564e+06"/>
                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                    <body name="blade0/seg12" pos="0.25 0 0">
                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                      <joint name="blade0/seg12/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                      <joint name="blade0/seg12/torsion" stiffness="755890" axis="1 0 0"/>
                                      <joint name="blade0/seg12/flap" stiffness="597750" axis="0 -1 0"/>
                                      <joint name="blade0/seg12/lag" stiffness="9.564e+06"/>
                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                      <body name="blade0/seg13" pos="0.25 0 0">
                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                        <joint name="blade0/seg13/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                        <joint name="blade0/seg13/torsion" stiffness="755890" axis="1 0 0"/>
                                        <joint name="blade0/seg13/flap" stiffness="597750" axis="0 -1 0"/>
                                        <joint name="blade0/seg13/lag" stiffness="9.564e+06"/>
                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                        <body name="blade0/seg14" pos="0.25 0 0">
                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                          <joint name="blade0/seg14/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                          <joint name="blade0/seg14/torsion" stiffness="755890" axis="1 0 0"/>
                                          <joint name="blade0/seg14/flap" stiffness="597750" axis="0 -1 0"/>
                                          <joint name="blade0/seg14/lag" stiffness="9.564e+06"/>
                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                          <body name="blade0/seg15" pos="0.25 0 0">
                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                            <joint name="blade0/seg15/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                            <joint name="blade0/seg15/torsion" stiffness="755890" axis="1 0 0"/>
                                            <joint name="blade0/seg15/flap" stiffness="597750" axis="0 -1 0"/>
                                            <joint name="blade0/seg15/lag" stiffness="9.564e+06"/>
                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                            <body name="blade0/seg16" pos="0.25 0 0">
                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                              <joint name="blade0/seg16/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                              <joint name="blade0/seg16/torsion" stiffness="755890" axis="1 0 0"/>
                                              <joint name="blade0/seg16/flap" stiffness="597750" axis="0 -1 0"/>
                                              <joint name="blade0/seg16/lag" stiffness="9.564e+06"/>
                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                              <body name="blade0/seg17" pos="0.25 0 0">
                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                <joint name="blade0/seg17/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                <joint name="blade0/seg17/torsion" stiffness="755890" axis="1 0 0"/>
                                                <joint name="blade0/seg17/flap" stiffness="597750" axis="0 -1 0"/>
                                                <joint name="blade0/seg17/lag" stiffness="9.564e+06"/>
                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                <body name="blade0/seg18" pos="0.25 0 0">
                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                  <joint name="blade0/seg18/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                  <joint name="blade0/seg18/torsion" stiffness="755890" axis="1 0 0"/>
                                                  <joint name="blade0/seg18/flap" stiffness="597750" axis="0 -1 0"/>
                                                  <joint name="blade0/seg18/lag" stiffness="9.564e+06"/>
                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                  <body name="blade0/seg19" pos="0.25 0 0">
                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                    <joint name="blade0/seg19/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                    <joint name="blade0/seg19/torsion" stiffness="755890" axis="1 0 0"/>
                                                    <joint name="blade0/seg19/flap" stiffness="597750" axis="0 -1 0"/>
                                                    <joint name="blade0/seg19/lag" stiffness="9.564e+06"/>
                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                    <body name="blade0/seg20" pos="0.25 0 0">
                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                      <joint name="blade0/seg20/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                      <joint name="blade0/seg20/torsion" stiffness="755890" axis="1 0 0"/>
                                                      <joint name="blade0/seg20/flap" stiffness="597750" axis="0 -1 0"/>
                                                      <joint name="blade0/seg20/lag" stiffness="9.564e+06"/>
                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                      <body name="blade0/seg21" pos="0.25 0 0">
                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                        <joint name="blade0/seg21/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                        <joint name="blade0/seg21/torsion" stiffness="755890" axis="1 0 0"/>
                                                        <joint name="blade0/seg21/flap" stiffness="597750" axis="0 -1 0"/>
                                                        <joint name="blade0/seg21/lag" stiffness="9.564e+06"/>
                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                        <body name="blade0/seg22" pos="0.25 0 0">
                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                          <joint name="blade0/seg22/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                          <joint name="blade0/seg22/torsion" stiffness="755890" axis="1 0 0"/>
                                                          <joint name="blade0/seg22/flap" stiffness="597750" axis="0 -1 0"/>
                                                          <joint name="blade0/seg22/lag" stiffness="9.564e+06"/>
                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                          <body name="blade0/seg23" pos="0.25 0 0">
                                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                            <joint name="blade0/seg23/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                            <joint name="blade0/seg23/torsion" stiffness="755890" axis="1 0 0"/>
                                                            <joint name="blade0/seg23/flap" stiffness="597750" axis="0 -1 0"/>
                                                            <joint name="blade0/seg23/lag" stiffness="9.564e+06"/>
                                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                            <body name="blade0/seg24" pos="0.25 0 0">
                                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                              <joint name="blade0/seg24/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                              <joint name="blade0/seg24/torsion" stiffness="755890" axis="1 0 0"/>
                                                              <joint name="blade0/seg24/flap" stiffness="597750" axis="0 -1 0"/>
                                                              <joint name="blade0/seg24/lag" stiffness="9.564e+06"/>
                                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                              <body name="blade0/seg25" pos="0.25 0 0">
                                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                <joint name="blade0/seg25/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                <joint name="blade0/seg25/torsion" stiffness="755890" axis="1 0 0"/>
                                                                <joint name="blade0/seg25/flap" stiffness="597750" axis="0 -1 0"/>
                                                                <joint name="blade0/seg25/lag" stiffness="9.564e+06"/>
                                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                <body name="blade0/seg26" pos="0.25 0 0">
                                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                  <joint name="blade0/seg26/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                  <joint name="blade0/seg26/torsion" stiffness="755890" axis="1 0 0"/>
                                                                  <joint name="blade0/seg26/flap" stiffness="597750" axis="0 -1 0"/>
                                                                  <joint name="blade0/seg26/lag" stiffness="9.564e+06"/>
                                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                  <body name="blade0/seg27" pos="0.25 0 0">
                                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                    <joint name="blade0/seg27/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                    <joint name="blade0/seg27/torsion" stiffness="755890" axis="1 0 0"/>
                                                                    <joint name="blade0/seg27/flap" stiffness="597750" axis="0 -1 0"/>
                                                                    <joint name="blade0/seg27/lag" stiffness="9.564e+06"/>
                                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                    <body name="blade0/seg28" pos="0.25 0 0">
                                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                      <joint name="blade0/seg28/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                      <joint name="blade0/seg28/torsion" stiffness="755890" axis="1 0 0"/>
                                                                      <joint name="blade0/seg28/flap" stiffness="597750" axis="0 -1 0"/>
                                                                      <joint name="blade0/seg28/lag" stiffness="9.564e+06"/>
                                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                      <body name="blade0/seg29" pos="0.25 0 0">
                                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                        <joint name="blade0/seg29/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                        <joint name="blade0/seg29/torsion" stiffness="755890" axis="1 0 0"/>
                                                                        <joint name="blade0/seg29/flap" stiffness="597750" axis="0 -1 0"/>
                                                                        <joint name="blade0/seg29/lag" stiffness="9.564e+06"/>
                                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                        <body name="blade0/seg30" pos="0.25 0 0">
                                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                          <joint name="blade0/seg30/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                          <joint name="blade0/seg30/torsion" stiffness="755890" axis="1 0 0"/>
                                                                          <joint name="blade0/seg30/flap" stiffness="597750" axis="0 -1 0"/>
                                                                          <joint name="blade0/seg30/lag" stiffness="9.564e+06"/>
                                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                          <body name="blade0/seg31" pos="0.25 0 0">
                                                                            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
                                                                            <joint name="blade0/seg31/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                            <joint name="blade0/seg31/torsion" stiffness="755890" axis="1 0 0"/>
                                                                            <joint name="blade0/seg31/flap" stiffness="597750" axis="0 -1 0"/>
                                                                            <joint name="blade0/seg31/lag" stiffness="9.564e+06"/>
                                                                            <geom size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                            <site name="blade0/tip" size="0.01" pos="0.125 0 0"/>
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
        <frame name="blade1" quat="0.7071067811865476 0 0 0.7071067811865475">
          <body name="blade1/root">
            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
            <geom name="blade1/root" size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
            <body name="blade1/seg00" pos="0.125 0 0">
              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
              <joint name="blade1/seg00/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
              <joint name="blade1/seg00/torsion" stiffness="755890" axis="1 0 0"/>
              <joint name="blade1/seg00/flap" stiffness="597750" axis="0 -1 0"/>
              <joint name="blade1/seg00/lag" stiffness="9.564e+06"/>
              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
              <body name="blade1/seg01" pos="0.25 0 0">
                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                <joint name="blade1/seg01/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                <joint name="blade1/seg01/torsion" stiffness="755890" axis="1 0 0"/>
                <joint name="blade1/seg01/flap" stiffness="597750" axis="0 -1 0"/>
                <joint name="blade1/seg01/lag" stiffness="9.564e+06"/>
                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                <body name="blade1/seg02" pos="0.25 0 0">
                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                  <joint name="blade1/seg02/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                  <joint name="blade1/seg02/torsion" stiffness="755890" axis="1 0 0"/>
                  <joint name="blade1/seg02/flap" stiffness="597750" axis="0 -1 0"/>
                  <joint name="blade1/seg02/lag" stiffness="9.564e+06"/>
                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                  <body name="blade1/seg03" pos="0.25 0 0">
                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                    <joint name="blade1/seg03/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                    <joint name="blade1/seg03/torsion" stiffness="755890" axis="1 0 0"/>
                    <joint name="blade1/seg03/flap" stiffness="597750" axis="0 -1 0"/>
                    <joint name="blade1/seg03/lag" stiffness="9.564e+06"/>
                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                    <body name="blade1/seg04" pos="0.25 0 0">
                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                      <joint name="blade1/seg04/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                      <joint name="blade1/seg04/torsion" stiffness="755890" axis="1 0 0"/>
                      <joint name="blade1/seg04/flap" stiffness="597750" axis="0 -1 0"/>
                      <joint name="blade1/seg04/lag" stiffness="9.564e+06"/>
                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                      <body name="blade1/seg05" pos="0.25 0 0">
                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                        <joint name="blade1/seg05/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                        <joint name="blade1/seg05/torsion" stiffness="755890" axis="1 0 0"/>
                        <joint name="blade1/seg05/flap" stiffness="597750" axis="0 -1 0"/>
                        <joint name="blade1/seg05/lag" stiffness="9.564e+06"/>
                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                        <body name="blade1/seg06" pos="0.25 0 0">
                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                          <joint name="blade1/seg06/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                          <joint name="blade1/seg06/torsion" stiffness="755890" axis="1 0 0"/>
                          <joint name="blade1/seg06/flap" stiffness="597750" axis="0 -1 0"/>
                          <joint name="blade1/seg06/lag" stiffness="9.564e+06"/>
                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                          <body name="blade1/seg07" pos="0.25 0 0">
                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                            <joint name="blade1/seg07/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                            <joint name="blade1/seg07/torsion" stiffness="755890" axis="1 0 0"/>
                            <joint name="blade1/seg07/flap" stiffness="597750" axis="0 -1 0"/>
                            <joint name="blade1/seg07/lag" stiffness="9.564e+06"/>
                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                            <body name="blade1/seg08" pos="0.25 0 0">
                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                              <joint name="blade1/seg08/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                              <joint name="blade1/seg08/torsion" stiffness="755890" axis="1 0 0"/>
                              <joint name="blade1/seg08/flap" stiffness="597750" axis="0 -1 0"/>
                              <joint name="blade1/seg08/lag" stiffness="9.564e+06"/>
                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                              <body name="blade1/seg09" pos="0.25 0 0">
                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                <joint name="blade1/seg09/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                <joint name="blade1/seg09/torsion" stiffness="755890" axis="1 0 0"/>
                                <joint name="blade1/seg09/flap" stiffness="597750" axis="0 -1 0"/>
                                <joint name="blade1/seg09/lag" stiffness="9.564e+06"/>
                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                <body name="blade1/seg10" pos="0.25 0 0">
                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                  <joint name="blade1/seg10/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                  <joint name="blade1/seg10/torsion" stiffness="755890" axis="1 0 0"/>
                                  <joint name="blade1/seg10/flap" stiffness="597750" axis="0 -1 0"/>
                                  <joint name="blade1/seg10/lag" stiffness="9.564e+06"/>
                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                  <body name="blade1/seg11" pos="0.25 0 0">
                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                    <joint name="blade1/seg11/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                    <joint name="blade1/seg11/torsion" stiffness="755890" axis="1 0 0"/>
                                    <joint name="blade1/seg11/flap" stiffness="597750" axis="0 -1 0"/>
                                    <joint name="blade1/seg11/lag" stiffness="9.564e+06"/>
                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                    <body name="blade1/seg12" pos="0.25 0 0">
                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                      <joint name="blade1/seg12/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                      <joint name="blade1/seg12/torsion" stiffness="755890" axis="1 0 0"/>
                                      <joint name="blade1/seg12/flap" stiffness="597750" axis="0 -1 0"/>
                                      <joint name="blade1/seg12/lag" stiffness="9.564e+06"/>
                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                      <body name="blade1/seg13" pos="0.25 0 0">
                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                        <joint name="blade1/seg13/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                        <joint name="blade1/seg13/torsion" stiffness="755890" axis="1 0 0"/>
                                        <joint name="blade1/seg13/flap" stiffness="597750" axis="0 -1 0"/>
                                        <joint name="blade1/seg13/lag" stiffness="9.564e+06"/>
                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                        <body name="blade1/seg14" pos="0.25 0 0">
                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                          <joint name="blade1/seg14/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                          <joint name="blade1/seg14/torsion" stiffness="755890" axis="1 0 0"/>
                                          <joint name="blade1/seg14/flap" stiffness="597750" axis="0 -1 0"/>
                                          <joint name="blade1/seg14/lag" stiffness="9.564e+06"/>
                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                          <body name="blade1/seg15" pos="0.25 0 0">
                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                            <joint name="blade1/seg15/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                            <joint name="blade1/seg15/torsion" stiffness="755890" axis="1 0 0"/>
                                            <joint name="blade1/seg15/flap" stiffness="597750" axis="0 -1 0"/>
                                            <joint name="blade1/seg15/lag" stiffness="9.564e+06"/>
                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                            <body name="blade1/seg16" pos="0.25 0 0">
                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                              <joint name="blade1/seg16/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                              <joint name="blade1/seg16/torsion" stiffness="755890" axis="1 0 0"/>
                                              <joint name="blade1/seg16/flap" stiffness="597750" axis="0 -1 0"/>
                                              <joint name="blade1/seg16/lag" stiffness="9.564e+06"/>
                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                              <body name="blade1/seg17" pos="0.25 0 0">
                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                <joint name="blade1/seg17/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                <joint name="blade1/seg17/torsion" stiffness="755890" axis="1 0 0"/>
                                                <joint name="blade1/seg17/flap" stiffness="597750" axis="0 -1 0"/>
                                                <joint name="blade1/seg17/lag" stiffness="9.564e+06"/>
                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                <body name="blade1/seg18" pos="0.25 0 0">
                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                  <joint name="blade1/seg18/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                  <joint name="blade1/seg18/torsion" stiffness="755890" axis="1 0 0"/>
                                                  <joint name="blade1/seg18/flap" stiffness="597750" axis="0 -1 0"/>
                                                  <joint name="blade1/seg18/lag" stiffness="9.564e+06"/>
                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                  <body name="blade1/seg19" pos="0.25 0 0">
                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                    <joint name="blade1/seg19/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                    <joint name="blade1/seg19/torsion" stiffness="755890" axis="1 0 0"/>
                                                    <joint name="blade1/seg19/flap" stiffness="597750" axis="0 -1 0"/>
                                                    <joint name="blade1/seg19/lag" stiffness="9.564e+06"/>
                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                    <body name="blade1/seg20" pos="0.25 0 0">
                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                      <joint name="blade1/seg20/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                      <joint name="blade1/seg20/torsion" stiffness="755890" axis="1 0 0"/>
                                                      <joint name="blade1/seg20/flap" stiffness="597750" axis="0 -1 0"/>
                                                      <joint name="blade1/seg20/lag" stiffness="9.564e+06"/>
                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                      <body name="blade1/seg21" pos="0.25 0 0">
                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                        <joint name="blade1/seg21/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                        <joint name="blade1/seg21/torsion" stiffness="755890" axis="1 0 0"/>
                                                        <joint name="blade1/seg21/flap" stiffness="597750" axis="0 -1 0"/>
                                                        <joint name="blade1/seg21/lag" stiffness="9.564e+06"/>
                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                        <body name="blade1/seg22" pos="0.25 0 0">
                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                          <joint name="blade1/seg22/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                          <joint name="blade1/seg22/torsion" stiffness="755890" axis="1 0 0"/>
                                                          <joint name="blade1/seg22/flap" stiffness="597750" axis="0 -1 0"/>
                                                          <joint name="blade1/seg22/lag" stiffness="9.564e+06"/>
                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                          <body name="blade1/seg23" pos="0.25 0 0">
                                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                            <joint name="blade1/seg23/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                            <joint name="blade1/seg23/torsion" stiffness="755890" axis="1 0 0"/>
                                                            <joint name="blade1/seg23/flap" stiffness="597750" axis="0 -1 0"/>
                                                            <joint name="blade1/seg23/lag" stiffness="9.564e+06"/>
                                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                            <body name="blade1/seg24" pos="0.25 0 0">
                                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                              <joint name="blade1/seg24/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                              <joint name="blade1/seg24/torsion" stiffness="755890" axis="1 0 0"/>
                                                              <joint name="blade1/seg24/flap" stiffness="597750" axis="0 -1 0"/>
                                                              <joint name="blade1/seg24/lag" stiffness="9.564e+06"/>
                                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                              <body name="blade1/seg25" pos="0.25 0 0">
                                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                <joint name="blade1/seg25/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                <joint name="blade1/seg25/torsion" stiffness="755890" axis="1 0 0"/>
                                                                <joint name="blade1/seg25/flap" stiffness="597750" axis="0 -1 0"/>
                                                                <joint name="blade1/seg25/lag" stiffness="9.564e+06"/>
                                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                <body name="blade1/seg26" pos="0.25 0 0">
                                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                  <joint name="blade1/seg26/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                  <joint name="blade1/seg26/torsion" stiffness="755890" axis="1 0 0"/>
                                                                  <joint name="blade1/seg26/flap" stiffness="597750" axis="0 -1 0"/>
                                                                  <joint name="blade1/seg26/lag" stiffness="9.564e+06"/>
                                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                  <body name="blade1/seg27" pos="0.25 0 0">
                                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                    <joint name="blade1/seg27/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                    <joint name="blade1/seg27/torsion" stiffness="755890" axis="1 0 0"/>
                                                                    <joint name="blade1/seg27/flap" stiffness="597750" axis="0 -1 0"/>
                                                                    <joint name="blade1/seg27/lag" stiffness="9.564e+06"/>
                                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                    <body name="blade1/seg28" pos="0.25 0 0">
                                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                      <joint name="blade1/seg28/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                      <joint name="blade1/seg28/torsion" stiffness="755890" axis="1 0 0"/>
                                                                      <joint name="blade1/seg28/flap" stiffness="597750" axis="0 -1 0"/>
                                                                      <joint name="blade1/seg28/lag" stiffness="9.564e+06"/>
                                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                      <body name="blade1/seg29" pos="0.25 0 0">
                                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                        <joint name="blade1/seg29/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                        <joint name="blade1/seg29/torsion" stiffness="755890" axis="1 0 0"/>
                                                                        <joint name="blade1/seg29/flap" stiffness="597750" axis="0 -1 0"/>
                                                                        <joint name="blade1/seg29/lag" stiffness="9.564e+06"/>
                                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                        <body name="blade1/seg30" pos="0.25 0 0">
                                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                          <joint name="blade1/seg30/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                          <joint name="blade1/seg30/torsion" stiffness="755890" axis="1 0 0"/>
                                                                          <joint name="blade1/seg30/flap" stiffness="597750" axis="0 -1 0"/>
                                                                          <joint name="blade1/seg30/lag" stiffness="9.564e+06"/>
                                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                          <body name="blade1/seg31" pos="0.25 0 0">
                                                                            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
                                                                            <joint name="blade1/seg31/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                            <joint name="blade1/seg31/torsion" stiffness="755890" axis="1 0 0"/>
                                                                            <joint name="blade1/seg31/flap" stiffness="597750" axis="0 -1 0"/>
                                                                            <joint name="blade1/seg31/lag" stiffness="9.564e+06"/>
                                                                            <geom size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                            <site name="blade1/tip" size="0.01" pos="0.125 0 0"/>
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
        <frame name="blade2" quat="0 0 0 1">
          <body name="blade2/root">
            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
            <geom name="blade2/root" size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
            <body name="blade2/seg00" pos="0.125 0 0">
              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
              <joint name="blade2/seg00/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
              <joint name="blade2/seg00/torsion" stiffness="755890" axis="1 0 0"/>
              <joint name="blade2/seg00/flap" stiffness="597750" axis="0 -1 0"/>
              <joint name="blade2/seg00/lag" stiffness="9.564e+06"/>
              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
              <body name="blade2/seg01" pos="0.25 0 0">
                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                <joint name="blade2/seg01/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                <joint name="blade2/seg01/torsion" stiffness="755890" axis="1 0 0"/>
                <joint name="blade2/seg01/flap" stiffness="597750" axis="0 -1 0"/>
                <joint name="blade2/seg01/lag" stiffness="9.564e+06"/>
                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                <body name="blade2/seg02" pos="0.25 0 0">
                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                  <joint name="blade2/seg02/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                  <joint name="blade2/seg02/torsion" stiffness="755890" axis="1 0 0"/>
                  <joint name="blade2/seg02/flap" stiffness="597750" axis="0 -1 0"/>
                  <joint name="blade2/seg02/lag" stiffness="9.564e+06"/>
                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                  <body name="blade2/seg03" pos="0.25 0 0">
                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                    <joint name="blade2/seg03/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                    <joint name="blade2/seg03/torsion" stiffness="755890" axis="1 0 0"/>
                    <joint name="blade2/seg03/flap" stiffness="597750" axis="0 -1 0"/>
                    <joint name="blade2/seg03/lag" stiffness="9.564e+06"/>
                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                    <body name="blade2/seg04" pos="0.25 0 0">
                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                      <joint name="blade2/seg04/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                      <joint name="blade2/seg04/torsion" stiffness="755890" axis="1 0 0"/>
                      <joint name="blade2/seg04/flap" stiffness="597750" axis="0 -1 0"/>
                      <joint name="blade2/seg04/lag" stiffness="9.564e+06"/>
                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                      <body name="blade2/seg05" pos="0.25 0 0">
                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                        <joint name="blade2/seg05/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                        <joint name="blade2/seg05/torsion" stiffness="755890" axis="1 0 0"/>
                        <joint name="blade2/seg05/flap" stiffness="597750" axis="0 -1 0"/>
                        <joint name="blade2/seg05/lag" stiffness="9.564e+06"/>
                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                        <body name="blade2/seg06" pos="0.25 0 0">
                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                          <joint name="blade2/seg06/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                          <joint name="blade2/seg06/torsion" stiffness="755890" axis="1 0 0"/>
                          <joint name="blade2/seg06/flap" stiffness="597750" axis="0 -1 0"/>
                          <joint name="blade2/seg06/lag" stiffness="9.564e+06"/>
                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                          <body name="blade2/seg07" pos="0.25 0 0">
                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                            <joint name="blade2/seg07/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                            <joint name="blade2/seg07/torsion" stiffness="755890" axis="1 0 0"/>
                            <joint name="blade2/seg07/flap" stiffness="597750" axis="0 -1 0"/>
                            <joint name="blade2/seg07/lag" stiffness="9.564e+06"/>
                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                            <body name="blade2/seg08" pos="0.25 0 0">
                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                              <joint name="blade2/seg08/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                              <joint name="blade2/seg08/torsion" stiffness="755890" axis="1 0 0"/>
                              <joint name="blade2/seg08/flap" stiffness="597750" axis="0 -1 0"/>
                              <joint name="blade2/seg08/lag" stiffness="9.564e+06"/>
                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                              <body name="blade2/seg09" pos="0.25 0 0">
                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                <joint name="blade2/seg09/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                <joint name="blade2/seg09/torsion" stiffness="755890" axis="1 0 0"/>
                                <joint name="blade2/seg09/flap" stiffness="597750" axis="0 -1 0"/>
                                <joint name="blade2/seg09/lag" stiffness="9.564e+06"/>
                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                <body name="blade2/seg10" pos="0.25 0 0">
                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                  <joint name="blade2/seg10/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                  <joint name="blade2/seg10/torsion" stiffness="755890" axis="1 0 0"/>
                                  <joint name="blade2/seg10/flap" stiffness="597750" axis="0 -1 0"/>
                                  <joint name="blade2/seg10/lag" stiffness="9.564e+06"/>
                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                  <body name="blade2/seg11" pos="0.25 0 0">
                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                    <joint name="blade2/seg11/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                    <joint name="blade2/seg11/torsion" stiffness="755890" axis="1 0 0"/>
                                    <joint name="blade2/seg11/flap" stiffness="597750" axis="0 -1 0"/>
                                    <joint name="blade2/seg11/lag" stiffness="9.564e+06"/>
                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                    <body name="blade2/seg12" pos="0.25 0 0">
                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                      <joint name="blade2/seg12/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                      <joint name="blade2/seg12/torsion" stiffness="755890" axis="1 0 0"/>
                                      <joint name="blade2/seg12/flap" stiffness="597750" axis="0 -1 0"/>
                                      <joint name="blade2/seg12/lag" stiffness="9.564e+06"/>
                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                      <body name="blade2/seg13" pos="0.25 0 0">
                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                        <joint name="blade2/seg13/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                        <joint name="blade2/seg13/torsion" stiffness="755890" axis="1 0 0"/>
                                        <joint name="blade2/seg13/flap" stiffness="597750" axis="0 -1 0"/>
                                        <joint name="blade2/seg13/lag" stiffness="9.564e+06"/>
                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                        <body name="blade2/seg14" pos="0.25 0 0">
                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                          <joint name="blade2/seg14/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                          <joint name="blade2/seg14/torsion" stiffness="755890" axis="1 0 0"/>
                                          <joint name="blade2/seg14/flap" stiffness="597750" axis="0 -1 0"/>
                                          <joint name="blade2/seg14/lag" stiffness="9.564e+06"/>
                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                          <body name="blade2/seg15" pos="0.25 0 0">
                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                            <joint name="blade2/seg15/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                            <joint name="blade2/seg15/torsion" stiffness="755890" axis="1 0 0"/>
                                            <joint name="blade2/seg15/flap" stiffness="597750" axis="0 -1 0"/>
                                            <joint name="blade2/seg15/lag" stiffness="9.564e+06"/>
                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                            <body name="blade2/seg16" pos="0.25 0 0">
                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                              <joint name="blade2/seg16/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                              <joint name="blade2/seg16/torsion" stiffness="755890" axis="1 0 0"/>
                                              <joint name="blade2/seg16/flap" stiffness="597750" axis="0 -1 0"/>
                                              <joint name="blade2/seg16/lag" stiffness="9.564e+06"/>
                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                              <body name="blade2/seg17" pos="0.25 0 0">
                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                <joint name="blade2/seg17/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                <joint name="blade2/seg17/torsion" stiffness="755890" axis="1 0 0"/>
                                                <joint name="blade2/seg17/flap" stiffness="597750" axis="0 -1 0"/>
                                                <joint name="blade2/seg17/lag" stiffness="9.564e+06"/>
                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                <body name="blade2/seg18" pos="0.25 0 0">
                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                  <joint name="blade2/seg18/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                  <joint name="blade2/seg18/torsion" stiffness="755890" axis="1 0 0"/>
                                                  <joint name="blade2/seg18/flap" stiffness="597750" axis="0 -1 0"/>
                                                  <joint name="blade2/seg18/lag" stiffness="9.564e+06"/>
                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                  <body name="blade2/seg19" pos="0.25 0 0">
                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                    <joint name="blade2/seg19/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                    <joint name="blade2/seg19/torsion" stiffness="755890" axis="1 0 0"/>
                                                    <joint name="blade2/seg19/flap" stiffness="597750" axis="0 -1 0"/>
                                                    <joint name="blade2/seg19/lag" stiffness="9.564e+06"/>
                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                    <body name="blade2/seg20" pos="0.25 0 0">
                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                      <joint name="blade2/seg20/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                      <joint name="blade2/seg20/torsion" stiffness="755890" axis="1 0 0"/>
                                                      <joint name="blade2/seg20/flap" stiffness="597750" axis="0 -1 0"/>
                                                      <joint name="blade2/seg20/lag" stiffness="9.564e+06"/>
                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                      <body name="blade2/seg21" pos="0.25 0 0">
                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                        <joint name="blade2/seg21/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                        <joint name="blade2/seg21/torsion" stiffness="755890" axis="1 0 0"/>
                                                        <joint name="blade2/seg21/flap" stiffness="597750" axis="0 -1 0"/>
                                                        <joint name="blade2/seg21/lag" stiffness="9.564e+06"/>
                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                        <body name="blade2/seg22" pos="0.25 0 0">
                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                          <joint name="blade2/seg22/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                          <joint name="blade2/seg22/torsion" stiffness="755890" axis="1 0 0"/>
                                                          <joint name="blade2/seg22/flap" stiffness="597750" axis="0 -1 0"/>
                                                          <joint name="blade2/seg22/lag" stiffness="9.564e+06"/>
                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                          <body name="blade2/seg23" pos="0.25 0 0">
                                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                            <joint name="blade2/seg23/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                            <joint name="blade2/seg23/torsion" stiffness="755890" axis="1 0 0"/>
                                                            <joint name="blade2/seg23/flap" stiffness="597750" axis="0 -1 0"/>
                                                            <joint name="blade2/seg23/lag" stiffness="9.564e+06"/>
                                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                            <body name="blade2/seg24" pos="0.25 0 0">
                                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                              <joint name="blade2/seg24/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                              <joint name="blade2/seg24/torsion" stiffness="755890" axis="1 0 0"/>
                                                              <joint name="blade2/seg24/flap" stiffness="597750" axis="0 -1 0"/>
                                                              <joint name="blade2/seg24/lag" stiffness="9.564e+06"/>
                                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                              <body name="blade2/seg25" pos="0.25 0 0">
                                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                <joint name="blade2/seg25/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                <joint name="blade2/seg25/torsion" stiffness="755890" axis="1 0 0"/>
                                                                <joint name="blade2/seg25/flap" stiffness="597750" axis="0 -1 0"/>
                                                                <joint name="blade2/seg25/lag" stiffness="9.564e+06"/>
                                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                <body name="blade2/seg26" pos="0.25 0 0">
                                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                  <joint name="blade2/seg26/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                  <joint name="blade2/seg26/torsion" stiffness="755890" axis="1 0 0"/>
                                                                  <joint name="blade2/seg26/flap" stiffness="597750" axis="0 -1 0"/>
                                                                  <joint name="blade2/seg26/lag" stiffness="9.564e+06"/>
                                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                  <body name="blade2/seg27" pos="0.25 0 0">
                                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                    <joint name="blade2/seg27/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                    <joint name="blade2/seg27/torsion" stiffness="755890" axis="1 0 0"/>
                                                                    <joint name="blade2/seg27/flap" stiffness="597750" axis="0 -1 0"/>
                                                                    <joint name="blade2/seg27/lag" stiffness="9.564e+06"/>
                                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                    <body name="blade2/seg28" pos="0.25 0 0">
                                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                      <joint name="blade2/seg28/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                      <joint name="blade2/seg28/torsion" stiffness="755890" axis="1 0 0"/>
                                                                      <joint name="blade2/seg28/flap" stiffness="597750" axis="0 -1 0"/>
                                                                      <joint name="blade2/seg28/lag" stiffness="9.564e+06"/>
                                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                      <body name="blade2/seg29" pos="0.25 0 0">
                                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                        <joint name="blade2/seg29/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                        <joint name="blade2/seg29/torsion" stiffness="755890" axis="1 0 0"/>
                                                                        <joint name="blade2/seg29/flap" stiffness="597750" axis="0 -1 0"/>
                                                                        <joint name="blade2/seg29/lag" stiffness="9.564e+06"/>
                                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                        <body name="blade2/seg30" pos="0.25 0 0">
                                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                          <joint name="blade2/seg30/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                          <joint name="blade2/seg30/torsion" stiffness="755890" axis="1 0 0"/>
                                                                          <joint name="blade2/seg30/flap" stiffness="597750" axis="0 -1 0"/>
                                                                          <joint name="blade2/seg30/lag" stiffness="9.564e+06"/>
                                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                          <body name="blade2/seg31" pos="0.25 0 0">
                                                                            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
                                                                            <joint name="blade2/seg31/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                            <joint name="blade2/seg31/torsion" stiffness="755890" axis="1 0 0"/>
                                                                            <joint name="blade2/seg31/flap" stiffness="597750" axis="0 -1 0"/>
                                                                            <joint name="blade2/seg31/lag" stiffness="9.564e+06"/>
                                                                            <geom size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                            <site name="blade2/tip" size="0.01" pos="0.125 0 0"/>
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
        <frame name="blade3" quat="-0.7071067811865475 0 0 0.7071067811865476">
          <body name="blade3/root">
            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
            <geom name="blade3/root" size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
            <body name="blade3/seg00" pos="0.125 0 0">
              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
              <joint name="blade3/seg00/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
              <joint name="blade3/seg00/torsion" stiffness="755890" axis="1 0 0"/>
              <joint name="blade3/seg00/flap" stiffness="597750" axis="0 -1 0"/>
              <joint name="blade3/seg00/lag" stiffness="9.564e+06"/>
              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
              <body name="blade3/seg01" pos="0.25 0 0">
                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                <joint name="blade3/seg01/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                <joint name="blade3/seg01/torsion" stiffness="755890" axis="1 0 0"/>
                <joint name="blade3/seg01/flap" stiffness="597750" axis="0 -1 0"/>
                <joint name="blade3/seg01/lag" stiffness="9.564e+06"/>
                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                <body name="blade3/seg02" pos="0.25 0 0">
                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                  <joint name="blade3/seg02/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                  <joint name="blade3/seg02/torsion" stiffness="755890" axis="1 0 0"/>
                  <joint name="blade3/seg02/flap" stiffness="597750" axis="0 -1 0"/>
                  <joint name="blade3/seg02/lag" stiffness="9.564e+06"/>
                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                  <body name="blade3/seg03" pos="0.25 0 0">
                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                    <joint name="blade3/seg03/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                    <joint name="blade3/seg03/torsion" stiffness="755890" axis="1 0 0"/>
                    <joint name="blade3/seg03/flap" stiffness="597750" axis="0 -1 0"/>
                    <joint name="blade3/seg03/lag" stiffness="9.564e+06"/>
                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                    <body name="blade3/seg04" pos="0.25 0 0">
                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                      <joint name="blade3/seg04/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                      <joint name="blade3/seg04/torsion" stiffness="755890" axis="1 0 0"/>
                      <joint name="blade3/seg04/flap" stiffness="597750" axis="0 -1 0"/>
                      <joint name="blade3/seg04/lag" stiffness="9.564e+06"/>
                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                      <body name="blade3/seg05" pos="0.25 0 0">
                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                        <joint name="blade3/seg05/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                        <joint name="blade3/seg05/torsion" stiffness="755890" axis="1 0 0"/>
                        <joint name="blade3/seg05/flap" stiffness="597750" axis="0 -1 0"/>
                        <joint name="blade3/seg05/lag" stiffness="9.564e+06"/>
                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                        <body name="blade3/seg06" pos="0.25 0 0">
                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                          <joint name="blade3/seg06/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                          <joint name="blade3/seg06/torsion" stiffness="755890" axis="1 0 0"/>
                          <joint name="blade3/seg06/flap" stiffness="597750" axis="0 -1 0"/>
                          <joint name="blade3/seg06/lag" stiffness="9.564e+06"/>
                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                          <body name="blade3/seg07" pos="0.25 0 0">
                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                            <joint name="blade3/seg07/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                            <joint name="blade3/seg07/torsion" stiffness="755890" axis="1 0 0"/>
                            <joint name="blade3/seg07/flap" stiffness="597750" axis="0 -1 0"/>
                            <joint name="blade3/seg07/lag" stiffness="9.564e+06"/>
                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                            <body name="blade3/seg08" pos="0.25 0 0">
                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                              <joint name="blade3/seg08/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                              <joint name="blade3/seg08/torsion" stiffness="755890" axis="1 0 0"/>
                              <joint name="blade3/seg08/flap" stiffness="597750" axis="0 -1 0"/>
                              <joint name="blade3/seg08/lag" stiffness="9.564e+06"/>
                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                              <body name="blade3/seg09" pos="0.25 0 0">
                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                <joint name="blade3/seg09/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                <joint name="blade3/seg09/torsion" stiffness="755890" axis="1 0 0"/>
                                <joint name="blade3/seg09/flap" stiffness="597750" axis="0 -1 0"/>
                                <joint name="blade3/seg09/lag" stiffness="9.564e+06"/>
                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                <body name="blade3/seg10" pos="0.25 0 0">
                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                  <joint name="blade3/seg10/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                  <joint name="blade3/seg10/torsion" stiffness="755890" axis="1 0 0"/>
                                  <joint name="blade3/seg10/flap" stiffness="597750" axis="0 -1 0"/>
                                  <joint name="blade3/seg10/lag" stiffness="9.564e+06"/>
                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                  <body name="blade3/seg11" pos="0.25 0 0">
                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                    <joint name="blade3/seg11/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                    <joint name="blade3/seg11/torsion" stiffness="755890" axis="1 0 0"/>
                                    <joint name="blade3/seg11/flap" stiffness="597750" axis="0 -1 0"/>
                                    <joint name="blade3/seg11/lag" stiffness="9.564e+06"/>
                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                    <body name="blade3/seg12" pos="0.25 0 0">
                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                      <joint name="blade3/seg12/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                      <joint name="blade3/seg12/torsion" stiffness="755890" axis="1 0 0"/>
                                      <joint name="blade3/seg12/flap" stiffness="597750" axis="0 -1 0"/>
                                      <joint name="blade3/seg12/lag" stiffness="9.564e+06"/>
                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                      <body name="blade3/seg13" pos="0.25 0 0">
                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                        <joint name="blade3/seg13/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                        <joint name="blade3/seg13/torsion" stiffness="755890" axis="1 0 0"/>
                                        <joint name="blade3/seg13/flap" stiffness="597750" axis="0 -1 0"/>
                                        <joint name="blade3/seg13/lag" stiffness="9.564e+06"/>
                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                        <body name="blade3/seg14" pos="0.25 0 0">
                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                          <joint name="blade3/seg14/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                          <joint name="blade3/seg14/torsion" stiffness="755890" axis="1 0 0"/>
                                          <joint name="blade3/seg14/flap" stiffness="597750" axis="0 -1 0"/>
                                          <joint name="blade3/seg14/lag" stiffness="9.564e+06"/>
                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                          <body name="blade3/seg15" pos="0.25 0 0">
                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                            <joint name="blade3/seg15/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                            <joint name="blade3/seg15/torsion" stiffness="755890" axis="1 0 0"/>
                                            <joint name="blade3/seg15/flap" stiffness="597750" axis="0 -1 0"/>
                                            <joint name="blade3/seg15/lag" stiffness="9.564e+06"/>
                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                            <body name="blade3/seg16" pos="0.25 0 0">
                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                              <joint name="blade3/seg16/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                              <joint name="blade3/seg16/torsion" stiffness="755890" axis="1 0 0"/>
                                              <joint name="blade3/seg16/flap" stiffness="597750" axis="0 -1 0"/>
                                              <joint name="blade3/seg16/lag" stiffness="9.564e+06"/>
                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                              <body name="blade3/seg17" pos="0.25 0 0">
                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                <joint name="blade3/seg17/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                <joint name="blade3/seg17/torsion" stiffness="755890" axis="1 0 0"/>
                                                <joint name="blade3/seg17/flap" stiffness="597750" axis="0 -1 0"/>
                                                <joint name="blade3/seg17/lag" stiffness="9.564e+06"/>
                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                <body name="blade3/seg18" pos="0.25 0 0">
                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                  <joint name="blade3/seg18/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                  <joint name="blade3/seg18/torsion" stiffness="755890" axis="1 0 0"/>
                                                  <joint name="blade3/seg18/flap" stiffness="597750" axis="0 -1 0"/>
                                                  <joint name="blade3/seg18/lag" stiffness="9.564e+06"/>
                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                  <body name="blade3/seg19" pos="0.25 0 0">
                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                    <joint name="blade3/seg19/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                    <joint name="blade3/seg19/torsion" stiffness="755890" axis="1 0 0"/>
                                                    <joint name="blade3/seg19/flap" stiffness="597750" axis="0 -1 0"/>
                                                    <joint name="blade3/seg19/lag" stiffness="9.564e+06"/>
                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                    <body name="blade3/seg20" pos="0.25 0 0">
                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                      <joint name="blade3/seg20/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                      <joint name="blade3/seg20/torsion" stiffness="755890" axis="1 0 0"/>
                                                      <joint name="blade3/seg20/flap" stiffness="597750" axis="0 -1 0"/>
                                                      <joint name="blade3/seg20/lag" stiffness="9.564e+06"/>
                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                      <body name="blade3/seg21" pos="0.25 0 0">
                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                        <joint name="blade3/seg21/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                        <joint name="blade3/seg21/torsion" stiffness="755890" axis="1 0 0"/>
                                                        <joint name="blade3/seg21/flap" stiffness="597750" axis="0 -1 0"/>
                                                        <joint name="blade3/seg21/lag" stiffness="9.564e+06"/>
                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                        <body name="blade3/seg22" pos="0.25 0 0">
                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                          <joint name="blade3/seg22/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                          <joint name="blade3/seg22/torsion" stiffness="755890" axis="1 0 0"/>
                                                          <joint name="blade3/seg22/flap" stiffness="597750" axis="0 -1 0"/>
                                                          <joint name="blade3/seg22/lag" stiffness="9.564e+06"/>
                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                          <body name="blade3/seg23" pos="0.25 0 0">
                                                            <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                            <joint name="blade3/seg23/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                            <joint name="blade3/seg23/torsion" stiffness="755890" axis="1 0 0"/>
                                                            <joint name="blade3/seg23/flap" stiffness="597750" axis="0 -1 0"/>
                                                            <joint name="blade3/seg23/lag" stiffness="9.564e+06"/>
                                                            <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                            <body name="blade3/seg24" pos="0.25 0 0">
                                                              <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                              <joint name="blade3/seg24/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                              <joint name="blade3/seg24/torsion" stiffness="755890" axis="1 0 0"/>
                                                              <joint name="blade3/seg24/flap" stiffness="597750" axis="0 -1 0"/>
                                                              <joint name="blade3/seg24/lag" stiffness="9.564e+06"/>
                                                              <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                              <body name="blade3/seg25" pos="0.25 0 0">
                                                                <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                <joint name="blade3/seg25/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                <joint name="blade3/seg25/torsion" stiffness="755890" axis="1 0 0"/>
                                                                <joint name="blade3/seg25/flap" stiffness="597750" axis="0 -1 0"/>
                                                                <joint name="blade3/seg25/lag" stiffness="9.564e+06"/>
                                                                <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                <body name="blade3/seg26" pos="0.25 0 0">
                                                                  <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                  <joint name="blade3/seg26/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                  <joint name="blade3/seg26/torsion" stiffness="755890" axis="1 0 0"/>
                                                                  <joint name="blade3/seg26/flap" stiffness="597750" axis="0 -1 0"/>
                                                                  <joint name="blade3/seg26/lag" stiffness="9.564e+06"/>
                                                                  <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                  <body name="blade3/seg27" pos="0.25 0 0">
                                                                    <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                    <joint name="blade3/seg27/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                    <joint name="blade3/seg27/torsion" stiffness="755890" axis="1 0 0"/>
                                                                    <joint name="blade3/seg27/flap" stiffness="597750" axis="0 -1 0"/>
                                                                    <joint name="blade3/seg27/lag" stiffness="9.564e+06"/>
                                                                    <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                    <body name="blade3/seg28" pos="0.25 0 0">
                                                                      <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                      <joint name="blade3/seg28/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                      <joint name="blade3/seg28/torsion" stiffness="755890" axis="1 0 0"/>
                                                                      <joint name="blade3/seg28/flap" stiffness="597750" axis="0 -1 0"/>
                                                                      <joint name="blade3/seg28/lag" stiffness="9.564e+06"/>
                                                                      <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                      <body name="blade3/seg29" pos="0.25 0 0">
                                                                        <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                        <joint name="blade3/seg29/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                        <joint name="blade3/seg29/torsion" stiffness="755890" axis="1 0 0"/>
                                                                        <joint name="blade3/seg29/flap" stiffness="597750" axis="0 -1 0"/>
                                                                        <joint name="blade3/seg29/lag" stiffness="9.564e+06"/>
                                                                        <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                        <body name="blade3/seg30" pos="0.25 0 0">
                                                                          <inertial pos="0.125 0 0" mass="6.99" diaginertia="0.0247563 0.0378625 0.0597063"/>
                                                                          <joint name="blade3/seg30/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                          <joint name="blade3/seg30/torsion" stiffness="755890" axis="1 0 0"/>
                                                                          <joint name="blade3/seg30/flap" stiffness="597750" axis="0 -1 0"/>
                                                                          <joint name="blade3/seg30/lag" stiffness="9.564e+06"/>
                                                                          <geom size="0.125 0.1 0.025" pos="0.125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                          <body name="blade3/seg31" pos="0.25 0 0">
                                                                            <inertial pos="0.0625 0 0" mass="3.495" diaginertia="0.0123781 0.00527891 0.0162008"/>
                                                                            <joint name="blade3/seg31/axial" type="slide" stiffness="2.8692e+09" axis="1 0 0"/>
                                                                            <joint name="blade3/seg31/torsion" stiffness="755890" axis="1 0 0"/>
                                                                            <joint name="blade3/seg31/flap" stiffness="597750" axis="0 -1 0"/>
                                                                            <joint name="blade3/seg31/lag" stiffness="9.564e+06"/>
                                                                            <geom size="0.0625 0.1 0.025" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                            <site name="blade3/tip" size="0.01" pos="0.125 0 0"/>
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
    </body>
  </worldbody>

  <actuator>
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="2e+10" biasprm="0 0 -2e+10"/>
  </actuator>
</mujoco>
