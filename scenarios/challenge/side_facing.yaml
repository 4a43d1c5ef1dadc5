name: challenge_side_facing
description: >
  Thesis challenge (f), side facing, and the front view. The target walks away down the open
  hall, stops and turns 90 degrees to the left, so that the robot sees it side-on (narrower, and
  the arms now in front of the shirt), stands for 3 s, then walks to the left across the robot's
  view (still side-on; the robot turns to keep it), turns to walk away again, and finally turns
  round to face the robot for 2.5 s before walking on. The tracker must keep the target through
  the changes of width and of what the camera sees of its clothes.
seed: 51
duration: 24
world: hall
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [0, 0, 0], max_speed: 1.2}
tracker: {type: stereo}
controller: {follow_distance: 1.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [2.0, 0.0]
    path:
      - {wait: 1.0}
      - {to: [6.0, 0], speed: 0.9}
      - {turn: 90, rate_dps: 90}
      - {wait: 3.0}
      - {to: [6.0, 2.5], speed: 0.7}
      - {turn: -90, rate_dps: 90}
      - {to: [10.0, 2.5], speed: 0.9}
      - {turn: 180, rate_dps: 120}
      - {wait: 2.5}
      - {turn: 180, rate_dps: 120}
      - {to: [14.0, 2.5], speed: 0.9}
expect:
  following: {distance_rms_error_max: 0.6, min_distance_min: 0.8}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0}
  safety: {collisions_max: 0}
