<!--
  hall: an open exhibition hall, 30 m x 20 m, ceiling 5 m.

  Map (world frame, metres; x east, y north, z up)
        y
     10 +==================================================+  wall_north (y = 10)
        |                                                  |
      6 |        [p]             [p]             [p]       |  pillar_nw (5,6)  pillar_n (12,6)  pillar_ne (19,6)
        |                                                  |
      0 |  R>                                              |  robot start (0,0) facing +x
        |                                                  |
     -6 |        [p]             [p]             [p]       |  pillar_sw (5,-6) pillar_s (12,-6) pillar_se (19,-6)
        |                                                  |
    -10 +==================================================+  wall_south (y = -10)
       -5                                                  25  x
     wall_west (x = -5)                              wall_east (x = 25)

  Walkable interior: x in [-4.9, 24.9], y in [-9.9, 9.9] (wall inner faces); keep paths
  0.5 m off walls. Pillars are round columns r = 0.3 m at the six points above, and
  pillar_square, a 0.8 m x 0.8 m column centred at (2.2, 4.5) for occlusion scenarios. The strip
  y in [-3.5, 3.5] is completely free: a straight 28 m walk along y = 0 from x = -3 to x = 24 is
  clear, and so are loops such as (2,0) -> (20,0) -> (20,3) -> (2,3).
  Robot: starts at the origin facing +x (any free point works; keep 0.4 m clear of obstacles).
  Static geoms: contype 1, conaffinity 1, group 0. ceiling: visual only (group 2, no contacts).
-->
<mujoco model="hall">
  <compiler angle="degree"/>
  <option timestep="0.002" integrator="Euler"/>
  <include file="../robot.xml"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="2048" offsamples="0" numslices="14" numstacks="8" numquads="1"/>
    <map znear="0.01" zfar="60"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
  </visual>

  <asset>
    <texture name="hall_sky" type="skybox" builtin="gradient" rgb1="0.75 0.8 0.85" rgb2="0.35 0.4 0.45"
             width="64" height="64"/>
    <texture name="hall_floor_tex" type="2d" builtin="checker" rgb1="0.62 0.60 0.56" rgb2="0.52 0.50 0.47"
             mark="random" random="0.04" markrgb="0.35 0.34 0.32" width="512" height="512"/>
    <material name="hall_floor" texture="hall_floor_tex" texrepeat="15 10" specular="0.1" shininess="0.1"
              reflectance="0"/>
    <texture name="hall_wall_tex" type="2d" builtin="flat" rgb1="0.80 0.78 0.72" mark="random" random="0.08"
             markrgb="0.62 0.60 0.55" width="256" height="256"/>
    <material name="hall_wall" texture="hall_wall_tex" texuniform="true" texrepeat="0.5 0.5" specular="0.05"/>
    <texture name="hall_panel_tex" type="2d" builtin="checker" rgb1="0.30 0.42 0.55" rgb2="0.26 0.37 0.50"
             mark="edge" markrgb="0.15 0.2 0.25" width="256" height="256"/>
    <material name="hall_panel" texture="hall_panel_tex" texuniform="true" texrepeat="0.5 0.5" specular="0.1"/>
    <texture name="hall_concrete_tex" type="2d" builtin="flat" rgb1="0.70 0.70 0.70" mark="random"
             random="0.15" markrgb="0.5 0.5 0.5" width="128" height="128"/>
    <material name="hall_concrete" texture="hall_concrete_tex" texuniform="true" texrepeat="1 1" specular="0.1"/>
    <material name="hall_ceiling" rgba="0.85 0.86 0.88 1" specular="0"/>
    <material name="hall_trim" rgba="0.25 0.25 0.27 1" specular="0.1"/>
  </asset>

  <worldbody>
    <light name="hall_sun" directional="true" pos="0 0 10" dir="0.3 0.2 -1" diffuse="0.55 0.55 0.52"
           specular="0.1 0.1 0.1" castshadow="true"/>
    <light name="hall_fill" directional="true" pos="0 0 10" dir="-0.4 -0.3 -1" diffuse="0.2 0.2 0.22"
           specular="0 0 0" castshadow="false"/>

    <geom name="floor" type="plane" pos="10 0 0" size="15 10 5" material="hall_floor"
          contype="1" conaffinity="1" group="0"/>
    <geom name="ceiling" type="box" pos="10 0 5.05" size="15.2 10.2 0.05" material="hall_ceiling"
          contype="0" conaffinity="0" group="2"/>

    <!-- outer walls (0.2 m thick, 5 m high; inner faces at x = -4.9 / 24.9, y = -9.9 / 9.9) -->
    <geom name="wall_north" type="box" pos="10 10 2.5" size="15.1 0.1 2.5" material="hall_wall"
          contype="1" conaffinity="1" group="0"/>
    <geom name="wall_south" type="box" pos="10 -10 2.5" size="15.1 0.1 2.5" material="hall_wall"
          contype="1" conaffinity="1" group="0"/>
    <geom name="wall_east" type="box" pos="25 0 2.5" size="0.1 9.9 2.5" material="hall_wall"
          contype="1" conaffinity="1" group="0"/>
    <geom name="wall_west" type="box" pos="-5 0 2.5" size="0.1 9.9 2.5" material="hall_wall"
          contype="1" conaffinity="1" group="0"/>
    <!-- dado panels along the lower walls: texture for stereo, a visual horizon -->
    <geom name="wall_panel_north" type="box" pos="10 9.88 0.6" size="14.88 0.02 0.6" material="hall_panel"
          contype="1" conaffinity="1" group="0"/>
    <geom name="wall_panel_south" type="box" pos="10 -9.88 0.6" size="14.88 0.02 0.6" material="hall_panel"
          contype="1" conaffinity="1" group="0"/>
    <geom name="wall_panel_east" type="box" pos="24.88 0 0.6" size="0.02 9.86 0.6" material="hall_panel"
          contype="1" conaffinity="1" group="0"/>
    <geom name="wall_panel_west" type="box" pos="-4.88 0 0.6" size="0.02 9.86 0.6" material="hall_panel"
          contype="1" conaffinity="1" group="0"/>

    <!-- round columns r = 0.3 m, floor to ceiling -->
    <geom name="pillar_nw" type="cylinder" pos="5 6 2.5" size="0.3 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>
    <geom name="pillar_n" type="cylinder" pos="12 6 2.5" size="0.3 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>
    <geom name="pillar_ne" type="cylinder" pos="19 6 2.5" size="0.3 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>
    <geom name="pillar_sw" type="cylinder" pos="5 -6 2.5" size="0.3 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>
    <geom name="pillar_s" type="cylinder" pos="12 -6 2.5" size="0.3 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>
    <geom name="pillar_se" type="cylinder" pos="19 -6 2.5" size="0.3 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>

    <!-- a square column in the open floor, for occlusion scenarios -->
    <geom name="pillar_square" type="box" pos="2.2 4.5 2.5" size="0.4 0.4 2.5" material="hall_concrete"
          contype="1" conaffinity="1" group="0"/>

  </worldbody>
</mujoco>
