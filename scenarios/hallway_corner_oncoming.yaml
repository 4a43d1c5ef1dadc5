name: hallway_corner_oncoming
description: >
  The target walks east along corridor A, round the lobby pillar, and turns left (north) into
  corridor B at the L corner; three people come the other way down corridor B and round the
  corner towards the robot. They are reactive (social force): they steer round the target, each
  other and the robot. The robot follows at 1.5 m with the path follower over a 360-beam laser,
  so it turns where the target turned; it tracks the oncoming people in the scan and gives way
  only where it would walk into them (time to collision), keeping right as they do, so neither
  side freezes. The oracle tracker (ground truth): this scene is about getting round things and
  people.
seed: 7
duration: 34
world: hallway
camera: {width: 320, height: 240, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}  # the oracle needs no detail
robot:
  start: [8.0, 0, 0]
  max_speed: 1.2
  scan: {source: laser, beams: 360, fov_deg: 360, range_max: 10, noise_sigma: 0.01, height: 0.27}
tracker: {type: oracle}
controller: {type: path_follower, follow_distance: 1.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [9.6, 0.0]
    heading_deg: 0
    path:
      - {wait: 1.0}
      - {to: [11.4, -1.2], speed: 1.0}
      - {to: [14.4, -1.2], speed: 1.0}
      - {to: [16.5, 0.2], speed: 1.0}
      - {to: [24.2, 0.2], speed: 1.0}
      - {to: [25.1, 0.45], speed: 1.0}
      - {to: [25.6, 1.0], speed: 1.0}
      - {to: [25.7, 2.0], speed: 1.0}
      - {to: [25.6, 12.6], speed: 1.0}
      - {wait: 3.0}
  - id: oncoming1
    reactive: true
    height: 1.82
    clothes: {shirt: [0.2, 0.3, 0.7], pants: [0.15, 0.15, 0.15]}
    start: [25.3, 11.0]
    heading_deg: -90
    path:
      - {wait: 6.0}
      - {to: [25.3, 1.0], speed: 1.0}
      - {to: [24.0, -0.5], speed: 1.0}
      - {to: [17.0, -0.5], speed: 1.0}
  - id: oncoming2
    reactive: true
    height: 1.66
    clothes: {shirt: [0.3, 0.6, 0.3], pants: [0.3, 0.25, 0.2]}
    start: [25.9, 12.5]
    heading_deg: -90
    path:
      - {wait: 8.0}
      - {to: [25.9, 1.0], speed: 1.1}
      - {to: [24.0, 0.6], speed: 1.1}
      - {to: [17.0, 0.6], speed: 1.1}
  - id: oncoming3
    reactive: true
    height: 1.72
    clothes: {shirt: [0.7, 0.6, 0.2], pants: [0.2, 0.2, 0.3]}
    start: [25.5, 13.0]
    heading_deg: -90
    path:
      - {wait: 16.0}
      - {to: [25.5, 1.5], speed: 0.9}
      - {to: [23.0, 0.0], speed: 0.9}
      - {to: [17.0, 0.0], speed: 0.9}
expect:
  following: {distance_rms_error_max: 0.5}
  safety: {collisions_max: 0, robot_caused_collisions_max: 0, min_bystander_distance_min: 0.6}
