<!--
  hallway: an office corridor with an L-shaped 90-degree corner, square pillars, a pillared lobby
  and doorways into side rooms. Walls 3 m high (0.2 m thick), ceiling at 3 m.

  Map (world frame, metres; x east, y north). Coordinates are wall CENTRE lines; clear widths given.
                                                            y=16 +--------+ wall_b_north
                                                                 |   B    |
                                                                 |        |  corridor B: x in [24.3, 26.9]
                                                                 |[p]  [p]|  (2.6 m clear), y from 1.4 to 15.9
                                                                 |       door -> room E x[27,31] y[5,11],
                                                                 |[p]  [p]|         doorway y in [7.6, 8.4] at x = 27
       +-- room N1 --+   +--room N2--+                           |        |
       | x[4,9]      |   | x[11,15]  |                           |        |
       | y[1.5,5.5]  |   | y[2.3,6.3]|                           |        |
  +----+--door--+[p]-+---+-door+-----+----[p]----------[p]-------+ inner  |  inner corner (24.3, 1.4)
  | R>    [p]            : lobby  #  :                                    |
  +-----[p]--------[p]---+-door+-----+----[p]----------[p]----------------+  outer corner (26.9, -1.4)
  x=-4                   | room S2   |                                  x=27
                         | x[11,15] y[-6.3,-2.3]

  Corridor A: x from -3.9 to 26.9, y in [-1.4, 1.4] (2.8 m clear), centre line y = 0.
    Robot start: (0, 0) facing +x (any point on y = 0 with x in [-3, 10] is a good start).
    Wall pillars 0.4 x 0.4 (protrude 0.3 m, clear width 2.2 m beside them):
      north side y = 1.3 at x = 2, 9.8, 18, 22; south side y = -1.3 at x = 2, 8, 18, 22.
    Doorway into room N1: x in [6.1, 6.9] on y = 1.5 (room N1 interior x[4.1,8.9] y[1.6,5.4]).
  Lobby: x in [11.1, 14.9], corridor widened to y in [-2.2, 2.2].
    pillar_occluder: free-standing 0.8 x 0.8 square pillar centred (13, 0) (x[12.6,13.4], y[-0.4,0.4]);
      passages beside it y in [0.4, 2.2] and [-2.2, -0.4].
    Lobby doorways: x in [13.3, 14.1] on y = 2.3 (room N2) and on y = -2.3 (room S2).
  PILLAR OCCLUSION SPOT: a robot at (11.8..12.0, 0) facing +x (camera 1.5-1.9 m from the crossing line)
    loses a person who walks past behind pillar_occluder along x = 13.7 (e.g. from the N2 doorway
    (13.7, 3.0) to the S2 doorway (13.7, -3.0)): fully hidden (0.22 m body radius, 2-D check) for
    |y| < 0.78 with the robot at x = 11.8 and |y| < 1.0 at x = 12.0, i.e. 1.5-2.0 s at 1.0 m/s.
    Use it as: the target stops in the north passage (e.g. at (13.7, 1.6)) with the robot halted
    1.5-2 m behind it at (11.8, 0.3..0), then walks south past the pillar to the S2 doorway; or a
    second person crosses there while the robot waits. Note: a robot that drives straight at a
    person 1.5-2 m ahead cannot be fully hidden from them by a pillar without heading into it
    (2-D sweep of paths and pillar sizes up to 1.2 m); full occlusion needs the person to move
    across the robot's view, as here.
  L corner: corridor A ends at the east wall x = 27; corridor B turns north (left) from
    x in [24.3, 26.9]. Inner corner (24.3, 1.4), outer corner (26.9, -1.4). Turn path example:
    (20, 0) -> (25.6, 0) -> (25.6, 14); the inner corner wall hides a person who has turned from a
    robot still in corridor A west of x ~ 23.
  Corridor B wall pillars 0.4 x 0.4: west side x = 24.4 at y = 6, 11; east side x = 26.8 at y = 4, 12.5.
  Static geoms: contype 1, conaffinity 1, group 0. ceiling: visual only (group 2, no contacts).
-->
<mujoco model="hallway">
  <compiler angle="degree"/>
  <option timestep="0.002" integrator="Euler"/>
  <include file="../robot.xml"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="2048" offsamples="0" numslices="14" numstacks="8" numquads="1"/>
    <map znear="0.01" zfar="60"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.35 0.35 0.35" specular="0.05 0.05 0.05"/>
  </visual>

  <default>
    <default class="static">
      <geom contype="1" conaffinity="1" group="0"/>
    </default>
  </default>

  <asset>
    <texture name="hw_sky" type="skybox" builtin="gradient" rgb1="0.8 0.8 0.8" rgb2="0.4 0.4 0.4" width="64" height="64"/>
    <texture name="hw_floor_tex" type="2d" builtin="checker" rgb1="0.55 0.50 0.44" rgb2="0.47 0.43 0.38"
             mark="random" random="0.05" markrgb="0.3 0.28 0.25" width="512" height="512"/>
    <material name="hw_floor" texture="hw_floor_tex" texrepeat="36 24" specular="0.1" reflectance="0"/>
    <texture name="hw_wall_tex" type="2d" builtin="flat" rgb1="0.86 0.84 0.78" mark="random" random="0.1"
             markrgb="0.7 0.68 0.62" width="256" height="256"/>
    <material name="hw_wall" texture="hw_wall_tex" texuniform="true" texrepeat="0.6 0.6" specular="0.05"/>
    <texture name="hw_pillar_tex" type="2d" builtin="checker" rgb1="0.45 0.52 0.60" rgb2="0.40 0.47 0.55"
             mark="random" random="0.1" markrgb="0.3 0.35 0.4" width="128" height="128"/>
    <material name="hw_pillar" texture="hw_pillar_tex" texuniform="true" texrepeat="2 2" specular="0.1"/>
    <material name="hw_ceiling" rgba="0.9 0.9 0.9 1" specular="0"/>
  </asset>

  <worldbody>
    <light name="hw_sun" directional="true" pos="12 4 10" dir="0.2 0.3 -1" diffuse="0.45 0.45 0.42"
           specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="floor" type="plane" pos="13.5 5 0" size="18 12 6" material="hw_floor" class="static"/>
    <geom name="ceiling" type="box" pos="13.5 5 3.05" size="18 12 0.05" material="hw_ceiling"
          contype="0" conaffinity="0" group="2"/>
    <geom name="wall_a_north_1" type="box" pos="1 1.5 1.5" size="5.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_a_north_2" type="box" pos="9 1.5 1.5" size="2.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_a_north_3" type="box" pos="19.6 1.5 1.5" size="4.7 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_a_south_1" type="box" pos="3.5 -1.5 1.5" size="7.6 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_a_south_2" type="box" pos="21 -1.5 1.5" size="6.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_a_west" type="box" pos="-4 0 1.5" size="0.1 1.6 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_jog_nw" type="box" pos="11 1.9 1.5" size="0.1 0.5 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_jog_ne" type="box" pos="15 1.9 1.5" size="0.1 0.5 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_jog_sw" type="box" pos="11 -1.9 1.5" size="0.1 0.5 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_jog_se" type="box" pos="15 -1.9 1.5" size="0.1 0.5 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_north_1" type="box" pos="12.1 2.3 1.5" size="1.2 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_north_2" type="box" pos="14.6 2.3 1.5" size="0.5 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_south_1" type="box" pos="12.1 -2.3 1.5" size="1.2 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_lobby_south_2" type="box" pos="14.6 -2.3 1.5" size="0.5 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_b_east_1" type="box" pos="27 3 1.5" size="0.1 4.6 1.5" material="hw_wall" class="static"/>
    <geom name="wall_b_east_2" type="box" pos="27 12.25 1.5" size="0.1 3.85 1.5" material="hw_wall" class="static"/>
    <geom name="wall_b_west" type="box" pos="24.2 8.75 1.5" size="0.1 7.35 1.5" material="hw_wall" class="static"/>
    <geom name="wall_b_north" type="box" pos="25.6 16 1.5" size="1.5 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_n1_west" type="box" pos="4 3.5 1.5" size="0.1 2.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_n1_east" type="box" pos="9 3.5 1.5" size="0.1 2.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_n1_north" type="box" pos="6.5 5.5 1.5" size="2.6 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_n2_north" type="box" pos="13 6.3 1.5" size="2.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_n2_west" type="box" pos="11 4.3 1.5" size="0.1 2.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_n2_east" type="box" pos="15 4.3 1.5" size="0.1 2.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_s2_south" type="box" pos="13 -6.3 1.5" size="2.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_s2_west" type="box" pos="11 -4.3 1.5" size="0.1 2.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_s2_east" type="box" pos="15 -4.3 1.5" size="0.1 2.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_e_south" type="box" pos="29 5 1.5" size="2.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_e_north" type="box" pos="29 11 1.5" size="2.1 0.1 1.5" material="hw_wall" class="static"/>
    <geom name="wall_room_e_east" type="box" pos="31 8 1.5" size="0.1 3.1 1.5" material="hw_wall" class="static"/>
    <geom name="pillar_a_n_1" type="box" pos="2 1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_s_1" type="box" pos="2 -1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_n_2" type="box" pos="9.8 1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_s_2" type="box" pos="8 -1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_n_3" type="box" pos="18 1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_s_3" type="box" pos="18 -1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_n_4" type="box" pos="22 1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_a_s_4" type="box" pos="22 -1.3 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_b_w_1" type="box" pos="24.4 6 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_b_e_1" type="box" pos="26.8 4 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_b_w_2" type="box" pos="24.4 11 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_b_e_2" type="box" pos="26.8 12.5 1.5" size="0.2 0.2 1.5" material="hw_pillar" class="static"/>
    <geom name="pillar_occluder" type="box" pos="13 0 1.5" size="0.4 0.4 1.5" material="hw_pillar" class="static"/>
  </worldbody>
</mujoco>
