<!--
  followsim differential-drive service robot, meant to be <include>d by a world:
      <include file="../robot.xml"/>
  (MuJoCo resolves include paths relative to the directory of the MAIN model file.)

  Geometry (robot frame: x forward, y left, z up; origin on the floor midway between the wheels)
    wheel radius            0.080 m   (hinge axis +y for BOTH wheels: positive rotation drives forward)
    wheel separation        0.380 m   (wheel centres at y = +0.19 / -0.19, axle height z = 0.08)
    footprint               0.57 m long (bumpers) x 0.40 m wide (bumpers; wheel outer faces at +-0.205); chassis 0.50 x 0.32
    casters                 two frictionless spheres r = 0.04 at x = +0.19 / -0.19 (condim 1, priority 1)
    mass                    ~25.5 kg total (chassis 19 kg, wheels 1.5 kg each)
    cameras                 left_camera (0.11, +0.06, 1.00), right_camera (0.11, -0.06, 1.00):
                            baseline 0.12 m, parallel, looking along robot +x, image up = +z, fovy 60 deg
  Drive
    left_wheel_motor / right_wheel_motor: <velocity> on the wheel hinges, kv = 6 N m s/rad,
    ctrl = wheel speed in rad/s, ctrlrange +-30 rad/s (2.4 m/s), torque limited to +-2 N m per wheel
    (about 1.8 m/s^2 top acceleration; 95 % of 1.2 m/s in 0.73 s; steady speed within 0.2 %).
    Turning in place reaches ~95 % of the commanded yaw rate (tyre scrub loads the motors).
    Body speed v, yaw rate w  ->  ctrl_left = (v - w*0.19)/0.08, ctrl_right = (v + w*0.19)/0.08.

  Names the simulator relies on: body robot_base (freejoint robot_free), bodies left_wheel_body /
  right_wheel_body, joints left_wheel / right_wheel, geoms left_wheel_geom / right_wheel_geom,
  actuators left_wheel_motor / right_wheel_motor, cameras left_camera / right_camera.
  Collision: every robot geom contype=3 conaffinity=1 (hits the static world, bit 1, and people, bit 2);
  robot geoms are in group 1. Other names are prefixed robot_.
-->
<mujoco model="robot">
  <default>
    <default class="robot_geom">
      <geom contype="3" conaffinity="1" group="1" condim="3" friction="0.8 0.005 0.0001"/>
      <default class="robot_wheel">
        <geom type="cylinder" size="0.08 0.015" friction="1.0 0.005 0.0001" material="robot_tyre"/>
        <joint type="hinge" axis="0 1 0" armature="0.003" damping="0.005"/>
      </default>
      <default class="robot_caster">
        <geom type="sphere" size="0.04" condim="1" priority="1" material="robot_dark"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="robot_shell" rgba="0.92 0.93 0.95 1" specular="0.4" shininess="0.5"/>
    <material name="robot_accent" rgba="0.10 0.45 0.85 1" specular="0.3" shininess="0.4"/>
    <material name="robot_dark" rgba="0.18 0.19 0.21 1" specular="0.2"/>
    <material name="robot_tyre" rgba="0.08 0.08 0.08 1" specular="0.1"/>
    <material name="robot_hub" rgba="0.65 0.67 0.70 1" specular="0.5"/>
    <material name="robot_screen" rgba="0.05 0.12 0.20 1" specular="0.8" shininess="0.9" emission="0.3"/>
    <material name="robot_lens" rgba="0.02 0.02 0.02 1" specular="0.9" shininess="0.9"/>
  </asset>

  <worldbody>
    <body name="robot_base" pos="0 0 0">
      <freejoint name="robot_free"/>
      <!-- chassis and trim -->
      <geom name="robot_chassis" class="robot_geom" type="box" size="0.25 0.16 0.125" pos="0 0 0.175"
            mass="19" material="robot_shell"/>
      <geom name="robot_deck" class="robot_geom" type="box" size="0.235 0.15 0.012" pos="0 0 0.312"
            mass="0.5" material="robot_dark"/>
      <geom name="robot_stripe" class="robot_geom" type="box" size="0.252 0.162 0.015" pos="0 0 0.24"
            mass="0.1" material="robot_accent"/>
      <geom name="robot_bumper_front" class="robot_geom" type="box" size="0.02 0.2 0.04" pos="0.265 0 0.1"
            mass="0.3" material="robot_dark"/>
      <geom name="robot_bumper_rear" class="robot_geom" type="box" size="0.02 0.2 0.04" pos="-0.265 0 0.1"
            mass="0.3" material="robot_dark"/>
      <!-- mast, screen, camera bar -->
      <geom name="robot_mast" class="robot_geom" type="cylinder" fromto="0.05 0 0.32 0.05 0 0.98" size="0.025"
            mass="1.2" material="robot_hub"/>
      <geom name="robot_screen" class="robot_geom" type="box" size="0.012 0.11 0.075" pos="0.085 0 0.78"
            euler="0 -20 0" mass="0.4" material="robot_screen"/>
      <geom name="robot_camera_bar" class="robot_geom" type="box" size="0.025 0.1 0.022" pos="0.075 0 1.0"
            mass="0.4" material="robot_dark"/>
      <geom name="robot_left_lens" class="robot_geom" type="cylinder" size="0.013 0.006" pos="0.1 0.06 1.0"
            euler="0 90 0" mass="0.02" material="robot_lens"/>
      <geom name="robot_right_lens" class="robot_geom" type="cylinder" size="0.013 0.006" pos="0.1 -0.06 1.0"
            euler="0 90 0" mass="0.02" material="robot_lens"/>
      <camera name="left_camera" pos="0.11 0.06 1.0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
      <camera name="right_camera" pos="0.11 -0.06 1.0" xyaxes="0 -1 0 0 0 1" fovy="60"/>
      <!-- passive casters: frictionless ball casters (priority 1 makes condim 1 win over the floor) -->
      <geom name="robot_caster_front" class="robot_caster" pos="0.19 0 0.04" mass="0.1"/>
      <geom name="robot_caster_rear" class="robot_caster" pos="-0.19 0 0.04" mass="0.1"/>
      <site name="robot_center" pos="0 0 0" size="0.01" group="5"/>

      <body name="left_wheel_body" pos="0 0.19 0.08">
        <joint name="left_wheel" class="robot_wheel"/>
        <geom name="left_wheel_geom" class="robot_wheel" euler="90 0 0" mass="1.5"/>
        <geom name="robot_left_hub" class="robot_geom" type="cylinder" size="0.035 0.017" euler="90 0 0"
              mass="0.01" material="robot_hub"/>
      </body>
      <body name="right_wheel_body" pos="0 -0.19 0.08">
        <joint name="right_wheel" class="robot_wheel"/>
        <geom name="right_wheel_geom" class="robot_wheel" euler="90 0 0" mass="1.5"/>
        <geom name="robot_right_hub" class="robot_geom" type="cylinder" size="0.035 0.017" euler="90 0 0"
              mass="0.01" material="robot_hub"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude name="robot_wheels_exclude" body1="left_wheel_body" body2="right_wheel_body"/>
  </contact>

  <actuator>
    <velocity name="left_wheel_motor" joint="left_wheel" kv="6" ctrllimited="true" ctrlrange="-30 30"
              forcelimited="true" forcerange="-2 2"/>
    <velocity name="right_wheel_motor" joint="right_wheel" kv="6" ctrllimited="true" ctrlrange="-30 30"
              forcelimited="true" forcerange="-2 2"/>
  </actuator>
</mujoco>
