name: hallway_doorway_follow
description: >
  The target walks east along corridor A of the hallway, turns left through the 0.8 m doorway
  into room N1 and walks to the room's far corner; the robot follows at 1.5 m with the path
  follower (the target's breadcrumbs, a dynamic window planner over a 360-beam laser), so it
  turns where the target turned instead of driving at it through the wall, and passes the door
  frame with some 0.2 m to spare on each side. The oracle tracker (ground truth): this scene is
  about getting round things.
seed: 5
duration: 18
world: hallway
camera: {width: 320, height: 240, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}  # the oracle needs no detail
robot:
  start: [2.5, 0, 0]
  max_speed: 1.2
  scan: {source: laser, beams: 360, fov_deg: 360, range_max: 10, noise_sigma: 0.01, height: 0.27}
tracker: {type: oracle}
controller: {type: path_follower, follow_distance: 1.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [4.2, 0.0]
    path:
      - {wait: 1.0}
      - {to: [6.5, 0.0], speed: 1.0}
      - {to: [6.5, 3.4], speed: 0.9}
      - {to: [5.0, 4.6], speed: 0.8}
      - {wait: 4.0}
expect:
  following: {distance_rms_error_max: 0.5}
  safety: {collisions_max: 0, robot_caused_collisions_max: 0}
