name: challenge_side_by_side_same_clothes
description: >
  Thesis challenge (i), standing side by side with the same clothes. The target and a person
  dressed exactly like it (same shirt, pants and height) stand side by side 0.7 m apart, then
  walk together down the open hall; the robot follows the target (on the right). After about
  9 s they part: the look-alike bears off to the left towards the north side of the hall, the
  target to the right, and the target walks on. Colour cannot separate them: the tracker must
  hold on to the target by position and range while they walk shoulder to shoulder and go with
  it when they part (no identity switch).
seed: 31
duration: 22
world: hall
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [0, -0.35, 0], max_speed: 1.2}
tracker: {type: stereo}
controller: {follow_distance: 1.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [2.0, -0.35]
    path:
      - {wait: 1.5}
      - {to: [9.5, -0.35], speed: 0.9}
      - {to: [14.0, -2.5], speed: 0.9}
      - {to: [20.0, -2.5], speed: 0.9}
  - id: twin
    height: 1.75
    clothes: same_as target
    start: [2.0, 0.35]
    path:
      - {wait: 1.5}
      - {to: [9.5, 0.35], speed: 0.9}
      - {to: [13.5, 3.5], speed: 0.9}
      - {to: [18.0, 5.0], speed: 0.9}
expect:
  following: {distance_rms_error_max: 0.6, min_distance_min: 0.8}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0}
  safety: {collisions_max: 0, min_person_distance_min: 0.5}
