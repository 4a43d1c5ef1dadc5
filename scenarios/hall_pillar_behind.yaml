name: hall_pillar_behind
description: >
  The target walks past the square pillar and round behind it, then on across the hall; the
  robot follows at 1.5 m with the path follower over a 360-beam laser, along the target's
  breadcrumbs round the pillar rather than at the target through it. The oracle tracker (ground
  truth; it reports the target only while the camera sees it, so behind the pillar the robot
  comes on along the breadcrumbs to where it was last seen).
seed: 5
duration: 24
world: hall
camera: {width: 320, height: 240, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}  # the oracle needs no detail
robot:
  start: [-1.5, 3.0, 0]
  max_speed: 1.2
  scan: {source: laser, beams: 360, fov_deg: 360, range_max: 10, noise_sigma: 0.01, height: 0.27}
tracker: {type: oracle}
controller: {type: path_follower, follow_distance: 1.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.15, 0.45, 0.8], pants: [0.25, 0.2, 0.15]}
    start: [0.2, 3.0]
    heading_deg: 0
    path:
      - {wait: 1.0}
      - {to: [3.3, 3.3], speed: 0.9}
      - {to: [3.4, 5.6], speed: 0.9}
      - {to: [1.0, 5.7], speed: 0.9}
      - {to: [0.2, 7.5], speed: 0.9}
      - {to: [4.0, 8.2], speed: 0.9}
      - {to: [9.0, 8.2], speed: 0.9}
      - {wait: 3.0}
expect:
  following: {distance_rms_error_max: 0.5}
  safety: {collisions_max: 0, robot_caused_collisions_max: 0}
