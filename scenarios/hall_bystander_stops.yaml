name: hall_bystander_stops
description: >
  The target walks east along the hall; a bystander walks in from the side, stops in the robot's
  way between robot and target for 4 s, then walks on. The robot follows at 1.5 m with the path
  follower over a 360-beam laser: it yields and waits behind the bystander without touching
  them, then catches up. The RMS distance error is large by design (the target walks on some
  4 m while the robot waits; 2.20 m measured): the scene is about not driving into a person.
  The hard stop keeps 0.25 m more than the braking distance (stop_margin): the laser sees the
  bystander's shins, and a standing person's arms and body reach some 0.2 m beyond them (with
  the default 0.05 m the robot touches the bystander). The oracle tracker (ground truth).
seed: 5
duration: 22
world: hall
camera: {width: 320, height: 240, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}  # the oracle needs no detail
robot:
  start: [0.0, -2.0, 0]
  max_speed: 1.2
  scan: {source: laser, beams: 360, fov_deg: 360, range_max: 10, noise_sigma: 0.01, height: 0.27}
tracker: {type: oracle}
controller: {type: path_follower, follow_distance: 1.5, stop_margin: 0.25}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [1.7, -2.0]
    heading_deg: 0
    path:
      - {wait: 1.0}
      - {to: [16.0, -2.0], speed: 0.8}
      - {wait: 4.0}
  - id: bystander
    height: 1.70
    clothes: {shirt: [0.9, 0.8, 0.2], pants: [0.3, 0.3, 0.3]}
    start: [4.5, 1.5]
    heading_deg: -90
    path:
      - {wait: 2.0}
      - {to: [4.5, -1.9], speed: 1.1}
      - {wait: 4.0}
      - {to: [4.5, -5.0], speed: 1.1}
expect:
  following: {distance_rms_error_max: 2.5}
  safety: {collisions_max: 0, robot_caused_collisions_max: 0, min_bystander_distance_min: 0.6}
