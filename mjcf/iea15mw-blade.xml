<mujoco model="iea15mw-blade">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="7.50224e-05" gravity="0 0 0"/>

  <statistic extent="120.149" center="0 0 0"/>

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
    <geom name="floor" size="240.297 240.297 0.1" pos="0 0 -60.0744" type="plane" contype="0" conaffinity="0" material="grid"/>
    <light name="sun" pos="0 0 360.446"/>
    <body name="rotor">
      <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
      <joint name="drive" armature="3.09825e+12"/>
      <geom name="hub" size="3.60446" contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1" density="0"/>
      <frame name="blade0" pos="3 0 0">
        <body name="blade0/root">
          <inertial pos="0.604622 0 0" quat="0.998973 -0.0453046 0 0" mass="3773.81" diaginertia="24059.3 12469.8 12525.9"/>
          <geom name="blade0/root" size="0.61015 0.05 0.01" pos="0.61015 0 0" quat="0.672861 -0.739769 0 0" type="box" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="blade0/seg00" pos="1.2203 0 0">
            <inertial pos="1.19621 0 0" quat="0.998913 0.0466169 0 0" mass="6932.15" diaginertia="44146.6 25420.7 25599.6"/>
            <joint name="blade0/seg00/axial" type="slide" stiffness="1.76561e+10" axis="1 0 0"/>
            <joint name="blade0/seg00/flap" stiffness="5.59901e+10" axis="0 0.0352854 0.999377"/>
            <joint name="blade0/seg00/lag" stiffness="5.65194e+10" axis="0 0.999377 -0.0352854"/>
            <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.735982 -0.677001 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
            <body name="blade0/seg01" pos="2.4406 0 0">
              <inertial pos="1.19134 0 0" quat="0.988562 0.150815 0 0" mass="6084.74" diaginertia="37968.5 21929.7 22070.3"/>
              <joint name="blade0/seg01/axial" type="slide" stiffness="1.57892e+10" axis="1 0 0"/>
              <joint name="blade0/seg01/flap" stiffness="4.93121e+10" axis="0 -0.201811 0.979424"/>
              <joint name="blade0/seg01/lag" stiffness="5.0573e+10" axis="0 0.979424 0.201811"/>
              <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.813831 -0.581102 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
              <body name="blade0/seg02" pos="2.4406 0 0">
                <inertial pos="1.19161 0 0" quat="0.955472 0.295082 0 0" mass="5288.54" diaginertia="30721 18424.8 17537.7"/>
                <joint name="blade0/seg02/axial" type="slide" stiffness="1.40588e+10" axis="1 0 0"/>
                <joint name="blade0/seg02/flap" stiffness="4.12758e+10" axis="0 -0.438918 0.898527"/>
                <joint name="blade0/seg02/lag" stiffness="4.3641e+10" axis="0 0.898527 0.438918"/>
                <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.877027 -0.48044 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                <body name="blade0/seg03" pos="2.4406 0 0">
                  <inertial pos="1.18689 0 0" quat="0.928394 -0.371598 0 0" mass="4542.46" diaginertia="23578.5 12890 15187.9"/>
                  <joint name="blade0/seg03/axial" type="slide" stiffness="1.26494e+10" axis="1 0 0"/>
                  <joint name="blade0/seg03/flap" stiffness="3.24887e+10" axis="0 -0.631144 0.775665"/>
                  <joint name="blade0/seg03/lag" stiffness="3.65543e+10" axis="0 0.775665 0.631144"/>
                  <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.926192 -0.377053 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                  <body name="blade0/seg04" pos="2.4406 0 0">
                    <inertial pos="1.18369 0 0" quat="0.955691 -0.294373 0 0" mass="3814.92" diaginertia="17122.6 8734.9 12168.1"/>
                    <joint name="blade0/seg04/axial" type="slide" stiffness="1.12915e+10" axis="1 0 0"/>
                    <joint name="blade0/seg04/flap" stiffness="2.38048e+10" axis="0 -0.790801 0.612073"/>
                    <joint name="blade0/seg04/lag" stiffness="2.95689e+10" axis="0 0.612073 0.790801"/>
                    <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.957018 -0.290027 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                    <body name="blade0/seg05" pos="2.4406 0 0">
                      <inertial pos="1.17689 0 0" quat="0.958447 -0.28527 0 0" mass="3141.08" diaginertia="13053 6369.03 9790.5"/>
                      <joint name="blade0/seg05/axial" type="slide" stiffness="1.03457e+10" axis="1 0 0"/>
                      <joint name="blade0/seg05/flap" stiffness="1.85349e+10" axis="0 -0.834101 0.551612"/>
                      <joint name="blade0/seg05/lag" stiffness="2.4498e+10" axis="0 0.551612 0.834101"/>
                      <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.958456 -0.28524 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                      <body name="blade0/seg06" pos="2.4406 0 0">
                        <inertial pos="1.17061 0 0" quat="0.959749 -0.280861 0 0" mass="2483.91" diaginertia="9446.22 4368.7 7544.06"/>
                        <joint name="blade0/seg06/axial" type="slide" stiffness="9.47828e+09" axis="1 0 0"/>
                        <joint name="blade0/seg06/flap" stiffness="1.42318e+10" axis="0 -0.840424 0.541929"/>
                        <joint name="blade0/seg06/lag" stiffness="1.97779e+10" axis="0 0.541929 0.840424"/>
                        <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.96009 -0.279693 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                        <body name="blade0/seg07" pos="2.4406 0 0">
                          <inertial pos="1.18274 0 0" quat="0.955605 -0.294649 0 0" mass="2035.83" diaginertia="7237.14 3330.1 5922.38"/>
                          <joint name="blade0/seg07/axial" type="slide" stiffness="8.82191e+09" axis="1 0 0"/>
                          <joint name="blade0/seg07/flap" stiffness="1.09508e+10" axis="0 -0.837791 0.545991"/>
                          <joint name="blade0/seg07/lag" stiffness="1.59255e+10" axis="0 0.545991 0.837791"/>
                          <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.955464 -0.295106 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                          <body name="blade0/seg08" pos="2.4406 0 0">
                            <inertial pos="1.17424 0 0" quat="0.948662 -0.31629 0 0" mass="1659.9" diaginertia="5608.05 2649.64 4599.25"/>
                            <joint name="blade0/seg08/axial" type="slide" stiffness="8.5787e+09" axis="1 0 0"/>
                            <joint name="blade0/seg08/flap" stiffness="9.46905e+09" axis="0 -0.813281 0.581871"/>
                            <joint name="blade0/seg08/lag" stiffness="1.36123e+10" axis="0 0.581871 0.813281"/>
                            <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.948469 -0.316871 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                            <body name="blade0/seg09" pos="2.4406 0 0">
                              <inertial pos="1.20264 0 0" quat="0.947037 -0.321126 0 0" mass="1390.32" diaginertia="4482.06 2136.81 3726.74"/>
                              <joint name="blade0/seg09/axial" type="slide" stiffness="8.27466e+09" axis="1 0 0"/>
                              <joint name="blade0/seg09/flap" stiffness="7.87077e+09" axis="0 -0.784637 0.619955"/>
                              <joint name="blade0/seg09/lag" stiffness="1.1096e+10" axis="0 0.619955 0.784637"/>
                              <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.946967 -0.32133 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                              <body name="blade0/seg10" pos="2.4406 0 0">
                                <inertial pos="1.20223 0 0" quat="0.954398 -0.298538 0 0" mass="1275.66" diaginertia="3981.23 1833.06 3413.76"/>
                                <joint name="blade0/seg10/axial" type="slide" stiffness="8.28393e+09" axis="1 0 0"/>
                                <joint name="blade0/seg10/flap" stiffness="7.14888e+09" axis="0 -0.807859 0.589376"/>
                                <joint name="blade0/seg10/lag" stiffness="1.00015e+10" axis="0 0.589376 0.807859"/>
                                <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.9544 -0.29853 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                <body name="blade0/seg11" pos="2.4406 0 0">
                                  <inertial pos="1.20743 0 0" quat="0.961654 -0.274264 0 0" mass="1172.1" diaginertia="3526.96 1558.93 3136.11"/>
                                  <joint name="blade0/seg11/axial" type="slide" stiffness="8.36844e+09" axis="1 0 0"/>
                                  <joint name="blade0/seg11/flap" stiffness="6.62171e+09" axis="0 -0.835187 0.549966"/>
                                  <joint name="blade0/seg11/lag" stiffness="9.22107e+09" axis="0 0.549966 0.835187"/>
                                  <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.961172 -0.275951 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                  <body name="blade0/seg12" pos="2.4406 0 0">
                                    <inertial pos="1.21398 0 0" quat="0.970658 -0.240466 0 0" mass="1127.27" diaginertia="3274.86 1379.4 3014.48"/>
                                    <joint name="blade0/seg12/axial" type="slide" stiffness="8.48648e+09" axis="1 0 0"/>
                                    <joint name="blade0/seg12/flap" stiffness="6.14962e+09" axis="0 -0.866545 0.499099"/>
                                    <joint name="blade0/seg12/lag" stiffness="8.63451e+09" axis="0 0.499099 0.866545"/>
                                    <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.970625 -0.240596 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                    <body name="blade0/seg13" pos="2.4406 0 0">
                                      <inertial pos="1.21387 0 0" quat="0.978787 -0.20488 0 0" mass="1092.32" diaginertia="3053.3 1215.78 2921.99"/>
                                      <joint name="blade0/seg13/axial" type="slide" stiffness="8.6789e+09" axis="1 0 0"/>
                                      <joint name="blade0/seg13/flap" stiffness="5.80865e+09" axis="0 -0.900725 0.43439"/>
                                      <joint name="blade0/seg13/lag" stiffness="8.3474e+09" axis="0 0.43439 0.900725"/>
                                      <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.978779 -0.204919 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                      <body name="blade0/seg14" pos="2.4406 0 0">
                                        <inertial pos="1.21717 0 0" quat="0.983914 -0.178642 0 0" mass="1068.36" diaginertia="2844.89 1101.95 2803.54"/>
                                        <joint name="blade0/seg14/axial" type="slide" stiffness="8.86619e+09" axis="1 0 0"/>
                                        <joint name="blade0/seg14/flap" stiffness="5.48761e+09" axis="0 -0.928891 0.370352"/>
                                        <joint name="blade0/seg14/lag" stiffness="8.0764e+09" axis="0 0.370352 0.928891"/>
                                        <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.98394 -0.178497 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                        <body name="blade0/seg15" pos="2.4406 0 0">
                                          <inertial pos="1.21713 0 0" quat="0.987201 -0.159481 0 0" mass="1051.94" diaginertia="2659.75 1030.65 2673.41"/>
                                          <joint name="blade0/seg15/axial" type="slide" stiffness="8.98918e+09" axis="1 0 0"/>
                                          <joint name="blade0/seg15/flap" stiffness="5.18299e+09" axis="0 -0.942953 0.332925"/>
                                          <joint name="blade0/seg15/lag" stiffness="7.79399e+09" axis="0 0.332925 0.942953"/>
                                          <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.98721 -0.159425 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                          <body name="blade0/seg16" pos="2.4406 0 0">
                                            <inertial pos="1.21707 0 0" quat="0.990079 -0.140512 0 0" mass="1035.53" diaginertia="2478.7 961.469 2545.23"/>
                                            <joint name="blade0/seg16/axial" type="slide" stiffness="9.04049e+09" axis="1 0 0"/>
                                            <joint name="blade0/seg16/flap" stiffness="4.79015e+09" axis="0 -0.955033 0.296501"/>
                                            <joint name="blade0/seg16/lag" stiffness="7.39933e+09" axis="0 0.296501 0.955033"/>
                                            <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.990087 -0.140453 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                            <body name="blade0/seg17" pos="2.4406 0 0">
                                              <inertial pos="1.21702 0 0" quat="0.992592 -0.121491 0 0" mass="1019.11" diaginertia="2297.64 892.292 2417.05"/>
                                              <joint name="blade0/seg17/axial" type="slide" stiffness="9.09088e+09" axis="1 0 0"/>
                                              <joint name="blade0/seg17/flap" stiffness="4.39608e+09" axis="0 -0.965705 0.25964"/>
                                              <joint name="blade0/seg17/lag" stiffness="7.00315e+09" axis="0 0.25964 0.965705"/>
                                              <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.9926 -0.12143 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                              <body name="blade0/seg18" pos="2.4406 0 0">
                                                <inertial pos="1.21629 0 0" quat="0.994647 -0.103329 0 0" mass="1002" diaginertia="2122.38 826.887 2289.52"/>
                                                <joint name="blade0/seg18/axial" type="slide" stiffness="9.13387e+09" axis="1 0 0"/>
                                                <joint name="blade0/seg18/flap" stiffness="3.99059e+09" axis="0 -0.974956 0.222397"/>
                                                <joint name="blade0/seg18/lag" stiffness="6.59342e+09" axis="0 0.222397 0.974956"/>
                                                <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.994704 -0.102783 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                <body name="blade0/seg19" pos="2.4406 0 0">
                                                  <inertial pos="1.21365 0 0" quat="0.995642 -0.0932551 0 0" mass="973.94" diaginertia="1936.08 775.374 2127.5"/>
                                                  <joint name="blade0/seg19/axial" type="slide" stiffness="9.06795e+09" axis="1 0 0"/>
                                                  <joint name="blade0/seg19/flap" stiffness="3.54151e+09" axis="0 -0.981203 0.192977"/>
                                                  <joint name="blade0/seg19/lag" stiffness="6.05005e+09" axis="0 0.192977 0.981203"/>
                                                  <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.995648 -0.0931962 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                  <body name="blade0/seg20" pos="2.4406 0 0">
                                                    <inertial pos="1.21343 0 0" quat="0.996316 -0.0857594 0 0" mass="942.108" diaginertia="1742.06 726.224 1951.03"/>
                                                    <joint name="blade0/seg20/axial" type="slide" stiffness="8.92091e+09" axis="1 0 0"/>
                                                    <joint name="blade0/seg20/flap" stiffness="3.19913e+09" axis="0 -0.983999 0.178175"/>
                                                    <joint name="blade0/seg20/lag" stiffness="5.4831e+09" axis="0 0.178175 0.983999"/>
                                                    <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.996321 -0.0856944 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                    <body name="blade0/seg21" pos="2.4406 0 0">
                                                      <inertial pos="1.21226 0 0" quat="0.996927 -0.0783386 0 0" mass="908.574" diaginertia="1547.83 677.715 1771.95"/>
                                                      <joint name="blade0/seg21/axial" type="slide" stiffness="8.77084e+09" axis="1 0 0"/>
                                                      <joint name="blade0/seg21/flap" stiffness="2.8662e+09" axis="0 -0.986571 0.163332"/>
                                                      <joint name="blade0/seg21/lag" stiffness="4.92212e+09" axis="0 0.163332 0.986571"/>
                                                      <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.996936 -0.078227 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                      <body name="blade0/seg22" pos="2.4406 0 0">
                                                        <inertial pos="1.2119 0 0" quat="0.997449 -0.0713834 0 0" mass="872.56" diaginertia="1365.54 632.161 1599.5"/>
                                                        <joint name="blade0/seg22/axial" type="slide" stiffness="8.58942e+09" axis="1 0 0"/>
                                                        <joint name="blade0/seg22/flap" stiffness="2.56685e+09" axis="0 -0.988831 0.14904"/>
                                                        <joint name="blade0/seg22/lag" stiffness="4.38297e+09" axis="0 0.14904 0.988831"/>
                                                        <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.997454 -0.0713102 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                        <body name="blade0/seg23" pos="2.4406 0 0">
                                                          <inertial pos="1.21206 0 0" quat="0.997922 -0.0644275 0 0" mass="837.054" diaginertia="1191.68 588.372 1434.45"/>
                                                          <joint name="blade0/seg23/axial" type="slide" stiffness="8.37251e+09" axis="1 0 0"/>
                                                          <joint name="blade0/seg23/flap" stiffness="2.25486e+09" axis="0 -0.990782 0.135468"/>
                                                          <joint name="blade0/seg23/lag" stiffness="3.81238e+09" axis="0 0.135468 0.990782"/>
                                                          <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.99792 -0.0644699 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                          <body name="blade0/seg24" pos="2.4406 0 0">
                                                            <inertial pos="1.21226 0 0" quat="0.99839 -0.0567271 0 0" mass="804.724" diaginertia="1044.9 550.401 1293.29"/>
                                                            <joint name="blade0/seg24/axial" type="slide" stiffness="8.17639e+09" axis="1 0 0"/>
                                                            <joint name="blade0/seg24/flap" stiffness="1.99019e+09" axis="0 -0.992666 0.120888"/>
                                                            <joint name="blade0/seg24/lag" stiffness="3.3361e+09" axis="0 0.120888 0.992666"/>
                                                            <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.998395 -0.0566391 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                            <body name="blade0/seg25" pos="2.4406 0 0">
                                                              <inertial pos="1.21194 0 0" quat="0.998794 -0.0490954 0 0" mass="772.928" diaginertia="909.045 514.547 1161.72"/>
                                                              <joint name="blade0/seg25/axial" type="slide" stiffness="7.99647e+09" axis="1 0 0"/>
                                                              <joint name="blade0/seg25/flap" stiffness="1.76638e+09" axis="0 -0.994441 0.105298"/>
                                                              <joint name="blade0/seg25/lag" stiffness="2.94139e+09" axis="0 0.105298 0.994441"/>
                                                              <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.998798 -0.0490082 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                              <body name="blade0/seg26" pos="2.4406 0 0">
                                                                <inertial pos="1.21182 0 0" quat="0.999125 -0.0418276 0 0" mass="741.643" diaginertia="791.276 482.794 1044.65"/>
                                                                <joint name="blade0/seg26/axial" type="slide" stiffness="7.78257e+09" axis="1 0 0"/>
                                                                <joint name="blade0/seg26/flap" stiffness="1.53523e+09" axis="0 -0.995888 0.0905928"/>
                                                                <joint name="blade0/seg26/lag" stiffness="2.52822e+09" axis="0 0.0905928 0.995888"/>
                                                                <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999129 -0.0417398 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                <body name="blade0/seg27" pos="2.4406 0 0">
                                                                  <inertial pos="1.21145 0 0" quat="0.9994 -0.0346345 0 0" mass="710.71" diaginertia="680.245 452.999 932.695"/>
                                                                  <joint name="blade0/seg27/axial" type="slide" stiffness="7.57654e+09" axis="1 0 0"/>
                                                                  <joint name="blade0/seg27/flap" stiffness="1.35679e+09" axis="0 -0.997091 0.0762164"/>
                                                                  <joint name="blade0/seg27/lag" stiffness="2.18501e+09" axis="0 0.0762164 0.997091"/>
                                                                  <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999404 -0.0345317 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                  <body name="blade0/seg28" pos="2.4406 0 0">
                                                                    <inertial pos="1.21117 0 0" quat="0.999645 -0.0266552 0 0" mass="679.901" diaginertia="575.906 424.177 826.612"/>
                                                                    <joint name="blade0/seg28/axial" type="slide" stiffness="7.37202e+09" axis="1 0 0"/>
                                                                    <joint name="blade0/seg28/flap" stiffness="1.18504e+09" axis="0 -0.998087 0.0618242"/>
                                                                    <joint name="blade0/seg28/lag" stiffness="1.85168e+09" axis="0 0.0618242 0.998087"/>
                                                                    <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999644 -0.0266649 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                    <body name="blade0/seg29" pos="2.4406 0 0">
                                                                      <inertial pos="1.21077 0 0" quat="0.999866 -0.0163707 0 0" mass="649.454" diaginertia="492.504 398.263 738.871"/>
                                                                      <joint name="blade0/seg29/axial" type="slide" stiffness="7.14768e+09" axis="1 0 0"/>
                                                                      <joint name="blade0/seg29/flap" stiffness="1.04062e+09" axis="0 -0.999081 0.0428712"/>
                                                                      <joint name="blade0/seg29/lag" stiffness="1.58228e+09" axis="0 0.0428712 0.999081"/>
                                                                      <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999869 -0.0162156 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                      <body name="blade0/seg30" pos="2.4406 0 0">
                                                                        <inertial pos="1.21032 0 0" quat="0.999983 -0.00590207 0 0" mass="619.042" diaginertia="412.008 372.642 653.811"/>
                                                                        <joint name="blade0/seg30/axial" type="slide" stiffness="6.91082e+09" axis="1 0 0"/>
                                                                        <joint name="blade0/seg30/flap" stiffness="9.07295e+08" axis="0 -0.999758 0.021979"/>
                                                                        <joint name="blade0/seg30/lag" stiffness="1.33885e+09" axis="0 0.021979 0.999758"/>
                                                                        <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999983 -0.00576449 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                        <body name="blade0/seg31" pos="2.4406 0 0">
                                                                          <inertial pos="1.20988 0 0" quat="0.999986 0.0052583 0 0" mass="588.815" diaginertia="354.002 348.29 590.133"/>
                                                                          <joint name="blade0/seg31/axial" type="slide" stiffness="6.66102e+09" axis="1 0 0"/>
                                                                          <joint name="blade0/seg31/flap" stiffness="7.83931e+08" axis="0 -1 0.000618941"/>
                                                                          <joint name="blade0/seg31/lag" stiffness="1.14005e+09" axis="0 0.000618941 1"/>
                                                                          <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999986 0.00532869 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                          <body name="blade0/seg32" pos="2.4406 0 0">
                                                                            <inertial pos="1.20932 0 0" quat="0.999856 0.0169469 0 0" mass="558.651" diaginertia="307.543 325.133 536.878"/>
                                                                            <joint name="blade0/seg32/axial" type="slide" stiffness="6.363e+09" axis="1 0 0"/>
                                                                            <joint name="blade0/seg32/flap" stiffness="6.73317e+08" axis="0 -0.999749 -0.0224123"/>
                                                                            <joint name="blade0/seg32/lag" stiffness="1.01775e+09" axis="0 -0.0224123 0.999749"/>
                                                                            <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999854 0.0170846 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                            <body name="blade0/seg33" pos="2.4406 0 0">
                                                                              <inertial pos="1.2025 0 0" quat="0.999692 0.0248326 0 0" mass="522.016" diaginertia="267.67 299.247 486.196"/>
                                                                              <joint name="blade0/seg33/axial" type="slide" stiffness="6.02186e+09" axis="1 0 0"/>
                                                                              <joint name="blade0/seg33/flap" stiffness="5.62355e+08" axis="0 -0.998946 -0.0459115"/>
                                                                              <joint name="blade0/seg33/lag" stiffness="8.95947e+08" axis="0 -0.0459115 0.998946"/>
                                                                              <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.99969 0.0248994 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                              <body name="blade0/seg34" pos="2.4406 0 0">
                                                                                <inertial pos="1.20058 0 0" quat="0.999638 0.0269077 0 0" mass="475.95" diaginertia="237.323 270.018 439.436"/>
                                                                                <joint name="blade0/seg34/axial" type="slide" stiffness="5.45932e+09" axis="1 0 0"/>
                                                                                <joint name="blade0/seg34/flap" stiffness="4.81098e+08" axis="0 -0.998663 -0.051686"/>
                                                                                <joint name="blade0/seg34/lag" stiffness="8.02477e+08" axis="0 -0.051686 0.998663"/>
                                                                                <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999638 0.0269084 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                <body name="blade0/seg35" pos="2.4406 0 0">
                                                                                  <inertial pos="1.19846 0 0" quat="0.999572 0.0292669 0 0" mass="429.805" diaginertia="208.981 241.578 393.683"/>
                                                                                  <joint name="blade0/seg35/axial" type="slide" stiffness="4.8471e+09" axis="1 0 0"/>
                                                                                  <joint name="blade0/seg35/flap" stiffness="4.06427e+08" axis="0 -0.998421 -0.0561757"/>
                                                                                  <joint name="blade0/seg35/lag" stiffness="7.15548e+08" axis="0 -0.0561757 0.998421"/>
                                                                                  <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999571 0.0292895 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                  <body name="blade0/seg36" pos="2.4406 0 0">
                                                                                    <inertial pos="1.19584 0 0" quat="0.9995 0.0316334 0 0" mass="383.659" diaginertia="180.778 213.198 348"/>
                                                                                    <joint name="blade0/seg36/axial" type="slide" stiffness="4.23519e+09" axis="1 0 0"/>
                                                                                    <joint name="blade0/seg36/flap" stiffness="3.31738e+08" axis="0 -0.998142 -0.0609315"/>
                                                                                    <joint name="blade0/seg36/lag" stiffness="6.28666e+08" axis="0 -0.0609315 0.998142"/>
                                                                                    <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999498 0.0316703 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                    <body name="blade0/seg37" pos="2.4406 0 0">
                                                                                      <inertial pos="1.19245 0 0" quat="0.999443 0.033382 0 0" mass="337.503" diaginertia="154.156 185.507 303.165"/>
                                                                                      <joint name="blade0/seg37/axial" type="slide" stiffness="3.62338e+09" axis="1 0 0"/>
                                                                                      <joint name="blade0/seg37/flap" stiffness="2.56954e+08" axis="0 -0.997861 -0.0653744"/>
                                                                                      <joint name="blade0/seg37/lag" stiffness="5.41805e+08" axis="0 -0.0653744 0.997861"/>
                                                                                      <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999442 0.0333971 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                      <body name="blade0/seg38" pos="2.4406 0 0">
                                                                                        <inertial pos="1.18638 0 0" quat="0.999388 0.0349775 0 0" mass="290.036" diaginertia="126.721 158.076 255.912"/>
                                                                                        <joint name="blade0/seg38/axial" type="slide" stiffness="3.02736e+09" axis="1 0 0"/>
                                                                                        <joint name="blade0/seg38/flap" stiffness="1.89296e+08" axis="0 -0.997671 -0.0682152"/>
                                                                                        <joint name="blade0/seg38/lag" stiffness="4.52827e+08" axis="0 -0.0682152 0.997671"/>
                                                                                        <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999387 0.0350101 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                        <body name="blade0/seg39" pos="2.4406 0 0">
                                                                                          <inertial pos="1.1796 0 0" quat="0.999347 0.0361231 0 0" mass="241.669" diaginertia="99.3584 130.737 207.739"/>
                                                                                          <joint name="blade0/seg39/axial" type="slide" stiffness="2.49054e+09" axis="1 0 0"/>
                                                                                          <joint name="blade0/seg39/flap" stiffness="1.46412e+08" axis="0 -0.997423 -0.0717393"/>
                                                                                          <joint name="blade0/seg39/lag" stiffness="3.56606e+08" axis="0 -0.0717393 0.997423"/>
                                                                                          <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999347 0.0361387 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                          <body name="blade0/seg40" pos="2.4406 0 0">
                                                                                            <inertial pos="1.18335 0 0" quat="0.999363 0.0356774 0 0" mass="197.22" diaginertia="76.0198 106.372 165.599"/>
                                                                                            <joint name="blade0/seg40/axial" type="slide" stiffness="2.00514e+09" axis="1 0 0"/>
                                                                                            <joint name="blade0/seg40/flap" stiffness="1.09733e+08" axis="0 -0.997382 -0.0723148"/>
                                                                                            <joint name="blade0/seg40/lag" stiffness="2.69245e+08" axis="0 -0.0723148 0.997382"/>
                                                                                            <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999361 0.0357496 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                            <body name="blade0/seg41" pos="2.4406 0 0">
                                                                                              <inertial pos="1.18017 0 0" quat="0.999445 0.0333096 0 0" mass="164.12" diaginertia="59.4889 87.5637 134.327"/>
                                                                                              <joint name="blade0/seg41/axial" type="slide" stiffness="1.62022e+09" axis="1 0 0"/>
                                                                                              <joint name="blade0/seg41/flap" stiffness="8.2611e+07" axis="0 -0.997605 -0.0691729"/>
                                                                                              <joint name="blade0/seg41/lag" stiffness="2.08349e+08" axis="0 -0.0691729 0.997605"/>
                                                                                              <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999447 0.0332563 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                              <body name="blade0/seg42" pos="2.4406 0 0">
                                                                                                <inertial pos="1.17456 0 0" quat="0.999536 0.03045 0 0" mass="132.288" diaginertia="44.8821 70.2596 105.932"/>
                                                                                                <joint name="blade0/seg42/axial" type="slide" stiffness="1.2966e+09" axis="1 0 0"/>
                                                                                                <joint name="blade0/seg42/flap" stiffness="6.06879e+07" axis="0 -0.997972 -0.0636519"/>
                                                                                                <joint name="blade0/seg42/lag" stiffness="1.60947e+08" axis="0 -0.0636519 0.997972"/>
                                                                                                <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999537 0.0304278 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                <body name="blade0/seg43" pos="2.4406 0 0">
                                                                                                  <inertial pos="1.18266 0 0" quat="0.999647 0.0265747 0 0" mass="109.109" diaginertia="35.4738 57.323 86.1603"/>
                                                                                                  <joint name="blade0/seg43/axial" type="slide" stiffness="9.91869e+08" axis="1 0 0"/>
                                                                                                  <joint name="blade0/seg43/flap" stiffness="4.16293e+07" axis="0 -0.998359 -0.0572724"/>
                                                                                                  <joint name="blade0/seg43/lag" stiffness="1.20115e+08" axis="0 -0.0572724 0.998359"/>
                                                                                                  <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999649 0.0265082 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                  <body name="blade0/seg44" pos="2.4406 0 0">
                                                                                                    <inertial pos="1.17411 0 0" quat="0.999754 0.0221873 0 0" mass="88.9159" diaginertia="28.0141 46.2224 69.6839"/>
                                                                                                    <joint name="blade0/seg44/axial" type="slide" stiffness="7.21173e+08" axis="1 0 0"/>
                                                                                                    <joint name="blade0/seg44/flap" stiffness="2.73431e+07" axis="0 -0.998812 -0.0487222"/>
                                                                                                    <joint name="blade0/seg44/lag" stiffness="9.02765e+07" axis="0 -0.0487222 0.998812"/>
                                                                                                    <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999755 0.0221259 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                    <body name="blade0/seg45" pos="2.4406 0 0">
                                                                                                      <inertial pos="1.14019 0 0" quat="0.99984 0.0178724 0 0" mass="66.2616" diaginertia="16.7269 33.6651 47.9439"/>
                                                                                                      <joint name="blade0/seg45/axial" type="slide" stiffness="4.86254e+08" axis="1 0 0"/>
                                                                                                      <joint name="blade0/seg45/flap" stiffness="1.57393e+07" axis="0 -0.999224 -0.0393992"/>
                                                                                                      <joint name="blade0/seg45/lag" stiffness="6.33137e+07" axis="0 -0.0393992 0.999224"/>
                                                                                                      <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999845 0.0175813 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                      <body name="blade0/seg46" pos="2.4406 0 0">
                                                                                                        <inertial pos="1.0868 0 0" quat="0.999907 0.013643 0 0" mass="40.0222" diaginertia="5.13978 19.5134 23.932"/>
                                                                                                        <joint name="blade0/seg46/axial" type="slide" stiffness="2.83716e+08" axis="1 0 0"/>
                                                                                                        <joint name="blade0/seg46/flap" stiffness="8.11279e+06" axis="0 -0.99953 -0.0306515"/>
                                                                                                        <joint name="blade0/seg46/lag" stiffness="3.42898e+07" axis="0 -0.0306515 0.99953"/>
                                                                                                        <geom size="1.2203 0.05 0.01" pos="1.2203 0 0" quat="0.999915 0.0130402 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.85 0.6 0.2 1" density="0"/>
                                                                                                        <body name="blade0/seg47" pos="2.4406 0 0">
                                                                                                          <inertial pos="0.544415 0 0" quat="0.999954 0.00961143 0 0" mass="10.1599" diaginertia="0.582162 1.25488 1.76105"/>
                                                                                                          <joint name="blade0/seg47/axial" type="slide" stiffness="1.09584e+08" axis="1 0 0"/>
                                                                                                          <joint name="blade0/seg47/flap" stiffness="1.22368e+06" axis="0 -0.999777 -0.0211399"/>
                                                                                                          <joint name="blade0/seg47/lag" stiffness="6.33665e+06" axis="0 -0.0211399 0.999777"/>
                                                                                                          <geom size="0.61015 0.05 0.01" pos="0.61015 0 0" quat="0.999957 0.00930653 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.3 0.5 0.8 1" density="0"/>
                                                                                                          <site name="blade0/tip" size="0.01" pos="1.2203 0 0"/>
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
    <general name="drive" joint="drive" ctrlrange="-10000 10000" ctrllimited="true" biastype="affine" gainprm="6.1965e+13" biasprm="0 0 -6.1965e+13"/>
  </actuator>
</mujoco>
