name: hall_crowd_path
description: >
  The target walks the length of the hall through a crowd of 20 reactive walkers (social force:
  they steer round each other, the pillars, the target and the robot); the robot follows at
  1.5 m with the path follower over a 360-beam laser, which tracks the walkers in the scan and
  gives way only to those it would walk into (time to collision), passing oncoming ones on the
  right. 20 walkers, the low end of issue 14's 20-40: with 40, walkers cross between robot and
  target every few seconds, hide it from the camera and make the robot give way, and the RMS
  distance error depends on the draw of the crowd (0.17 to 3.1 m over crowd seeds 1-6, measured;
  see README "People in the scan"); with 20 it is 0.16-0.38 m over crowd seeds 1-8 and 10 and
  0.82 m on seed 9 (a walker crosses between robot and target in the first 2 s, and the robot
  needs 10 s at its top speed to make up the 1.5 m lost); this file's seed 3 gives 0.20 m.
  The oracle tracker: this scene is about the people.
seed: 3
duration: 24
world: hall
camera: {width: 320, height: 240, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}  # the oracle needs no detail
robot:
  start: [0, 0, 0]
  max_speed: 1.2
  scan: {source: laser, beams: 360, fov_deg: 360, range_max: 10, noise_sigma: 0.01, height: 0.27}
tracker: {type: oracle}
controller: {type: path_follower, follow_distance: 1.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [2.0, 0.0]
    path:
      - {wait: 1.0}
      - {to: [20, 0], speed: 1.0}
      - {wait: 2.0}
crowd: {count: 20, region: [-3, -8.5, 23, 8.5], speed: [0.8, 1.4]}
expect:
  following: {distance_rms_error_max: 0.5}
  safety: {robot_caused_collisions_max: 0, min_bystander_distance_min: 0.6}
