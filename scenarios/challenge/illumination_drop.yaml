name: challenge_illumination_drop
description: >
  Thesis challenge (e), illumination. The target walks away down the open hall and the robot
  follows at 1.5 m. At 7 s the lights drop suddenly to 30 % (every light, the headlight too);
  at 16 s they come back to full strength. Colours darken and lose contrast, the stereo
  patches lose texture. The tracker must keep the target through both sudden changes (its
  hue-saturation model should not be fooled by the change of brightness).
seed: 61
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
    clothes: {shirt: [0.15, 0.45, 0.8], pants: [0.25, 0.2, 0.15]}
    start: [2.0, 0.0]
    path:
      - {wait: 1.0}
      - {to: [12.0, 0], speed: 0.9}
      - {to: [14.0, 2.0], speed: 0.9}
      - {to: [20.0, 2.0], speed: 0.9}
events:
  - {at: 7.0, lights: {intensity: 0.3}}
  - {at: 16.0, lights: {intensity: 1.0}}
expect:
  following: {distance_rms_error_max: 0.6, min_distance_min: 0.8}
  tracking: {precision_50px_min: 0.99, success_50_min: 0.93, id_switches_max: 0}
  safety: {collisions_max: 0}
