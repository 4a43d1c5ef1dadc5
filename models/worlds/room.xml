<!--
  room: a furnished living/meeting room, 8 m x 6 m, ceiling 2.7 m.

  Map (world frame, metres; x east, y north). Interior (wall inner faces): x in [-1.5, 6.5], y in [-3.0, 3.0].
    y= 3 +--[shelf x-1.3..0.7]---------------------------+door+--+   door: x in [5.1, 5.9] on y = 3.1
         |                      chair3 [ table ]            |  |   (leaf open inward along x = 5.86,
         |                     (3.2,1.9)(4.3,1.9)   [desk+monitor] y 2.1..3.0); a short dead-end
         |                          chair1  chair2  x5.8-6.5|     vestibule beyond, y 3.2..4.2
         |                          (3.8,1.2) (4.8,1.2) y0-1.2|
    y= 0 | R>  ====== free lane y in [-1.3, 0.8], x in [-1.0, 5.5] ======   |
         |                                          [cabinet] x6.0-6.5 y-2.2..-1.0
         |        [coffee table x1.0-2.0 y-1.9..-1.4]       |
    y=-3 +--[sofa x 0.3..2.7, y -3.0..-2.15]--------[plant (6.1,-2.6)]
        x=-1.5                                            x=6.5
  Robot start: (0, 0) facing +x. Free floor for people: the lane above, the strip x in [2.9, 5.6],
  y in [-2.8, 0.9] (between coffee table and cabinet), and x in [-1.3, 0.2], y in [-2.8, 2.4]
  (west end, in front of the shelf). Example loop: (1.5,0) -> (5,0) -> (5,-2.3) -> (3,-2.3)... keep
  0.4 m from furniture. Furniture top heights: table 0.76, chairs 0.47 (backs 0.97), sofa 0.44
  (back 0.92), coffee table 0.4, shelf 1.9, desk 0.75, cabinet 0.8.
  Static geoms: contype 1, conaffinity 1, group 0 (furniture too). ceiling: visual only (group 2).
-->
<mujoco model="room">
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
    <texture name="rm_sky" type="skybox" builtin="gradient" rgb1="0.8 0.8 0.8" rgb2="0.4 0.4 0.4" width="64" height="64"/>
    <texture name="rm_floor_tex" type="2d" builtin="checker" rgb1="0.55 0.38 0.24" rgb2="0.50 0.34 0.21"
             mark="random" random="0.08" markrgb="0.35 0.22 0.12" width="256" height="256"/>
    <material name="rm_floor" texture="rm_floor_tex" texrepeat="10 7" specular="0.2" reflectance="0"/>
    <texture name="rm_wall_tex" type="2d" builtin="flat" rgb1="0.88 0.85 0.74" mark="random" random="0.1"
             markrgb="0.72 0.69 0.6" width="256" height="256"/>
    <material name="rm_wall" texture="rm_wall_tex" texuniform="true" texrepeat="0.6 0.6" specular="0.05"/>
    <texture name="rm_wood_tex" type="2d" builtin="gradient" rgb1="0.62 0.44 0.27" rgb2="0.45 0.30 0.17"
             mark="random" random="0.05" markrgb="0.3 0.2 0.1" width="64" height="64"/>
    <material name="rm_wood" texture="rm_wood_tex" texuniform="true" texrepeat="2 2" specular="0.2"/>
    <texture name="rm_fabric_tex" type="2d" builtin="checker" rgb1="0.62 0.16 0.14" rgb2="0.55 0.13 0.12"
             width="64" height="64"/>
    <material name="rm_fabric_red" texture="rm_fabric_tex" texuniform="true" texrepeat="6 6" specular="0.05"/>
    <material name="rm_fabric_blue" rgba="0.18 0.3 0.5 1" specular="0.05"/>
    <material name="rm_dark" rgba="0.15 0.14 0.13 1" specular="0.1"/>
    <material name="rm_metal" rgba="0.6 0.62 0.65 1" specular="0.5"/>
    <material name="rm_door" rgba="0.75 0.68 0.55 1" specular="0.2"/>
    <material name="rm_screen" rgba="0.05 0.05 0.07 1" specular="0.8"/>
    <material name="rm_plant" rgba="0.2 0.45 0.18 1" specular="0.05"/>
    <material name="rm_book1" rgba="0.7 0.2 0.15 1"/>
    <material name="rm_book2" rgba="0.15 0.35 0.6 1"/>
    <material name="rm_book3" rgba="0.85 0.75 0.3 1"/>
    <material name="rm_ceiling" rgba="0.92 0.92 0.9 1" specular="0"/>
  </asset>

  <worldbody>
    <light name="rm_sun" directional="true" pos="2 0 6" dir="0.3 -0.2 -1" diffuse="0.45 0.45 0.42"
           specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="floor" type="plane" pos="2.5 0.6 0" size="4.5 3.8 2" material="rm_floor" class="static"/>
    <geom name="ceiling" type="box" pos="2.5 0.6 2.75" size="4.6 3.9 0.05" material="rm_ceiling"
          contype="0" conaffinity="0" group="2"/>
    <geom name="wall_south" type="box" pos="2.5 -3.1 1.35" size="4.2 0.1 1.35" material="rm_wall" class="static"/>
    <geom name="wall_west" type="box" pos="-1.6 0 1.35" size="0.1 3 1.35" material="rm_wall" class="static"/>
    <geom name="wall_east" type="box" pos="6.6 0 1.35" size="0.1 3 1.35" material="rm_wall" class="static"/>
    <geom name="wall_north_1" type="box" pos="1.7 3.1 1.35" size="3.4 0.1 1.35" material="rm_wall" class="static"/>
    <geom name="wall_north_2" type="box" pos="6.3 3.1 1.35" size="0.4 0.1 1.35" material="rm_wall" class="static"/>
    <geom name="wall_north_lintel" type="box" pos="5.5 3.1 2.35" size="0.4 0.1 0.35" material="rm_wall" class="static"/>
    <geom name="wall_outside" type="box" pos="5.5 4.3 1.35" size="1.1 0.1 1.35" material="rm_wall" class="static"/>
    <geom name="wall_outside_w" type="box" pos="4.5 3.7 1.35" size="0.1 0.5 1.35" material="rm_wall" class="static"/>
    <geom name="wall_outside_e" type="box" pos="6.5 3.7 1.35" size="0.1 0.5 1.35" material="rm_wall" class="static"/>
    <geom name="wall_skirting_south" type="box" pos="2.5 -2.99 0.05" size="4 0.01 0.05" material="rm_dark" class="static"/>
    <geom name="furniture_door" type="box" pos="5.86 2.55 1" size="0.02 0.44 1" material="rm_door" class="static"/>
    <geom name="furniture_door_handle" type="box" pos="5.82 2.2 1" size="0.02 0.06 0.012" material="rm_metal" class="static"/>
    <geom name="furniture_table_top" type="box" pos="4.3 1.9 0.74" size="0.7 0.4 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_table_leg0" type="box" pos="4.94 2.24 0.36" size="0.025 0.025 0.36" material="rm_dark" class="static"/>
    <geom name="furniture_table_leg1" type="box" pos="3.66 2.24 0.36" size="0.025 0.025 0.36" material="rm_dark" class="static"/>
    <geom name="furniture_table_leg2" type="box" pos="4.94 1.56 0.36" size="0.025 0.025 0.36" material="rm_dark" class="static"/>
    <geom name="furniture_table_leg3" type="box" pos="3.66 1.56 0.36" size="0.025 0.025 0.36" material="rm_dark" class="static"/>
    <geom name="furniture_chair1_seat" type="box" pos="3.8 1.2 0.45" size="0.22 0.22 0.025" material="rm_fabric_blue" class="static"/>
    <geom name="furniture_chair1_back" type="box" pos="3.8 1 0.72" size="0.22 0.02 0.25" material="rm_fabric_blue" class="static"/>
    <geom name="furniture_chair1_leg0" type="box" pos="3.99 1.39 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair1_leg1" type="box" pos="3.61 1.39 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair1_leg2" type="box" pos="3.99 1.01 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair1_leg3" type="box" pos="3.61 1.01 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair2_seat" type="box" pos="4.8 1.2 0.45" size="0.22 0.22 0.025" material="rm_fabric_blue" class="static"/>
    <geom name="furniture_chair2_back" type="box" pos="4.8 1 0.72" size="0.22 0.02 0.25" material="rm_fabric_blue" class="static"/>
    <geom name="furniture_chair2_leg0" type="box" pos="4.99 1.39 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair2_leg1" type="box" pos="4.61 1.39 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair2_leg2" type="box" pos="4.99 1.01 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair2_leg3" type="box" pos="4.61 1.01 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair3_seat" type="box" pos="3.2 1.9 0.45" size="0.22 0.22 0.025" material="rm_fabric_blue" class="static"/>
    <geom name="furniture_chair3_back" type="box" pos="3 1.9 0.72" size="0.02 0.22 0.25" material="rm_fabric_blue" class="static"/>
    <geom name="furniture_chair3_leg0" type="box" pos="3.39 2.09 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair3_leg1" type="box" pos="3.01 2.09 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair3_leg2" type="box" pos="3.39 1.71 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_chair3_leg3" type="box" pos="3.01 1.71 0.21" size="0.018 0.018 0.21" material="rm_metal" class="static"/>
    <geom name="furniture_sofa_base" type="box" pos="1.5 -2.55 0.22" size="1 0.4 0.22" material="rm_fabric_red" class="static"/>
    <geom name="furniture_sofa_back" type="box" pos="1.5 -2.88 0.5" size="1 0.1 0.42" material="rm_fabric_red" class="static"/>
    <geom name="furniture_sofa_arm_w" type="box" pos="0.4 -2.55 0.32" size="0.1 0.42 0.32" material="rm_fabric_red" class="static"/>
    <geom name="furniture_sofa_arm_e" type="box" pos="2.6 -2.55 0.32" size="0.1 0.42 0.32" material="rm_fabric_red" class="static"/>
    <geom name="furniture_coffee_table" type="box" pos="1.5 -1.65 0.2" size="0.5 0.25 0.2" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_side_w" type="box" pos="-1.3 2.8 0.95" size="0.02 0.18 0.95" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_side_e" type="box" pos="0.7 2.8 0.95" size="0.02 0.18 0.95" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_back" type="box" pos="-0.3 2.97 0.95" size="1 0.01 0.95" material="rm_dark" class="static"/>
    <geom name="furniture_shelf_board0" type="box" pos="-0.3 2.8 0.02" size="0.98 0.18 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_books0a" type="box" pos="-0.95 2.8 0.18" size="0.3 0.14 0.14" material="rm_book1" class="static"/>
    <geom name="furniture_shelf_books0b" type="box" pos="0.05 2.8 0.15" size="0.25 0.14 0.11" material="rm_book2" class="static"/>
    <geom name="furniture_shelf_board1" type="box" pos="-0.3 2.8 0.5" size="0.98 0.18 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_books1a" type="box" pos="-0.85 2.8 0.66" size="0.3 0.14 0.14" material="rm_book2" class="static"/>
    <geom name="furniture_shelf_books1b" type="box" pos="-0.05 2.8 0.63" size="0.25 0.14 0.11" material="rm_book3" class="static"/>
    <geom name="furniture_shelf_board2" type="box" pos="-0.3 2.8 1" size="0.98 0.18 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_books2a" type="box" pos="-0.75 2.8 1.16" size="0.3 0.14 0.14" material="rm_book3" class="static"/>
    <geom name="furniture_shelf_books2b" type="box" pos="-0.15 2.8 1.13" size="0.25 0.14 0.11" material="rm_book1" class="static"/>
    <geom name="furniture_shelf_board3" type="box" pos="-0.3 2.8 1.5" size="0.98 0.18 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_shelf_books3a" type="box" pos="-0.65 2.8 1.66" size="0.3 0.14 0.14" material="rm_book1" class="static"/>
    <geom name="furniture_shelf_books3b" type="box" pos="-0.25 2.8 1.63" size="0.25 0.14 0.11" material="rm_book2" class="static"/>
    <geom name="furniture_shelf_board4" type="box" pos="-0.3 2.8 1.88" size="0.98 0.18 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_cabinet" type="box" pos="6.25 -1.6 0.4" size="0.22 0.6 0.4" material="rm_wood" class="static"/>
    <geom name="furniture_plant_pot" type="cylinder" pos="6.1 -2.6 0.2" size="0.18 0.2" material="rm_dark" class="static"/>
    <geom name="furniture_plant" type="ellipsoid" pos="6.1 -2.6 0.75" size="0.3 0.3 0.4" material="rm_plant" class="static"/>
    <geom name="furniture_desk" type="box" pos="6.15 0.6 0.73" size="0.33 0.6 0.02" material="rm_wood" class="static"/>
    <geom name="furniture_desk_side_n" type="box" pos="6.15 1.18 0.36" size="0.3 0.02 0.36" material="rm_wood" class="static"/>
    <geom name="furniture_desk_side_s" type="box" pos="6.15 0.02 0.36" size="0.3 0.02 0.36" material="rm_wood" class="static"/>
    <geom name="furniture_monitor" type="box" pos="6.3 0.6 1" size="0.02 0.28 0.17" material="rm_screen" class="static"/>
  </worldbody>
</mujoco>
