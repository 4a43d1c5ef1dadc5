<!-- One 1.75 m person standing on a floor, for looking at the body model:
       mujoco-simulate models/person.xml
     GENERATED from sim/person_model.cc (personMjcf) by tests/sim/person_test.cc; do not edit.
     Regenerate: FOLLOWSIM_UPDATE_PERSON_XML=1 build/tests/sim_tests \
                   --gtest_filter=PersonModel.CommittedPersonXmlIsUpToDate -->
<mujoco model="person">
  <visual>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.5 0.5 0.5"/>
  </visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.45 0.45 0.42" rgb2="0.6 0.6 0.57"
             width="256" height="256"/>
    <material name="floor" texture="checker" texrepeat="5 5"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 5" dir="0.3 0.5 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="floor"/>
    <camera name="front" pos="4 0 1" xyaxes="0 1 0 0 0 1" fovy="60"/>
    <body name="person_pelvis" mocap="true" pos="0 0 0.9274" quat="1 0 0 0">
      <geom name="person_pelvis" type="ellipsoid" pos="0 0 0.0525" size="0.1138 0.182 0.1138" rgba="0.15 0.15 0.2 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_torso" mocap="true" pos="0 0 1.0499" quat="1 0 0 0">
      <geom name="person_torso" type="ellipsoid" pos="0 0 0.2013" size="0.112 0.21 0.2625" rgba="0.2 0.3 0.7 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_head" mocap="true" pos="0 0 1.4524" quat="1 0 0 0">
      <geom name="person_head" type="ellipsoid" pos="0 0 0.1575" size="0.1085 0.0927 0.14" rgba="0.85 0.65 0.5 1" contype="0" conaffinity="2" group="2"/>
      <geom name="person_head_1" type="ellipsoid" pos="-0.013 0 0.2079" size="0.1172 0.102 0.0952" rgba="0.15 0.1 0.05 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_upper_arm_l" mocap="true" pos="0 0.175 1.4314" quat="0.9981 0.061 0 0">
      <geom name="person_upper_arm_l" type="capsule" fromto="0 0 -0.0123 0 0 -0.3255" size="0.0613" rgba="0.2 0.3 0.7 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_lower_arm_l" mocap="true" pos="0 0.2147 1.1083" quat="0.9927 0.0607 -0.1043 -0.0064">
      <geom name="person_lower_arm_l" type="capsule" fromto="0 0 0 0 0 -0.4025" size="0.042" rgba="0.85 0.65 0.5 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_upper_arm_r" mocap="true" pos="0 -0.175 1.4314" quat="0.9981 -0.061 0 0">
      <geom name="person_upper_arm_r" type="capsule" fromto="0 0 -0.0123 0 0 -0.3255" size="0.0613" rgba="0.2 0.3 0.7 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_lower_arm_r" mocap="true" pos="0 -0.2147 1.1083" quat="0.9927 -0.0607 -0.1043 0.0064">
      <geom name="person_lower_arm_r" type="capsule" fromto="0 0 0 0 0 -0.4025" size="0.042" rgba="0.85 0.65 0.5 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_thigh_l" mocap="true" pos="0 0.0875 0.9274" quat="1 0.0087 0 0">
      <geom name="person_thigh_l" type="capsule" fromto="0 0 0 0 0 -0.4288" size="0.0927" rgba="0.15 0.15 0.2 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_shin_l" mocap="true" pos="0 0.095 0.4987" quat="1 0.0087 0 0">
      <geom name="person_shin_l" type="capsule" fromto="0 0 0 0 0 -0.3895" size="0.0683" rgba="0.15 0.15 0.2 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_foot_l" mocap="true" pos="0 0.1025 0.0683" quat="0.999 0 0 0.0436">
      <geom name="person_foot_l" type="box" pos="0.0718 0 -0.0307" size="0.133 0.0481 0.0375" rgba="0.08 0.08 0.08 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_thigh_r" mocap="true" pos="0 -0.0875 0.9274" quat="1 -0.0087 0 0">
      <geom name="person_thigh_r" type="capsule" fromto="0 0 0 0 0 -0.4288" size="0.0927" rgba="0.15 0.15 0.2 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_shin_r" mocap="true" pos="0 -0.095 0.4987" quat="1 -0.0087 0 0">
      <geom name="person_shin_r" type="capsule" fromto="0 0 0 0 0 -0.3895" size="0.0683" rgba="0.15 0.15 0.2 1" contype="0" conaffinity="2" group="2"/>
    </body>
    <body name="person_foot_r" mocap="true" pos="0 -0.1025 0.0683" quat="0.999 0 0 -0.0436">
      <geom name="person_foot_r" type="box" pos="0.0718 0 -0.0307" size="0.133 0.0481 0.0375" rgba="0.08 0.08 0.08 1" contype="0" conaffinity="2" group="2"/>
    </body>
  </worldbody>
</mujoco>
