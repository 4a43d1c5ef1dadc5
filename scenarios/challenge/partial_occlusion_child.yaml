name: challenge_partial_occlusion_child
description: >
  Thesis challenge (g), partial occlusion by another person. The robot waits 2.6 m behind the
  standing target. A child (1.15 m tall, in other clothes) walks in from the right, stops between
  them 0.5 m in front of the target, turns to face the robot and stands there for 4 s, hiding the target's legs and the
  lower part of its shirt (about half of it), then walks on to the left. The target then walks
  off down the hall and the robot follows. The tracker must keep the half-hidden target (its
  lower-body histogram and its range patches now see the child) and not slide down onto the
  child.
seed: 11
duration: 20
world: hall
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [0, 0, 0], max_speed: 1.2}
tracker: {type: stereo}
controller: {follow_distance: 2.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.15, 0.45, 0.8], pants: [0.25, 0.2, 0.15]}
    start: [2.6, 0.0]
    path:
      - {wait: 11.0}
      - {to: [12.0, 0], speed: 0.9}
  - id: child
    height: 1.15
    clothes: {shirt: [0.9, 0.6, 0.1], pants: [0.5, 0.1, 0.1]}
    start: [2.1, -3.0]
    heading_deg: 90
    path:
      - {wait: 1.0}
      - {to: [2.1, 0.0], speed: 0.8}
      - {turn: 90, rate_dps: 120}
      - {wait: 4.0}
      - {turn: -90, rate_dps: 120}
      # Brushes pillar_square (by up to 0.06 m of the body radius) as it walks off; `clips:` keeps
      # the run as it always was (issue 14).
      - {to: [2.1, 4.0], speed: 1.0, clips: pillar_square}
expect:
  following: {distance_rms_error_max: 0.8, min_distance_min: 1.2}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0}
  safety: {collisions_max: 0, min_person_distance_min: 0.5}
