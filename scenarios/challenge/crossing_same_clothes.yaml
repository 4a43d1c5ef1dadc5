name: challenge_crossing_same_clothes
description: >
  Thesis challenge (j), front crossing with the same clothes. The target walks away down the
  open hall and the robot follows at 1.5 m. Two people dressed exactly like the target (same
  shirt, pants and height) cross the hall between the robot and the target, one from the right
  at about 8 s and one from the left at about 15 s, each hiding most of the target for a
  moment. Colour cannot tell them apart: only position, range and motion can. The tracker must
  not switch to the look-alike and must pick the target up again as soon as it reappears.
seed: 22
duration: 22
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
      - {to: [22, 0], speed: 0.9}
  - id: twin_right
    height: 1.75
    clothes: same_as target
    start: [7.8, -3.5]
    heading_deg: 90
    path:
      - {wait_until: 5.08}
      - {to: [7.8, 3.5], speed: 1.2}
  - id: twin_left
    height: 1.75
    clothes: same_as target
    start: [14.1, 3.5]
    heading_deg: -90
    path:
      - {wait_until: 12.08}
      - {to: [14.1, -3.5], speed: 1.2}
expect:
  following: {distance_rms_error_max: 0.6, min_distance_min: 0.8}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0}
  safety: {collisions_max: 0, min_person_distance_min: 0.5}
