name: challenge_out_of_view
description: >
  The target leaves the view and comes back (the thesis's "not visible transiently, then
  reappears"). The target walks away down the open hall, then turns round and walks back past
  the robot on its left, 1.2 m to the side, and on behind it. This robot turns slowly (at most
  0.3 rad/s), slower than the target's bearing changes as it passes, so the target leaves the
  image at the left edge; the robot turns round towards where it was heading, and the target
  comes back into view behind the robot's start. The tracker must re-acquire it within 1 s of
  it coming back into the image, and not lock onto the background meanwhile.
seed: 71
duration: 24
world: hall
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [0, 0, 0], max_speed: 1.2}
tracker: {type: stereo}
controller: {follow_distance: 1.5, max_omega: 0.3, search_turn_rate: 0.3}
people:
  - id: target
    target: true
    height: 1.75
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}
    start: [2.0, 0.0]
    path:
      - {wait: 1.0}
      - {to: [7.0, 0], speed: 0.9}
      - {to: [7.0, 1.2], speed: 0.9}
      - {to: [-2.5, 1.2], speed: 1.1}
      - {to: [-3.5, -1.5], speed: 0.9}
      - {to: [2.0, -2.5], speed: 0.9}
expect:
  following: {min_distance_min: 0.6}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0, reacquire_max_s: 1.0}
  safety: {collisions_max: 0, min_person_distance_min: 0.5}
