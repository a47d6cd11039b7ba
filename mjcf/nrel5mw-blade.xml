<mujoco model="nrel5mw-blade">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="7.80355e-05" gravity="0 0 0"/>

  <statistic extent="63" center="0 0 0"/>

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
    <geom name="floor" size="126 126 0.1" pos="0 0 -31.5" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 189"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="3.68428e+11"/>
      <geom name="hub" size="1.89" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
      <frame name="blade0" pos="1.5 0 0">
        <body name="blade0/root">
          <inertial pos="0.323893 0 0" quat="0.993264 -0.115873 0 0" mass="444.115" diaginertia="1267.18 650.008 647.664"/>
          <geom name="blade0/root" size="0.320312 0.05 0.01" pos="0.320312 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="blade0/seg00" pos="0.640625 0 0">
            <inertial pos="0.644022 0 0" quat="0.993264 -0.115873 0 0" mass="967.552" diaginertia="2694.01 1477.88 1477.37"/>
            <joint name="blade0/seg00/axial" type="slide" stiffness="7.95776e+09" axis="1 0 0"/>
            <joint name="blade0/seg00/torsion" stiffness="4.29471e+09" axis="1 0 0"/>
            <joint name="blade0/seg00/flap" stiffness="1.45881e+10" axis="0 -0.973147 0.230186"/>
            <joint name="blade0/seg00/lag" stiffness="1.46389e+10" axis="0 0.230186 0.973147"/>
            <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <body name="blade0/seg01" pos="1.28125 0 0">
              <inertial pos="0.639811 0 0" quat="0.993264 -0.115873 0 0" mass="949.841" diaginertia="2565.24 1326.35 1499.18"/>
              <joint name="blade0/seg01/axial" type="slide" stiffness="8.03094e+09" axis="1 0 0"/>
              <joint name="blade0/seg01/torsion" stiffness="3.99349e+09" axis="1 0 0"/>
              <joint name="blade0/seg01/flap" stiffness="1.40193e+10" axis="0 -0.973147 0.230186"/>
              <joint name="blade0/seg01/lag" stiffness="1.52451e+10" axis="0 0.230186 0.973147"/>
              <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
              <body name="blade0/seg02" pos="1.28125 0 0">
                <inertial pos="0.609483 0 0" quat="0.993264 -0.115873 0 0" mass="826.667" diaginertia="2156.89 1047.4 1334.13"/>
                <joint name="blade0/seg02/axial" type="slide" stiffness="7.41988e+09" axis="1 0 0"/>
                <joint name="blade0/seg02/torsion" stiffness="3.51667e+09" axis="1 0 0"/>
                <joint name="blade0/seg02/flap" stiffness="1.15448e+10" axis="0 -0.973147 0.230186"/>
                <joint name="blade0/seg02/lag" stiffness="1.47436e+10" axis="0 0.230186 0.973147"/>
                <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                <body name="blade0/seg03" pos="1.28125 0 0">
                  <inertial pos="0.613479 0 0" quat="0.993264 -0.115873 0 0" mass="609.117" diaginertia="1498.83 709.772 957.984"/>
                  <joint name="blade0/seg03/axial" type="slide" stiffness="5.40283e+09" axis="1 0 0"/>
                  <joint name="blade0/seg03/torsion" stiffness="2.41174e+09" axis="1 0 0"/>
                  <joint name="blade0/seg03/flap" stiffness="7.51128e+09" axis="0 -0.973147 0.230186"/>
                  <joint name="blade0/seg03/lag" stiffness="1.04029e+10" axis="0 0.230186 0.973147"/>
                  <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                  <body name="blade0/seg04" pos="1.28125 0 0">
                    <inertial pos="0.632744 0 0" quat="0.993264 -0.115873 0 0" mass="537.39" diaginertia="1249.45 574.442 822.032"/>
                    <joint name="blade0/seg04/axial" type="slide" stiffness="4.05368e+09" axis="1 0 0"/>
                    <joint name="blade0/seg04/torsion" stiffness="1.6233e+09" axis="1 0 0"/>
                    <joint name="blade0/seg04/flap" stiffness="5.22869e+09" axis="0 -0.973147 0.230186"/>
                    <joint name="blade0/seg04/lag" stiffness="7.49418e+09" axis="0 0.230186 0.973147"/>
                    <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                    <body name="blade0/seg05" pos="1.28125 0 0">
                      <inertial pos="0.634429 0 0" quat="0.993264 -0.115873 0 0" mass="502.073" diaginertia="1095.05 497.435 735.1"/>
                      <joint name="blade0/seg05/axial" type="slide" stiffness="3.56062e+09" axis="1 0 0"/>
                      <joint name="blade0/seg05/torsion" stiffness="1.25177e+09" axis="1 0 0"/>
                      <joint name="blade0/seg05/flap" stiffness="4.41562e+09" axis="0 -0.973147 0.230186"/>
                      <joint name="blade0/seg05/lag" stiffness="6.3992e+09" axis="0 0.230186 0.973147"/>
                      <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                      <body name="blade0/seg06" pos="1.28125 0 0">
                        <inertial pos="0.647461 0 0" quat="0.993264 -0.115873 0 0" mass="507.603" diaginertia="1036.59 462.058 713.557"/>
                        <joint name="blade0/seg06/axial" type="slide" stiffness="3.18543e+09" axis="1 0 0"/>
                        <joint name="blade0/seg06/torsion" stiffness="9.03358e+08" axis="1 0 0"/>
                        <joint name="blade0/seg06/flap" stiffness="3.92178e+09" axis="0 -0.973147 0.230186"/>
                        <joint name="blade0/seg06/lag" stiffness="5.48717e+09" axis="0 0.230186 0.973147"/>
                        <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993264 -0.115873 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                        <body name="blade0/seg07" pos="1.28125 0 0">
                          <inertial pos="0.642725 0 0" quat="0.99329 -0.115648 0 0" mass="539.309" diaginertia="1059.7 436.183 770.066"/>
                          <joint name="blade0/seg07/axial" type="slide" stiffness="3.19495e+09" axis="1 0 0"/>
                          <joint name="blade0/seg07/torsion" stiffness="7.33072e+08" axis="1 0 0"/>
                          <joint name="blade0/seg07/flap" stiffness="3.76991e+09" axis="0 -0.973147 0.230186"/>
                          <joint name="blade0/seg07/lag" stiffness="5.52139e+09" axis="0 0.230186 0.973147"/>
                          <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.99327 -0.115818 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                          <body name="blade0/seg08" pos="1.28125 0 0">
                            <inertial pos="0.63716 0 0" quat="0.993517 -0.113683 0 0" mass="529.48" diaginertia="1047.28 375.89 816.224"/>
                            <joint name="blade0/seg08/axial" type="slide" stiffness="3.21021e+09" axis="1 0 0"/>
                            <joint name="blade0/seg08/torsion" stiffness="5.66572e+08" axis="1 0 0"/>
                            <joint name="blade0/seg08/flap" stiffness="3.25465e+09" axis="0 -0.973498 0.228695"/>
                            <joint name="blade0/seg08/lag" stiffness="5.64043e+09" axis="0 0.228695 0.973498"/>
                            <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.993502 -0.113815 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                            <body name="blade0/seg09" pos="1.28125 0 0">
                              <inertial pos="0.631838 0 0" quat="0.9941 -0.108467 0 0" mass="500.877" diaginertia="980.84 322.597 795.159"/>
                              <joint name="blade0/seg09/axial" type="slide" stiffness="3.13955e+09" axis="1 0 0"/>
                              <joint name="blade0/seg09/torsion" stiffness="4.30599e+08" axis="1 0 0"/>
                              <joint name="blade0/seg09/flap" stiffness="2.65991e+09" axis="0 -0.974927 0.222523"/>
                              <joint name="blade0/seg09/lag" stiffness="5.45324e+09" axis="0 0.222523 0.974927"/>
                              <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.994107 -0.108403 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                              <body name="blade0/seg10" pos="1.28125 0 0">
                                <inertial pos="0.633341 0 0" quat="0.994834 -0.10151 0 0" mass="459.556" diaginertia="831.775 274.837 683.296"/>
                                <joint name="blade0/seg10/axial" type="slide" stiffness="2.74816e+09" axis="1 0 0"/>
                                <joint name="blade0/seg10/torsion" stiffness="3.24281e+08" axis="1 0 0"/>
                                <joint name="blade0/seg10/flap" stiffness="2.21634e+09" axis="0 -0.978029 0.20847"/>
                                <joint name="blade0/seg10/lag" stiffness="4.59869e+09" axis="0 0.20847 0.978029"/>
                                <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.994856 -0.101299 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                <body name="blade0/seg11" pos="1.28125 0 0">
                                  <inertial pos="0.639425 0 0" quat="0.995361 -0.0962078 0 0" mass="447.151" diaginertia="766.083 250.099 638.333"/>
                                  <joint name="blade0/seg11/axial" type="slide" stiffness="2.40063e+09" axis="1 0 0"/>
                                  <joint name="blade0/seg11/torsion" stiffness="2.52053e+08" axis="1 0 0"/>
                                  <joint name="blade0/seg11/flap" stiffness="1.92962e+09" axis="0 -0.980616 0.195939"/>
                                  <joint name="blade0/seg11/lag" stiffness="3.90174e+09" axis="0 0.195939 0.980616"/>
                                  <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.995377 -0.0960449 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                  <body name="blade0/seg12" pos="1.28125 0 0">
                                    <inertial pos="0.639212 0 0" quat="0.995672 -0.0929415 0 0" mass="441.885" diaginertia="722.944 235.628 608.209"/>
                                    <joint name="blade0/seg12/axial" type="slide" stiffness="2.26742e+09" axis="1 0 0"/>
                                    <joint name="blade0/seg12/torsion" stiffness="2.30775e+08" axis="1 0 0"/>
                                    <joint name="blade0/seg12/flap" stiffness="1.78977e+09" axis="0 -0.982145 0.188128"/>
                                    <joint name="blade0/seg12/lag" stiffness="3.77152e+09" axis="0 0.188128 0.982145"/>
                                    <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.995673 -0.0929288 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                    <body name="blade0/seg13" pos="1.28125 0 0">
                                      <inertial pos="0.639088 0 0" quat="0.995957 -0.0898263 0 0" mass="435.91" diaginertia="678.972 221.942 576.272"/>
                                      <joint name="blade0/seg13/axial" type="slide" stiffness="2.13419e+09" axis="1 0 0"/>
                                      <joint name="blade0/seg13/torsion" stiffness="2.14524e+08" axis="1 0 0"/>
                                      <joint name="blade0/seg13/flap" stiffness="1.67768e+09" axis="0 -0.983303 0.181978"/>
                                      <joint name="blade0/seg13/lag" stiffness="3.62086e+09" axis="0 0.181978 0.983303"/>
                                      <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.995959 -0.0898131 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                      <body name="blade0/seg14" pos="1.28125 0 0">
                                        <inertial pos="0.638717 0 0" quat="0.996234 -0.0867075 0 0" mass="428.686" diaginertia="636.371 208.393 545.263"/>
                                        <joint name="blade0/seg14/axial" type="slide" stiffness="2.00184e+09" axis="1 0 0"/>
                                        <joint name="blade0/seg14/torsion" stiffness="1.98848e+08" axis="1 0 0"/>
                                        <joint name="blade0/seg14/flap" stiffness="1.56672e+09" axis="0 -0.984422 0.175819"/>
                                        <joint name="blade0/seg14/lag" stiffness="3.4755e+09" axis="0 0.175819 0.984422"/>
                                        <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.996235 -0.0866943 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                        <body name="blade0/seg15" pos="1.28125 0 0">
                                          <inertial pos="0.63891 0 0" quat="0.996501 -0.0835802 0 0" mass="421.317" diaginertia="596.287 194.948 516.62"/>
                                          <joint name="blade0/seg15/axial" type="slide" stiffness="1.87405e+09" axis="1 0 0"/>
                                          <joint name="blade0/seg15/torsion" stiffness="1.82816e+08" axis="1 0 0"/>
                                          <joint name="blade0/seg15/flap" stiffness="1.45548e+09" axis="0 -0.985504 0.16965"/>
                                          <joint name="blade0/seg15/lag" stiffness="3.3464e+09" axis="0 0.16965 0.985504"/>
                                          <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.996502 -0.0835716 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                          <body name="blade0/seg16" pos="1.28125 0 0">
                                            <inertial pos="0.638929 0 0" quat="0.996759 -0.0804474 0 0" mass="414.699" diaginertia="561.459 181.683 493.234"/>
                                            <joint name="blade0/seg16/axial" type="slide" stiffness="1.76217e+09" axis="1 0 0"/>
                                            <joint name="blade0/seg16/torsion" stiffness="1.68193e+08" axis="1 0 0"/>
                                            <joint name="blade0/seg16/flap" stiffness="1.33813e+09" axis="0 -0.98655 0.16346"/>
                                            <joint name="blade0/seg16/lag" stiffness="3.22075e+09" axis="0 0.16346 0.98655"/>
                                            <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.996759 -0.0804403 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                            <body name="blade0/seg17" pos="1.28125 0 0">
                                              <inertial pos="0.63887 0 0" quat="0.997011 -0.0772646 0 0" mass="408.037" diaginertia="527.726 168.919 470.444"/>
                                              <joint name="blade0/seg17/axial" type="slide" stiffness="1.65775e+09" axis="1 0 0"/>
                                              <joint name="blade0/seg17/torsion" stiffness="1.54351e+08" axis="1 0 0"/>
                                              <joint name="blade0/seg17/flap" stiffness="1.2198e+09" axis="0 -0.987562 0.15723"/>
                                              <joint name="blade0/seg17/lag" stiffness="3.09683e+09" axis="0 0.15723 0.987562"/>
                                              <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.997011 -0.0772556 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                              <body name="blade0/seg18" pos="1.28125 0 0">
                                                <inertial pos="0.637241 0 0" quat="0.997256 -0.0740349 0 0" mass="399.653" diaginertia="491.097 155.579 444.716"/>
                                                <joint name="blade0/seg18/axial" type="slide" stiffness="1.55576e+09" axis="1 0 0"/>
                                                <joint name="blade0/seg18/torsion" stiffness="1.41103e+08" axis="1 0 0"/>
                                                <joint name="blade0/seg18/flap" stiffness="1.10588e+09" axis="0 -0.988554 0.150867"/>
                                                <joint name="blade0/seg18/lag" stiffness="2.97425e+09" axis="0 0.150867 0.988554"/>
                                                <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.997256 -0.0740285 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                <body name="blade0/seg19" pos="1.28125 0 0">
                                                  <inertial pos="0.636296 0 0" quat="0.997498 -0.0706949 0 0" mass="384.674" diaginertia="441.35 139.396 407.193"/>
                                                  <joint name="blade0/seg19/axial" type="slide" stiffness="1.42063e+09" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/torsion" stiffness="1.26802e+08" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/flap" stiffness="9.82118e+08" axis="0 -0.989531 0.144321"/>
                                                  <joint name="blade0/seg19/lag" stiffness="2.83384e+09" axis="0 0.144321 0.989531"/>
                                                  <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.9975 -0.0706718 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                  <body name="blade0/seg20" pos="1.28125 0 0">
                                                    <inertial pos="0.638842 0 0" quat="0.997733 -0.0672998 0 0" mass="374.185" diaginertia="400.266 125.493 377.147"/>
                                                    <joint name="blade0/seg20/axial" type="slide" stiffness="1.27379e+09" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/torsion" stiffness="1.12273e+08" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/flap" stiffness="8.54873e+08" axis="0 -0.990481 0.137652"/>
                                                    <joint name="blade0/seg20/lag" stiffness="2.68164e+09" axis="0 0.137652 0.990481"/>
                                                    <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.997734 -0.0672872 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                    <body name="blade0/seg21" pos="1.28125 0 0">
                                                      <inertial pos="0.63693 0 0" quat="0.997956 -0.0639005 0 0" mass="366.346" diaginertia="366.145 113.546 352.595"/>
                                                      <joint name="blade0/seg21/axial" type="slide" stiffness="1.16836e+09" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/torsion" stiffness="9.97658e+07" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/flap" stiffness="7.39913e+08" axis="0 -0.991398 0.130885"/>
                                                      <joint name="blade0/seg21/lag" stiffness="2.52782e+09" axis="0 0.130885 0.991398"/>
                                                      <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.997958 -0.0638798 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                      <body name="blade0/seg22" pos="1.28125 0 0">
                                                        <inertial pos="0.634645 0 0" quat="0.998168 -0.0605057 0 0" mass="348.553" diaginertia="324.208 101.175 318.373"/>
                                                        <joint name="blade0/seg22/axial" type="slide" stiffness="1.05203e+09" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/torsion" stiffness="8.37697e+07" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/flap" stiffness="6.34681e+08" axis="0 -0.992268 0.124114"/>
                                                        <joint name="blade0/seg22/lag" stiffness="2.34942e+09" axis="0 0.124114 0.992268"/>
                                                        <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.99817 -0.060475 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                        <body name="blade0/seg23" pos="1.28125 0 0">
                                                          <inertial pos="0.637913 0 0" quat="0.998367 -0.0571298 0 0" mass="333.866" diaginertia="291.002 90.6395 291.717"/>
                                                          <joint name="blade0/seg23/axial" type="slide" stiffness="9.27122e+08" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/torsion" stiffness="6.57143e+07" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/flap" stiffness="5.39664e+08" axis="0 -0.993092 0.117342"/>
                                                          <joint name="blade0/seg23/lag" stiffness="2.15779e+09" axis="0 0.117342 0.993092"/>
                                                          <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.998367 -0.0571204 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                          <body name="blade0/seg24" pos="1.28125 0 0">
                                                            <inertial pos="0.637779 0 0" quat="0.998549 -0.0538477 0 0" mass="325.44" diaginertia="270.988 82.8006 277.206"/>
                                                            <joint name="blade0/seg24/axial" type="slide" stiffness="8.55479e+08" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/torsion" stiffness="5.76937e+07" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/flap" stiffness="4.62683e+08" axis="0 -0.993845 0.110782"/>
                                                            <joint name="blade0/seg24/lag" stiffness="2.05039e+09" axis="0 0.110782 0.993845"/>
                                                            <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.99855 -0.0538326 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                            <body name="blade0/seg25" pos="1.28125 0 0">
                                                              <inertial pos="0.637426 0 0" quat="0.998718 -0.0506202 0 0" mass="316.197" diaginertia="250.66 75.615 261.55"/>
                                                              <joint name="blade0/seg25/axial" type="slide" stiffness="7.94173e+08" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/torsion" stiffness="5.17284e+07" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/flap" stiffness="3.93421e+08" axis="0 -0.994547 0.104288"/>
                                                              <joint name="blade0/seg25/lag" stiffness="1.9527e+09" axis="0 0.104288 0.994547"/>
                                                              <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.998719 -0.0506073 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                              <body name="blade0/seg26" pos="1.28125 0 0">
                                                                <inertial pos="0.634832 0 0" quat="0.998875 -0.0474201 0 0" mass="304.188" diaginertia="228.214 68.7849 242.582"/>
                                                                <joint name="blade0/seg26/axial" type="slide" stiffness="7.30956e+08" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/torsion" stiffness="4.59025e+07" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/flap" stiffness="3.3113e+08" axis="0 -0.995198 0.0978807"/>
                                                                <joint name="blade0/seg26/lag" stiffness="1.83529e+09" axis="0 0.0978807 0.995198"/>
                                                                <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.998876 -0.0473927 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                <body name="blade0/seg27" pos="1.28125 0 0">
                                                                  <inertial pos="0.634238 0 0" quat="0.999022 -0.0442127 0 0" mass="287.089" diaginertia="201.956 62.4954 217.99"/>
                                                                  <joint name="blade0/seg27/axial" type="slide" stiffness="6.54078e+08" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/torsion" stiffness="4.01165e+07" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/flap" stiffness="2.80396e+08" axis="0 -0.995807 0.0914783"/>
                                                                  <joint name="blade0/seg27/lag" stiffness="1.61445e+09" axis="0 0.0914783 0.995807"/>
                                                                  <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999024 -0.0441815 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                  <body name="blade0/seg28" pos="1.28125 0 0">
                                                                    <inertial pos="0.634029 0 0" quat="0.999159 -0.0410137 0 0" mass="270.235" diaginertia="181.141 56.6932 198.36"/>
                                                                    <joint name="blade0/seg28/axial" type="slide" stiffness="5.802e+08" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/torsion" stiffness="3.45797e+07" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/flap" stiffness="2.35901e+08" axis="0 -0.996373 0.0850884"/>
                                                                    <joint name="blade0/seg28/lag" stiffness="1.40016e+09" axis="0 0.0850884 0.996373"/>
                                                                    <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999159 -0.0409914 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                    <body name="blade0/seg29" pos="1.28125 0 0">
                                                                      <inertial pos="0.633445 0 0" quat="0.999284 -0.0378366 0 0" mass="253.433" diaginertia="162.8 51.216 180.891"/>
                                                                      <joint name="blade0/seg29/axial" type="slide" stiffness="5.23085e+08" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/torsion" stiffness="2.95923e+07" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/flap" stiffness="1.97733e+08" axis="0 -0.996895 0.0787386"/>
                                                                      <joint name="blade0/seg29/lag" stiffness="1.27378e+09" axis="0 0.0787386 0.996895"/>
                                                                      <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999285 -0.037811 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                      <body name="blade0/seg30" pos="1.28125 0 0">
                                                                        <inertial pos="0.632981 0 0" quat="0.999399 -0.0346711 0 0" mass="236.346" diaginertia="145.106 46.1234 163.637"/>
                                                                        <joint name="blade0/seg30/axial" type="slide" stiffness="4.68153e+08" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/torsion" stiffness="2.50964e+07" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/flap" stiffness="1.64256e+08" axis="0 -0.997375 0.0724058"/>
                                                                        <joint name="blade0/seg30/lag" stiffness="1.14583e+09" axis="0 0.0724058 0.997375"/>
                                                                        <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.9994 -0.0346422 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                        <body name="blade0/seg31" pos="1.28125 0 0">
                                                                          <inertial pos="0.634989 0 0" quat="0.999498 -0.0316945 0 0" mass="222.528" diaginertia="137.422 41.8333 156.458"/>
                                                                          <joint name="blade0/seg31/axial" type="slide" stiffness="4.24117e+08" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/torsion" stiffness="2.10299e+07" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/flap" stiffness="1.34178e+08" axis="0 -0.997808 0.0661697"/>
                                                                          <joint name="blade0/seg31/lag" stiffness="1.02781e+09" axis="0 0.0661697 0.997808"/>
                                                                          <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999497 -0.0317005 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                          <body name="blade0/seg32" pos="1.28125 0 0">
                                                                            <inertial pos="0.635583 0 0" quat="0.999581 -0.0289572 0 0" mass="211.255" diaginertia="134.388 38.3398 153.886"/>
                                                                            <joint name="blade0/seg32/axial" type="slide" stiffness="4.16355e+08" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/torsion" stiffness="1.76947e+07" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/flap" stiffness="1.088e+08" axis="0 -0.998164 0.0605681"/>
                                                                            <joint name="blade0/seg32/lag" stiffness="9.53891e+08" axis="0 0.0605681 0.998164"/>
                                                                            <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999582 -0.0289166 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                            <body name="blade0/seg33" pos="1.28125 0 0">
                                                                              <inertial pos="0.635995 0 0" quat="0.99965 -0.0264656 0 0" mass="202.202" diaginertia="123.687 36.0677 142.933"/>
                                                                              <joint name="blade0/seg33/axial" type="slide" stiffness="3.9425e+08" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/torsion" stiffness="1.564e+07" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/flap" stiffness="9.2989e+07" axis="0 -0.998467 0.0553419"/>
                                                                              <joint name="blade0/seg33/lag" stiffness="8.77152e+08" axis="0 0.0553419 0.998467"/>
                                                                              <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.99965 -0.0264465 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                              <body name="blade0/seg34" pos="1.28125 0 0">
                                                                                <inertial pos="0.633541 0 0" quat="0.999708 -0.0241535 0 0" mass="191.457" diaginertia="110.926 33.7265 129.563"/>
                                                                                <joint name="blade0/seg34/axial" type="slide" stiffness="3.57765e+08" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/torsion" stiffness="1.4466e+07" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/flap" stiffness="8.37656e+07" axis="0 -0.998729 0.0504083"/>
                                                                                <joint name="blade0/seg34/lag" stiffness="7.91319e+08" axis="0 0.0504083 0.998729"/>
                                                                                <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999709 -0.0241307 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                <body name="blade0/seg35" pos="1.28125 0 0">
                                                                                  <inertial pos="0.634289 0 0" quat="0.999758 -0.0219887 0 0" mass="179.242" diaginertia="97.6937 31.2702 115.533"/>
                                                                                  <joint name="blade0/seg35/axial" type="slide" stiffness="3.16333e+08" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/torsion" stiffness="1.33295e+07" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/flap" stiffness="7.54313e+07" axis="0 -0.998937 0.0460862"/>
                                                                                  <joint name="blade0/seg35/lag" stiffness="6.83273e+08" axis="0 0.0460862 0.998937"/>
                                                                                  <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999759 -0.0219677 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                  <body name="blade0/seg36" pos="1.28125 0 0">
                                                                                    <inertial pos="0.635814 0 0" quat="0.999804 -0.0198207 0 0" mass="170.767" diaginertia="89.0421 29.3658 106.39"/>
                                                                                    <joint name="blade0/seg36/axial" type="slide" stiffness="2.828e+08" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/torsion" stiffness="1.23156e+07" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/flap" stiffness="6.76529e+07" axis="0 -0.999127 0.0417645"/>
                                                                                    <joint name="blade0/seg36/lag" stiffness="6.03064e+08" axis="0 0.0417645 0.999127"/>
                                                                                    <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999804 -0.0198059 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                    <body name="blade0/seg37" pos="1.28125 0 0">
                                                                                      <inertial pos="0.628614 0 0" quat="0.999844 -0.0176769 0 0" mass="158.967" diaginertia="78.9329 26.9811 95.3667"/>
                                                                                      <joint name="blade0/seg37/axial" type="slide" stiffness="2.57853e+08" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/torsion" stiffness="1.12942e+07" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/flap" stiffness="6.03351e+07" axis="0 -0.999299 0.0374434"/>
                                                                                      <joint name="blade0/seg37/lag" stiffness="5.54844e+08" axis="0 0.0374434 0.999299"/>
                                                                                      <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999844 -0.0176452 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                      <body name="blade0/seg38" pos="1.28125 0 0">
                                                                                        <inertial pos="0.628858 0 0" quat="0.99988 -0.0155187 0 0" mass="141.315" diaginertia="65.4804 23.8554 80.3965"/>
                                                                                        <joint name="blade0/seg38/axial" type="slide" stiffness="2.18671e+08" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/torsion" stiffness="8.86788e+06" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/flap" stiffness="5.2752e+07" axis="0 -0.999451 0.0331268"/>
                                                                                        <joint name="blade0/seg38/lag" stiffness="4.67978e+08" axis="0 0.0331268 0.999451"/>
                                                                                        <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.99988 -0.0154862 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                        <body name="blade0/seg39" pos="1.28125 0 0">
                                                                                          <inertial pos="0.634978 0 0" quat="0.999911 -0.0133345 0 0" mass="131.722" diaginertia="58.1661 21.9102 72.2868"/>
                                                                                          <joint name="blade0/seg39/axial" type="slide" stiffness="1.85559e+08" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/torsion" stiffness="6.94754e+06" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/flap" stiffness="4.57662e+07" axis="0 -0.999585 0.028804"/>
                                                                                          <joint name="blade0/seg39/lag" stiffness="3.9507e+08" axis="0 0.028804 0.999585"/>
                                                                                          <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999911 -0.0133191 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                          <body name="blade0/seg40" pos="1.28125 0 0">
                                                                                            <inertial pos="0.634638 0 0" quat="0.999938 -0.0111661 0 0" mass="124.746" diaginertia="52.9559 20.4712 66.6059"/>
                                                                                            <joint name="blade0/seg40/axial" type="slide" stiffness="1.6898e+08" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/torsion" stiffness="6.40988e+06" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/flap" stiffness="3.99727e+07" axis="0 -0.999701 0.0244673"/>
                                                                                            <joint name="blade0/seg40/lag" stiffness="3.62498e+08" axis="0 0.0244673 0.999701"/>
                                                                                            <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999938 -0.0111501 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                            <body name="blade0/seg41" pos="1.28125 0 0">
                                                                                              <inertial pos="0.633821 0 0" quat="0.99996 -0.00899936 0 0" mass="117.651" diaginertia="47.9639 19.0378 61.071"/>
                                                                                              <joint name="blade0/seg41/axial" type="slide" stiffness="1.5362e+08" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/torsion" stiffness="5.91565e+06" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/flap" stiffness="3.47188e+07" axis="0 -0.999797 0.0201301"/>
                                                                                              <joint name="blade0/seg41/lag" stiffness="3.32134e+08" axis="0 0.0201301 0.999797"/>
                                                                                              <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.99996 -0.00898105 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                              <body name="blade0/seg42" pos="1.28125 0 0">
                                                                                                <inertial pos="0.626986 0 0" quat="0.999976 -0.00686838 0 0" mass="106.924" diaginertia="40.7911 17.0862 52.844"/>
                                                                                                <joint name="blade0/seg42/axial" type="slide" stiffness="1.36943e+08" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/torsion" stiffness="5.29489e+06" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/flap" stiffness="2.97465e+07" axis="0 -0.999875 0.0157925"/>
                                                                                                <joint name="blade0/seg42/lag" stiffness="2.99255e+08" axis="0 0.0157925 0.999875"/>
                                                                                                <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999977 -0.00681198 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                <body name="blade0/seg43" pos="1.28125 0 0">
                                                                                                  <inertial pos="0.629477 0 0" quat="0.999988 -0.00480476 0 0" mass="93.1295" diaginertia="28.4835 14.925 39.1589"/>
                                                                                                  <joint name="blade0/seg43/axial" type="slide" stiffness="1.02198e+08" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/torsion" stiffness="4.61053e+06" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/flap" stiffness="2.52279e+07" axis="0 -0.999934 0.0115293"/>
                                                                                                  <joint name="blade0/seg43/lag" stiffness="2.55116e+08" axis="0 0.0115293 0.999934"/>
                                                                                                  <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999989 -0.00474935 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                  <body name="blade0/seg44" pos="1.28125 0 0">
                                                                                                    <inertial pos="0.622169 0 0" quat="0.999996 -0.00296873 0 0" mass="83.6306" diaginertia="22.3247 12.9947 31.9186"/>
                                                                                                    <joint name="blade0/seg44/axial" type="slide" stiffness="7.88803e+07" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/torsion" stiffness="4.19191e+06" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/flap" stiffness="2.109e+07" axis="0 -0.999971 0.00759788"/>
                                                                                                    <joint name="blade0/seg44/lag" stiffness="2.21673e+08" axis="0 0.00759788 0.999971"/>
                                                                                                    <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999996 -0.00284858 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                    <body name="blade0/seg45" pos="1.28125 0 0">
                                                                                                      <inertial pos="0.623398 0 0" quat="0.999998 -0.00175702 0 0" mass="69.5608" diaginertia="12.6591 10.5365 21.1156"/>
                                                                                                      <joint name="blade0/seg45/axial" type="slide" stiffness="4.94665e+07" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/torsion" stiffness="3.20538e+06" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/flap" stiffness="1.45674e+07" axis="0 -0.999991 0.00429172"/>
                                                                                                      <joint name="blade0/seg45/lag" stiffness="1.29036e+08" axis="0 0.00429172 0.999991"/>
                                                                                                      <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="0.999999 -0.00172737 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                      <body name="blade0/seg46" pos="1.28125 0 0">
                                                                                                        <inertial pos="0.611036 0 0" quat="1 -0.000917797 0 0" mass="57.5121" diaginertia="7.42214 8.17203 14.5593"/>
                                                                                                        <joint name="blade0/seg46/axial" type="slide" stiffness="2.97818e+07" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/torsion" stiffness="2.1216e+06" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/flap" stiffness="8.14847e+06" axis="0 -0.999997 0.00260498"/>
                                                                                                        <joint name="blade0/seg46/lag" stiffness="8.15685e+07" axis="0 0.00260498 0.999997"/>
                                                                                                        <geom size="0.640625 0.05 0.01" pos="0.640625 0 0" quat="1 -0.000868553 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                        <body name="blade0/seg47" pos="1.28125 0 0">
                                                                                                          <inertial pos="0.248897 0 0" quat="1 -0.000274628 0 0" mass="10.6703" diaginertia="0.966095 0.406781 1.27893"/>
                                                                                                          <joint name="blade0/seg47/axial" type="slide" stiffness="7.33865e+06" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/torsion" stiffness="429920" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/flap" stiffness="536761" axis="0 -1 0.000864979"/>
                                                                                                          <joint name="blade0/seg47/lag" stiffness="1.2783e+07" axis="0 0.000864979 1"/>
                                                                                                          <geom size="0.320312 0.05 0.01" pos="0.320312 0 0" quat="1 -0.000214458 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                          <site name="blade0/tip" size="0.01" pos="0.640625 0 0"/>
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
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="7.36855e+12" biasprm="0 0 -7.36855e+12"/>
  </actuator>
</mujoco>
