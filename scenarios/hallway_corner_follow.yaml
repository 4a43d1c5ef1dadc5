name: hallway_corner_follow
description: >
  Office hallway with an L corner. The target walks east along corridor A, steps around the
  free-standing lobby pillar through the south passage, continues to the end of corridor A and
  turns left (north) into corridor B, walking to its far end; the robot follows at 1.5 m and
  must get round the lobby pillar and the corner without touching a wall. Two other people
  share the hallway: one crosses the lobby from room S2 to room N2 ahead of the target, one
  comes down corridor B, turns the corner and walks west towards and past the target and the
  robot (on the south side of corridor A) into room S2. Also the speed benchmark scene
  (three people).
seed: 3
duration: 36
world: hallway
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [8.0, 0, 0], max_speed: 1.2}
tracker: {type: stereo}
controller: {follow_distance: 1.5}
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
      - {to: [24.2, 0.2], speed: 1.1}
      - {to: [25.1, 0.45], speed: 1.0}
      - {to: [25.6, 1.0], speed: 1.0}
      - {to: [25.7, 2.0], speed: 1.0}
      - {to: [25.6, 12.6], speed: 1.1}
      - {to: [25.6, 13.6], speed: 0.6}
  - id: lobby_crosser
    height: 1.68
    clothes: {shirt: [0.15, 0.45, 0.2], pants: [0.25, 0.22, 0.2]}
    start: [13.7, -4.5]
    heading_deg: 90
    path:
      - {to: [13.7, 4.5], speed: 1.2}
      - {to: [12.5, 4.8], speed: 0.8}
  - id: oncoming
    height: 1.82
    clothes: {shirt: [0.2, 0.3, 0.7], pants: [0.15, 0.15, 0.15]}
    start: [25.0, 6.0]
    heading_deg: -90
    path:
      - {to: [25.0, 1.0], speed: 1.1}
      - {to: [24.0, -0.8], speed: 1.1}
      - {to: [15.5, -0.8], speed: 1.1}
      # These two walks brush the lobby's south walls (by up to 0.01 m and 0.09 m of the body
      # radius); `clips:` keeps the benchmark scene as it always ran (issue 14).
      - {to: [14.0, -1.6], speed: 1.0, clips: wall_a_south_2}
      - {to: [13.7, -4.0], speed: 1.0, clips: wall_lobby_south_2}
expect:
  following: {distance_rms_error_max: 0.4, min_distance_min: 0.8, within_band_min: 0.9}
  tracking: {precision_50px_min: 0.95, id_switches_max: 0, longest_loss_max_s: 2.0}
  safety: {collisions_max: 0, min_person_distance_min: 0.5}
