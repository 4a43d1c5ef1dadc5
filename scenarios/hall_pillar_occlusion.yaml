name: hall_pillar_occlusion
description: >
  The target walks an arc around the waiting robot, 2.5 m away, and passes behind a square
  pillar (0.8 m, 1.6 m from the robot) that hides it completely for about 1.4 s; it reappears
  on the other side and walks off, and the robot follows. This robot is set to hold still while
  it cannot see its target (lost_timeout 0) rather than drive to where it was last seen, which
  here would take it into the pillar.
seed: 5
duration: 26
world: hall
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [0.6, 4.5, -30], max_speed: 1.2}
tracker: {type: stereo}
controller: {follow_distance: 2.5, last_seen_stop: 2.5}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.15, 0.45, 0.8], pants: [0.25, 0.2, 0.15]}
    start: [2.77, 3.25]
    heading_deg: 60
    path:
      - {wait: 2.0}
      - {to: [2.95, 3.64], speed: 0.8}
      - {to: [3.06, 4.07], speed: 0.8}
      - {to: [3.10, 4.50], speed: 0.8}
      - {to: [3.06, 4.93], speed: 0.8}
      - {to: [2.95, 5.36], speed: 0.8}
      - {to: [2.77, 5.75], speed: 0.8}
      - {to: [2.52, 6.11], speed: 0.8}
      - {to: [2.21, 6.42], speed: 0.8}
      - {to: [1.85, 6.67], speed: 0.8}
      - {to: [3.35, 8.76], speed: 0.9}
      - {wait: 3.0}
expect:
  following: {distance_rms_error_max: 0.5, min_distance_min: 1.5}
  tracking: {precision_50px_min: 0.95, id_switches_max: 0, longest_loss_max_s: 1.0, reacquire_max_s: 0.5}
  safety: {collisions_max: 0}
