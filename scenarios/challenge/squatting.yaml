name: challenge_squatting
description: >
  Thesis challenge (d), squatting. The target walks away down the open hall, stops, squats for
  2.5 s (as if picking something up from the floor), stands up, walks on, and squats once more
  for 2 s further on; the robot follows at 1.5 m and waits while the target is down. The
  tracker's box must shrink with the squatting person (success at IoU 0.5) and it must not lose
  the target while its shape and the height of its shirt change.
seed: 41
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
      - {to: [7.5, 0], speed: 0.9}
      - {wait: 1.5}
      - {squat: 2.5}
      - {wait: 1.0}
      - {to: [12.0, 0], speed: 0.9}
      - {wait: 1.0}
      - {squat: 2.0}
      - {to: [16.0, 0], speed: 0.9}
expect:
  following: {distance_rms_error_max: 0.6, min_distance_min: 0.8}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0}
  safety: {collisions_max: 0}
