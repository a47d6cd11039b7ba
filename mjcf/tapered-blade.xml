<mujoco model="tapered-blade">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="6.16981e-06" gravity="0 0 0"/>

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
      <geom name="hub" size="0.24" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
      <frame name="blade0">
        <body name="blade0/root">
          <inertial pos="0.0312117 0 0" mass="3.13398" diaginertia="0.0243763 0.00195772 0.0244589"/>
          <geom name="blade0/root" size="0.03125 0.05 0.01" pos="0.03125 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="blade0/seg00" pos="0.0625 0 0">
            <inertial pos="0.0623451 0 0" mass="6.19885" diaginertia="0.0478007 0.00990975 0.0540335"/>
            <joint name="blade0/seg00/axial" type="slide" stiffness="1.02533e+10" axis="1 0 0"/>
            <joint name="blade0/seg00/torsion" stiffness="3.86764e+06" axis="1 0 0"/>
            <joint name="blade0/seg00/flap" stiffness="3.05849e+06" axis="0 -1 0"/>
            <joint name="blade0/seg00/lag" stiffness="7.64622e+07"/>
            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <body name="blade0/seg01" pos="0.125 0 0">
              <inertial pos="0.0623428 0 0" mass="6.10669" diaginertia="0.0465316 0.00974095 0.0526931"/>
              <joint name="blade0/seg01/axial" type="slide" stiffness="1.0102e+10" axis="1 0 0"/>
              <joint name="blade0/seg01/torsion" stiffness="3.76629e+06" axis="1 0 0"/>
              <joint name="blade0/seg01/flap" stiffness="2.97834e+06" axis="0 -1 0"/>
              <joint name="blade0/seg01/lag" stiffness="7.44585e+07"/>
              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
              <body name="blade0/seg02" pos="0.125 0 0">
                <inertial pos="0.0623404 0 0" mass="6.01454" diaginertia="0.0452624 0.00957214 0.0513528"/>
                <joint name="blade0/seg02/axial" type="slide" stiffness="9.95066e+09" axis="1 0 0"/>
                <joint name="blade0/seg02/torsion" stiffness="3.66493e+06" axis="1 0 0"/>
                <joint name="blade0/seg02/flap" stiffness="2.89819e+06" axis="0 -1 0"/>
                <joint name="blade0/seg02/lag" stiffness="7.24547e+07"/>
                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                <body name="blade0/seg03" pos="0.125 0 0">
                  <inertial pos="0.0623379 0 0" mass="5.92239" diaginertia="0.0439933 0.00940334 0.0500125"/>
                  <joint name="blade0/seg03/axial" type="slide" stiffness="9.79936e+09" axis="1 0 0"/>
                  <joint name="blade0/seg03/torsion" stiffness="3.56358e+06" axis="1 0 0"/>
                  <joint name="blade0/seg03/flap" stiffness="2.81804e+06" axis="0 -1 0"/>
                  <joint name="blade0/seg03/lag" stiffness="7.0451e+07"/>
                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                  <body name="blade0/seg04" pos="0.125 0 0">
                    <inertial pos="0.0623354 0 0" mass="5.83023" diaginertia="0.0427242 0.00923453 0.0486722"/>
                    <joint name="blade0/seg04/axial" type="slide" stiffness="9.64805e+09" axis="1 0 0"/>
                    <joint name="blade0/seg04/torsion" stiffness="3.46222e+06" axis="1 0 0"/>
                    <joint name="blade0/seg04/flap" stiffness="2.73789e+06" axis="0 -1 0"/>
                    <joint name="blade0/seg04/lag" stiffness="6.84472e+07"/>
                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                    <body name="blade0/seg05" pos="0.125 0 0">
                      <inertial pos="0.0623327 0 0" mass="5.73808" diaginertia="0.0414551 0.00906572 0.0473319"/>
                      <joint name="blade0/seg05/axial" type="slide" stiffness="9.49674e+09" axis="1 0 0"/>
                      <joint name="blade0/seg05/torsion" stiffness="3.36087e+06" axis="1 0 0"/>
                      <joint name="blade0/seg05/flap" stiffness="2.65774e+06" axis="0 -1 0"/>
                      <joint name="blade0/seg05/lag" stiffness="6.64435e+07"/>
                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                      <body name="blade0/seg06" pos="0.125 0 0">
                        <inertial pos="0.06233 0 0" mass="5.64593" diaginertia="0.0401859 0.00889692 0.0459916"/>
                        <joint name="blade0/seg06/axial" type="slide" stiffness="9.34543e+09" axis="1 0 0"/>
                        <joint name="blade0/seg06/torsion" stiffness="3.25951e+06" axis="1 0 0"/>
                        <joint name="blade0/seg06/flap" stiffness="2.57759e+06" axis="0 -1 0"/>
                        <joint name="blade0/seg06/lag" stiffness="6.44397e+07"/>
                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                        <body name="blade0/seg07" pos="0.125 0 0">
                          <inertial pos="0.0623272 0 0" mass="5.55377" diaginertia="0.0389168 0.00872811 0.0446513"/>
                          <joint name="blade0/seg07/axial" type="slide" stiffness="9.19412e+09" axis="1 0 0"/>
                          <joint name="blade0/seg07/torsion" stiffness="3.15816e+06" axis="1 0 0"/>
                          <joint name="blade0/seg07/flap" stiffness="2.49744e+06" axis="0 -1 0"/>
                          <joint name="blade0/seg07/lag" stiffness="6.24359e+07"/>
                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                          <body name="blade0/seg08" pos="0.125 0 0">
                            <inertial pos="0.0623242 0 0" mass="5.46162" diaginertia="0.0376477 0.0085593 0.043311"/>
                            <joint name="blade0/seg08/axial" type="slide" stiffness="9.04281e+09" axis="1 0 0"/>
                            <joint name="blade0/seg08/torsion" stiffness="3.0568e+06" axis="1 0 0"/>
                            <joint name="blade0/seg08/flap" stiffness="2.41729e+06" axis="0 -1 0"/>
                            <joint name="blade0/seg08/lag" stiffness="6.04321e+07"/>
                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                            <body name="blade0/seg09" pos="0.125 0 0">
                              <inertial pos="0.0623212 0 0" mass="5.36947" diaginertia="0.0363786 0.0083905 0.0419707"/>
                              <joint name="blade0/seg09/axial" type="slide" stiffness="8.8915e+09" axis="1 0 0"/>
                              <joint name="blade0/seg09/torsion" stiffness="2.95544e+06" axis="1 0 0"/>
                              <joint name="blade0/seg09/flap" stiffness="2.33713e+06" axis="0 -1 0"/>
                              <joint name="blade0/seg09/lag" stiffness="5.84283e+07"/>
                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                              <body name="blade0/seg10" pos="0.125 0 0">
                                <inertial pos="0.0623181 0 0" mass="5.27731" diaginertia="0.0351094 0.00822169 0.0406304"/>
                                <joint name="blade0/seg10/axial" type="slide" stiffness="8.74019e+09" axis="1 0 0"/>
                                <joint name="blade0/seg10/torsion" stiffness="2.85408e+06" axis="1 0 0"/>
                                <joint name="blade0/seg10/flap" stiffness="2.25698e+06" axis="0 -1 0"/>
                                <joint name="blade0/seg10/lag" stiffness="5.64245e+07"/>
                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                <body name="blade0/seg11" pos="0.125 0 0">
                                  <inertial pos="0.0623149 0 0" mass="5.18516" diaginertia="0.0338403 0.00805288 0.0392901"/>
                                  <joint name="blade0/seg11/axial" type="slide" stiffness="8.58888e+09" axis="1 0 0"/>
                                  <joint name="blade0/seg11/torsion" stiffness="2.75273e+06" axis="1 0 0"/>
                                  <joint name="blade0/seg11/flap" stiffness="2.17683e+06" axis="0 -1 0"/>
                                  <joint name="blade0/seg11/lag" stiffness="5.44207e+07"/>
                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                  <body name="blade0/seg12" pos="0.125 0 0">
                                    <inertial pos="0.0623115 0 0" mass="5.09301" diaginertia="0.0325712 0.00788408 0.0379498"/>
                                    <joint name="blade0/seg12/axial" type="slide" stiffness="8.43758e+09" axis="1 0 0"/>
                                    <joint name="blade0/seg12/torsion" stiffness="2.65137e+06" axis="1 0 0"/>
                                    <joint name="blade0/seg12/flap" stiffness="2.09667e+06" axis="0 -1 0"/>
                                    <joint name="blade0/seg12/lag" stiffness="5.24168e+07"/>
                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                    <body name="blade0/seg13" pos="0.125 0 0">
                                      <inertial pos="0.062308 0 0" mass="5.00085" diaginertia="0.0313021 0.00771527 0.0366095"/>
                                      <joint name="blade0/seg13/axial" type="slide" stiffness="8.28627e+09" axis="1 0 0"/>
                                      <joint name="blade0/seg13/torsion" stiffness="2.55001e+06" axis="1 0 0"/>
                                      <joint name="blade0/seg13/flap" stiffness="2.01652e+06" axis="0 -1 0"/>
                                      <joint name="blade0/seg13/lag" stiffness="5.0413e+07"/>
                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                      <body name="blade0/seg14" pos="0.125 0 0">
                                        <inertial pos="0.0623044 0 0" mass="4.9087" diaginertia="0.0300329 0.00754646 0.0352692"/>
                                        <joint name="blade0/seg14/axial" type="slide" stiffness="8.13496e+09" axis="1 0 0"/>
                                        <joint name="blade0/seg14/torsion" stiffness="2.44864e+06" axis="1 0 0"/>
                                        <joint name="blade0/seg14/flap" stiffness="1.93636e+06" axis="0 -1 0"/>
                                        <joint name="blade0/seg14/lag" stiffness="4.84091e+07"/>
                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                        <body name="blade0/seg15" pos="0.125 0 0">
                                          <inertial pos="0.062314 0 0" mass="4.81808" diaginertia="0.028819 0.0073828 0.033985"/>
                                          <joint name="blade0/seg15/axial" type="slide" stiffness="7.98365e+09" axis="1 0 0"/>
                                          <joint name="blade0/seg15/torsion" stiffness="2.34728e+06" axis="1 0 0"/>
                                          <joint name="blade0/seg15/flap" stiffness="1.85621e+06" axis="0 -1 0"/>
                                          <joint name="blade0/seg15/lag" stiffness="4.64052e+07"/>
                                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                          <body name="blade0/seg16" pos="0.125 0 0">
                                            <inertial pos="0.0623244 0 0" mass="4.73668" diaginertia="0.0279365 0.00724189 0.0330294"/>
                                            <joint name="blade0/seg16/axial" type="slide" stiffness="7.84248e+09" axis="1 0 0"/>
                                            <joint name="blade0/seg16/torsion" stiffness="2.26378e+06" axis="1 0 0"/>
                                            <joint name="blade0/seg16/flap" stiffness="1.79017e+06" axis="0 -1 0"/>
                                            <joint name="blade0/seg16/lag" stiffness="4.47543e+07"/>
                                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                            <body name="blade0/seg17" pos="0.125 0 0">
                                              <inertial pos="0.0623214 0 0" mass="4.65681" diaginertia="0.0271091 0.00710607 0.0321298"/>
                                              <joint name="blade0/seg17/axial" type="slide" stiffness="7.71135e+09" axis="1 0 0"/>
                                              <joint name="blade0/seg17/torsion" stiffness="2.1977e+06" axis="1 0 0"/>
                                              <joint name="blade0/seg17/flap" stiffness="1.73792e+06" axis="0 -1 0"/>
                                              <joint name="blade0/seg17/lag" stiffness="4.3448e+07"/>
                                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                              <body name="blade0/seg18" pos="0.125 0 0">
                                                <inertial pos="0.0623182 0 0" mass="4.57695" diaginertia="0.0262817 0.00697025 0.0312303"/>
                                                <joint name="blade0/seg18/axial" type="slide" stiffness="7.58021e+09" axis="1 0 0"/>
                                                <joint name="blade0/seg18/torsion" stiffness="2.13163e+06" axis="1 0 0"/>
                                                <joint name="blade0/seg18/flap" stiffness="1.68567e+06" axis="0 -1 0"/>
                                                <joint name="blade0/seg18/lag" stiffness="4.21417e+07"/>
                                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                <body name="blade0/seg19" pos="0.125 0 0">
                                                  <inertial pos="0.062315 0 0" mass="4.49708" diaginertia="0.0254544 0.00683444 0.0303308"/>
                                                  <joint name="blade0/seg19/axial" type="slide" stiffness="7.44908e+09" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/torsion" stiffness="2.06555e+06" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/flap" stiffness="1.63342e+06" axis="0 -1 0"/>
                                                  <joint name="blade0/seg19/lag" stiffness="4.08354e+07"/>
                                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                  <body name="blade0/seg20" pos="0.125 0 0">
                                                    <inertial pos="0.0623117 0 0" mass="4.41722" diaginertia="0.024627 0.00669862 0.0294312"/>
                                                    <joint name="blade0/seg20/axial" type="slide" stiffness="7.31795e+09" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/torsion" stiffness="1.99947e+06" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/flap" stiffness="1.58116e+06" axis="0 -1 0"/>
                                                    <joint name="blade0/seg20/lag" stiffness="3.95291e+07"/>
                                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                    <body name="blade0/seg21" pos="0.125 0 0">
                                                      <inertial pos="0.0623082 0 0" mass="4.33735" diaginertia="0.0237996 0.0065628 0.0285317"/>
                                                      <joint name="blade0/seg21/axial" type="slide" stiffness="7.18681e+09" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/torsion" stiffness="1.9334e+06" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/flap" stiffness="1.52891e+06" axis="0 -1 0"/>
                                                      <joint name="blade0/seg21/lag" stiffness="3.82228e+07"/>
                                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                      <body name="blade0/seg22" pos="0.125 0 0">
                                                        <inertial pos="0.0623046 0 0" mass="4.25748" diaginertia="0.0229723 0.00642698 0.0276322"/>
                                                        <joint name="blade0/seg22/axial" type="slide" stiffness="7.05568e+09" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/torsion" stiffness="1.86732e+06" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/flap" stiffness="1.47666e+06" axis="0 -1 0"/>
                                                        <joint name="blade0/seg22/lag" stiffness="3.69165e+07"/>
                                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                        <body name="blade0/seg23" pos="0.125 0 0">
                                                          <inertial pos="0.0623009 0 0" mass="4.17762" diaginertia="0.0221449 0.00629117 0.0267326"/>
                                                          <joint name="blade0/seg23/axial" type="slide" stiffness="6.92454e+09" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/torsion" stiffness="1.80124e+06" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/flap" stiffness="1.4244e+06" axis="0 -1 0"/>
                                                          <joint name="blade0/seg23/lag" stiffness="3.56101e+07"/>
                                                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                          <body name="blade0/seg24" pos="0.125 0 0">
                                                            <inertial pos="0.062297 0 0" mass="4.09775" diaginertia="0.0213175 0.00615535 0.0258331"/>
                                                            <joint name="blade0/seg24/axial" type="slide" stiffness="6.7934e+09" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/torsion" stiffness="1.73517e+06" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/flap" stiffness="1.37215e+06" axis="0 -1 0"/>
                                                            <joint name="blade0/seg24/lag" stiffness="3.43038e+07"/>
                                                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                            <body name="blade0/seg25" pos="0.125 0 0">
                                                              <inertial pos="0.0622929 0 0" mass="4.01788" diaginertia="0.0204902 0.00601953 0.0249335"/>
                                                              <joint name="blade0/seg25/axial" type="slide" stiffness="6.66227e+09" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/torsion" stiffness="1.66909e+06" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/flap" stiffness="1.3199e+06" axis="0 -1 0"/>
                                                              <joint name="blade0/seg25/lag" stiffness="3.29974e+07"/>
                                                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                              <body name="blade0/seg26" pos="0.125 0 0">
                                                                <inertial pos="0.0622887 0 0" mass="3.93802" diaginertia="0.0196628 0.00588371 0.024034"/>
                                                                <joint name="blade0/seg26/axial" type="slide" stiffness="6.53113e+09" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/torsion" stiffness="1.60301e+06" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/flap" stiffness="1.26764e+06" axis="0 -1 0"/>
                                                                <joint name="blade0/seg26/lag" stiffness="3.16911e+07"/>
                                                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                <body name="blade0/seg27" pos="0.125 0 0">
                                                                  <inertial pos="0.0622844 0 0" mass="3.85815" diaginertia="0.0188354 0.0057479 0.0231345"/>
                                                                  <joint name="blade0/seg27/axial" type="slide" stiffness="6.4e+09" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/torsion" stiffness="1.53693e+06" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/flap" stiffness="1.21539e+06" axis="0 -1 0"/>
                                                                  <joint name="blade0/seg27/lag" stiffness="3.03847e+07"/>
                                                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                  <body name="blade0/seg28" pos="0.125 0 0">
                                                                    <inertial pos="0.0622798 0 0" mass="3.77829" diaginertia="0.0180081 0.00561208 0.0222349"/>
                                                                    <joint name="blade0/seg28/axial" type="slide" stiffness="6.26886e+09" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/torsion" stiffness="1.47085e+06" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/flap" stiffness="1.16313e+06" axis="0 -1 0"/>
                                                                    <joint name="blade0/seg28/lag" stiffness="2.90783e+07"/>
                                                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                    <body name="blade0/seg29" pos="0.125 0 0">
                                                                      <inertial pos="0.0622751 0 0" mass="3.69842" diaginertia="0.0171807 0.00547626 0.0213354"/>
                                                                      <joint name="blade0/seg29/axial" type="slide" stiffness="6.13773e+09" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/torsion" stiffness="1.40477e+06" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/flap" stiffness="1.11087e+06" axis="0 -1 0"/>
                                                                      <joint name="blade0/seg29/lag" stiffness="2.77718e+07"/>
                                                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                      <body name="blade0/seg30" pos="0.125 0 0">
                                                                        <inertial pos="0.0622701 0 0" mass="3.61855" diaginertia="0.0163534 0.00534044 0.0204358"/>
                                                                        <joint name="blade0/seg30/axial" type="slide" stiffness="6.00659e+09" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/torsion" stiffness="1.33868e+06" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/flap" stiffness="1.05862e+06" axis="0 -1 0"/>
                                                                        <joint name="blade0/seg30/lag" stiffness="2.64654e+07"/>
                                                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                        <body name="blade0/seg31" pos="0.125 0 0">
                                                                          <inertial pos="0.0622831 0 0" mass="3.54022" diaginertia="0.0155666 0.00520922 0.0195784"/>
                                                                          <joint name="blade0/seg31/axial" type="slide" stiffness="5.87545e+09" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/torsion" stiffness="1.2726e+06" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/flap" stiffness="1.00636e+06" axis="0 -1 0"/>
                                                                          <joint name="blade0/seg31/lag" stiffness="2.51589e+07"/>
                                                                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                          <body name="blade0/seg32" pos="0.125 0 0">
                                                                            <inertial pos="0.0622972 0 0" mass="3.47111" diaginertia="0.0150236 0.00509736 0.0189653"/>
                                                                            <joint name="blade0/seg32/axial" type="slide" stiffness="5.75447e+09" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/torsion" stiffness="1.21968e+06" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/flap" stiffness="964509" axis="0 -1 0"/>
                                                                            <joint name="blade0/seg32/lag" stiffness="2.41127e+07"/>
                                                                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                            <body name="blade0/seg33" pos="0.125 0 0">
                                                                              <inertial pos="0.0622932 0 0" mass="3.40353" diaginertia="0.0145212 0.00499004 0.0183942"/>
                                                                              <joint name="blade0/seg33/axial" type="slide" stiffness="5.64351e+09" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/torsion" stiffness="1.17955e+06" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/flap" stiffness="932779" axis="0 -1 0"/>
                                                                              <joint name="blade0/seg33/lag" stiffness="2.33195e+07"/>
                                                                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                              <body name="blade0/seg34" pos="0.125 0 0">
                                                                                <inertial pos="0.062289 0 0" mass="3.33595" diaginertia="0.0140188 0.00488272 0.0178231"/>
                                                                                <joint name="blade0/seg34/axial" type="slide" stiffness="5.53255e+09" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/torsion" stiffness="1.13943e+06" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/flap" stiffness="901049" axis="0 -1 0"/>
                                                                                <joint name="blade0/seg34/lag" stiffness="2.25262e+07"/>
                                                                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                <body name="blade0/seg35" pos="0.125 0 0">
                                                                                  <inertial pos="0.0622846 0 0" mass="3.26837" diaginertia="0.0135164 0.0047754 0.017252"/>
                                                                                  <joint name="blade0/seg35/axial" type="slide" stiffness="5.42159e+09" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/torsion" stiffness="1.0993e+06" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/flap" stiffness="869319" axis="0 -1 0"/>
                                                                                  <joint name="blade0/seg35/lag" stiffness="2.1733e+07"/>
                                                                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                  <body name="blade0/seg36" pos="0.125 0 0">
                                                                                    <inertial pos="0.0622801 0 0" mass="3.20079" diaginertia="0.0130139 0.00466808 0.016681"/>
                                                                                    <joint name="blade0/seg36/axial" type="slide" stiffness="5.31063e+09" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/torsion" stiffness="1.05918e+06" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/flap" stiffness="837588" axis="0 -1 0"/>
                                                                                    <joint name="blade0/seg36/lag" stiffness="2.09397e+07"/>
                                                                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                    <body name="blade0/seg37" pos="0.125 0 0">
                                                                                      <inertial pos="0.0622753 0 0" mass="3.13321" diaginertia="0.0125115 0.00456076 0.0161099"/>
                                                                                      <joint name="blade0/seg37/axial" type="slide" stiffness="5.19967e+09" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/torsion" stiffness="1.01905e+06" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/flap" stiffness="805858" axis="0 -1 0"/>
                                                                                      <joint name="blade0/seg37/lag" stiffness="2.01464e+07"/>
                                                                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                      <body name="blade0/seg38" pos="0.125 0 0">
                                                                                        <inertial pos="0.0622704 0 0" mass="3.06563" diaginertia="0.0120091 0.00445344 0.0155388"/>
                                                                                        <joint name="blade0/seg38/axial" type="slide" stiffness="5.08871e+09" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/torsion" stiffness="978928" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/flap" stiffness="774126" axis="0 -1 0"/>
                                                                                        <joint name="blade0/seg38/lag" stiffness="1.93532e+07"/>
                                                                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                        <body name="blade0/seg39" pos="0.125 0 0">
                                                                                          <inertial pos="0.0622652 0 0" mass="2.99805" diaginertia="0.0115067 0.00434612 0.0149677"/>
                                                                                          <joint name="blade0/seg39/axial" type="slide" stiffness="4.97774e+09" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/torsion" stiffness="938802" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/flap" stiffness="742395" axis="0 -1 0"/>
                                                                                          <joint name="blade0/seg39/lag" stiffness="1.85599e+07"/>
                                                                                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                          <body name="blade0/seg40" pos="0.125 0 0">
                                                                                            <inertial pos="0.0622598 0 0" mass="2.93048" diaginertia="0.0110043 0.0042388 0.0143966"/>
                                                                                            <joint name="blade0/seg40/axial" type="slide" stiffness="4.86678e+09" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/torsion" stiffness="898675" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/flap" stiffness="710663" axis="0 -1 0"/>
                                                                                            <joint name="blade0/seg40/lag" stiffness="1.77666e+07"/>
                                                                                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                            <body name="blade0/seg41" pos="0.125 0 0">
                                                                                              <inertial pos="0.0622541 0 0" mass="2.8629" diaginertia="0.0105019 0.00413148 0.0138255"/>
                                                                                              <joint name="blade0/seg41/axial" type="slide" stiffness="4.75582e+09" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/torsion" stiffness="858548" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/flap" stiffness="678931" axis="0 -1 0"/>
                                                                                              <joint name="blade0/seg41/lag" stiffness="1.69733e+07"/>
                                                                                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                              <body name="blade0/seg42" pos="0.125 0 0">
                                                                                                <inertial pos="0.0622482 0 0" mass="2.79532" diaginertia="0.0099995 0.00402416 0.0132545"/>
                                                                                                <joint name="blade0/seg42/axial" type="slide" stiffness="4.64486e+09" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/torsion" stiffness="818420" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/flap" stiffness="647198" axis="0 -1 0"/>
                                                                                                <joint name="blade0/seg42/lag" stiffness="1.61799e+07"/>
                                                                                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                <body name="blade0/seg43" pos="0.125 0 0">
                                                                                                  <inertial pos="0.0622419 0 0" mass="2.72774" diaginertia="0.00949709 0.00391683 0.0126834"/>
                                                                                                  <joint name="blade0/seg43/axial" type="slide" stiffness="4.53389e+09" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/torsion" stiffness="778291" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/flap" stiffness="615464" axis="0 -1 0"/>
                                                                                                  <joint name="blade0/seg43/lag" stiffness="1.53866e+07"/>
                                                                                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                  <body name="blade0/seg44" pos="0.125 0 0">
                                                                                                    <inertial pos="0.0622354 0 0" mass="2.66016" diaginertia="0.00899468 0.00380951 0.0121123"/>
                                                                                                    <joint name="blade0/seg44/axial" type="slide" stiffness="4.42293e+09" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/torsion" stiffness="738161" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/flap" stiffness="583730" axis="0 -1 0"/>
                                                                                                    <joint name="blade0/seg44/lag" stiffness="1.45932e+07"/>
                                                                                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                    <body name="blade0/seg45" pos="0.125 0 0">
                                                                                                      <inertial pos="0.0622285 0 0" mass="2.59258" diaginertia="0.00849227 0.00370219 0.0115412"/>
                                                                                                      <joint name="blade0/seg45/axial" type="slide" stiffness="4.31197e+09" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/torsion" stiffness="698030" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/flap" stiffness="551995" axis="0 -1 0"/>
                                                                                                      <joint name="blade0/seg45/lag" stiffness="1.37999e+07"/>
                                                                                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                      <body name="blade0/seg46" pos="0.125 0 0">
                                                                                                        <inertial pos="0.0622212 0 0" mass="2.525" diaginertia="0.00798987 0.00359487 0.0109701"/>
                                                                                                        <joint name="blade0/seg46/axial" type="slide" stiffness="4.201e+09" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/torsion" stiffness="657898" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/flap" stiffness="520259" axis="0 -1 0"/>
                                                                                                        <joint name="blade0/seg46/lag" stiffness="1.30065e+07"/>
                                                                                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                        <body name="blade0/seg47" pos="0.125 0 0">
                                                                                                          <inertial pos="0.0622397 0 0" mass="2.45896" diaginertia="0.00751572 0.00349167 0.0104293"/>
                                                                                                          <joint name="blade0/seg47/axial" type="slide" stiffness="4.09004e+09" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/torsion" stiffness="617764" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/flap" stiffness="488521" axis="0 -1 0"/>
                                                                                                          <joint name="blade0/seg47/lag" stiffness="1.2213e+07"/>
                                                                                                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                          <body name="blade0/seg48" pos="0.125 0 0">
                                                                                                            <inertial pos="0.0622602 0 0" mass="2.40213" diaginertia="0.00721117 0.00340499 0.0100615"/>
                                                                                                            <joint name="blade0/seg48/axial" type="slide" stiffness="3.98925e+09" axis="1 0 0"/>
                                                                                                            <joint name="blade0/seg48/torsion" stiffness="586820" axis="1 0 0"/>
                                                                                                            <joint name="blade0/seg48/flap" stiffness="464051" axis="0 -1 0"/>
                                                                                                            <joint name="blade0/seg48/lag" stiffness="1.16013e+07"/>
                                                                                                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                            <body name="blade0/seg49" pos="0.125 0 0">
                                                                                                              <inertial pos="0.0622546 0 0" mass="2.34684" diaginertia="0.00693488 0.00332236 0.00972379"/>
                                                                                                              <joint name="blade0/seg49/axial" type="slide" stiffness="3.89846e+09" axis="1 0 0"/>
                                                                                                              <joint name="blade0/seg49/torsion" stiffness="564754" axis="1 0 0"/>
                                                                                                              <joint name="blade0/seg49/flap" stiffness="446602" axis="0 -1 0"/>
                                                                                                              <joint name="blade0/seg49/lag" stiffness="1.1165e+07"/>
                                                                                                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                              <body name="blade0/seg50" pos="0.125 0 0">
                                                                                                                <inertial pos="0.0622487 0 0" mass="2.29155" diaginertia="0.0066586 0.00323974 0.00938613"/>
                                                                                                                <joint name="blade0/seg50/axial" type="slide" stiffness="3.80767e+09" axis="1 0 0"/>
                                                                                                                <joint name="blade0/seg50/torsion" stiffness="542688" axis="1 0 0"/>
                                                                                                                <joint name="blade0/seg50/flap" stiffness="429152" axis="0 -1 0"/>
                                                                                                                <joint name="blade0/seg50/lag" stiffness="1.07288e+07"/>
                                                                                                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                <body name="blade0/seg51" pos="0.125 0 0">
                                                                                                                  <inertial pos="0.0622424 0 0" mass="2.23625" diaginertia="0.00638231 0.00315711 0.00904848"/>
                                                                                                                  <joint name="blade0/seg51/axial" type="slide" stiffness="3.71689e+09" axis="1 0 0"/>
                                                                                                                  <joint name="blade0/seg51/torsion" stiffness="520621" axis="1 0 0"/>
                                                                                                                  <joint name="blade0/seg51/flap" stiffness="411702" axis="0 -1 0"/>
                                                                                                                  <joint name="blade0/seg51/lag" stiffness="1.02926e+07"/>
                                                                                                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                  <body name="blade0/seg52" pos="0.125 0 0">
                                                                                                                    <inertial pos="0.0622359 0 0" mass="2.18096" diaginertia="0.00610602 0.00307449 0.00871082"/>
                                                                                                                    <joint name="blade0/seg52/axial" type="slide" stiffness="3.6261e+09" axis="1 0 0"/>
                                                                                                                    <joint name="blade0/seg52/torsion" stiffness="498555" axis="1 0 0"/>
                                                                                                                    <joint name="blade0/seg52/flap" stiffness="394252" axis="0 -1 0"/>
                                                                                                                    <joint name="blade0/seg52/lag" stiffness="9.8563e+06"/>
                                                                                                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                    <body name="blade0/seg53" pos="0.125 0 0">
                                                                                                                      <inertial pos="0.062229 0 0" mass="2.12567" diaginertia="0.00582973 0.00299186 0.00837316"/>
                                                                                                                      <joint name="blade0/seg53/axial" type="slide" stiffness="3.53531e+09" axis="1 0 0"/>
                                                                                                                      <joint name="blade0/seg53/torsion" stiffness="476488" axis="1 0 0"/>
                                                                                                                      <joint name="blade0/seg53/flap" stiffness="376802" axis="0 -1 0"/>
                                                                                                                      <joint name="blade0/seg53/lag" stiffness="9.42004e+06"/>
                                                                                                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                      <body name="blade0/seg54" pos="0.125 0 0">
                                                                                                                        <inertial pos="0.0622218 0 0" mass="2.07038" diaginertia="0.00555345 0.00290924 0.0080355"/>
                                                                                                                        <joint name="blade0/seg54/axial" type="slide" stiffness="3.44452e+09" axis="1 0 0"/>
                                                                                                                        <joint name="blade0/seg54/torsion" stiffness="454420" axis="1 0 0"/>
                                                                                                                        <joint name="blade0/seg54/flap" stiffness="359351" axis="0 -1 0"/>
                                                                                                                        <joint name="blade0/seg54/lag" stiffness="8.98377e+06"/>
                                                                                                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                        <body name="blade0/seg55" pos="0.125 0 0">
                                                                                                                          <inertial pos="0.0622142 0 0" mass="2.01509" diaginertia="0.00527716 0.00282661 0.00769784"/>
                                                                                                                          <joint name="blade0/seg55/axial" type="slide" stiffness="3.35373e+09" axis="1 0 0"/>
                                                                                                                          <joint name="blade0/seg55/torsion" stiffness="432352" axis="1 0 0"/>
                                                                                                                          <joint name="blade0/seg55/flap" stiffness="341900" axis="0 -1 0"/>
                                                                                                                          <joint name="blade0/seg55/lag" stiffness="8.5475e+06"/>
                                                                                                                          <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                          <body name="blade0/seg56" pos="0.125 0 0">
                                                                                                                            <inertial pos="0.0622061 0 0" mass="1.95979" diaginertia="0.00500087 0.00274399 0.00736018"/>
                                                                                                                            <joint name="blade0/seg56/axial" type="slide" stiffness="3.26294e+09" axis="1 0 0"/>
                                                                                                                            <joint name="blade0/seg56/torsion" stiffness="410284" axis="1 0 0"/>
                                                                                                                            <joint name="blade0/seg56/flap" stiffness="324448" axis="0 -1 0"/>
                                                                                                                            <joint name="blade0/seg56/lag" stiffness="8.11121e+06"/>
                                                                                                                            <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                            <body name="blade0/seg57" pos="0.125 0 0">
                                                                                                                              <inertial pos="0.0621976 0 0" mass="1.9045" diaginertia="0.00472459 0.00266136 0.00702252"/>
                                                                                                                              <joint name="blade0/seg57/axial" type="slide" stiffness="3.17215e+09" axis="1 0 0"/>
                                                                                                                              <joint name="blade0/seg57/torsion" stiffness="388215" axis="1 0 0"/>
                                                                                                                              <joint name="blade0/seg57/flap" stiffness="306997" axis="0 -1 0"/>
                                                                                                                              <joint name="blade0/seg57/lag" stiffness="7.67491e+06"/>
                                                                                                                              <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                              <body name="blade0/seg58" pos="0.125 0 0">
                                                                                                                                <inertial pos="0.0621885 0 0" mass="1.84921" diaginertia="0.0044483 0.00257873 0.00668486"/>
                                                                                                                                <joint name="blade0/seg58/axial" type="slide" stiffness="3.08137e+09" axis="1 0 0"/>
                                                                                                                                <joint name="blade0/seg58/torsion" stiffness="366146" axis="1 0 0"/>
                                                                                                                                <joint name="blade0/seg58/flap" stiffness="289544" axis="0 -1 0"/>
                                                                                                                                <joint name="blade0/seg58/lag" stiffness="7.2386e+06"/>
                                                                                                                                <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                                <body name="blade0/seg59" pos="0.125 0 0">
                                                                                                                                  <inertial pos="0.0621789 0 0" mass="1.79392" diaginertia="0.00417201 0.00249611 0.00634719"/>
                                                                                                                                  <joint name="blade0/seg59/axial" type="slide" stiffness="2.99058e+09" axis="1 0 0"/>
                                                                                                                                  <joint name="blade0/seg59/torsion" stiffness="344075" axis="1 0 0"/>
                                                                                                                                  <joint name="blade0/seg59/flap" stiffness="272091" axis="0 -1 0"/>
                                                                                                                                  <joint name="blade0/seg59/lag" stiffness="6.80228e+06"/>
                                                                                                                                  <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                                  <body name="blade0/seg60" pos="0.125 0 0">
                                                                                                                                    <inertial pos="0.0621687 0 0" mass="1.73863" diaginertia="0.00389572 0.00241348 0.00600953"/>
                                                                                                                                    <joint name="blade0/seg60/axial" type="slide" stiffness="2.89978e+09" axis="1 0 0"/>
                                                                                                                                    <joint name="blade0/seg60/torsion" stiffness="322004" axis="1 0 0"/>
                                                                                                                                    <joint name="blade0/seg60/flap" stiffness="254637" axis="0 -1 0"/>
                                                                                                                                    <joint name="blade0/seg60/lag" stiffness="6.36593e+06"/>
                                                                                                                                    <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                                    <body name="blade0/seg61" pos="0.125 0 0">
                                                                                                                                      <inertial pos="0.0621578 0 0" mass="1.68333" diaginertia="0.00361944 0.00233085 0.00567187"/>
                                                                                                                                      <joint name="blade0/seg61/axial" type="slide" stiffness="2.80899e+09" axis="1 0 0"/>
                                                                                                                                      <joint name="blade0/seg61/torsion" stiffness="299931" axis="1 0 0"/>
                                                                                                                                      <joint name="blade0/seg61/flap" stiffness="237183" axis="0 -1 0"/>
                                                                                                                                      <joint name="blade0/seg61/lag" stiffness="5.92956e+06"/>
                                                                                                                                      <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                                      <body name="blade0/seg62" pos="0.125 0 0">
                                                                                                                                        <inertial pos="0.0621462 0 0" mass="1.62804" diaginertia="0.00334315 0.00224823 0.00533421"/>
                                                                                                                                        <joint name="blade0/seg62/axial" type="slide" stiffness="2.7182e+09" axis="1 0 0"/>
                                                                                                                                        <joint name="blade0/seg62/torsion" stiffness="277857" axis="1 0 0"/>
                                                                                                                                        <joint name="blade0/seg62/flap" stiffness="219727" axis="0 -1 0"/>
                                                                                                                                        <joint name="blade0/seg62/lag" stiffness="5.49317e+06"/>
                                                                                                                                        <geom size="0.0625 0.05 0.01" pos="0.0625 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                                                        <body name="blade0/seg63" pos="0.125 0 0">
                                                                                                                                          <inertial pos="0.0559457 0 0" mass="3.79329" diaginertia="0.00156797 0.000934778 0.00238213"/>
                                                                                                                                          <joint name="blade0/seg63/axial" type="slide" stiffness="2.62741e+09" axis="1 0 0"/>
                                                                                                                                          <joint name="blade0/seg63/torsion" stiffness="255781" axis="1 0 0"/>
                                                                                                                                          <joint name="blade0/seg63/flap" stiffness="202269" axis="0 -1 0"/>
                                                                                                                                          <joint name="blade0/seg63/lag" stiffness="5.05673e+06"/>
                                                                                                                                          <geom size="0.03125 0.05 0.01" pos="0.03125 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                                                          <site name="blade0/tip" size="0.01" pos="0.0625 0 0"/>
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
