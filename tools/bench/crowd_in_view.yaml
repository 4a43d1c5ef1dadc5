name: crowd_in_view
description: >
  Benchmark scene for `followsim bench --people`: 40 people in the robot's view in the hall, in
  eight rows 3 m to 21 m ahead, five to a row, pacing 1.6 m sideways; person k stands in row
  k % 8, so the first N people spread over all distances. The robot stands still. Lives in tools/
  so that suites over scenarios/ do not run it.
seed: 1
duration: 20
world: hall
camera: {width: 640, height: 480, fovy_deg: 60, baseline: 0.12, mount_height: 1.0, rate_hz: 15}
robot: {start: [0, 0, 0], max_speed: 1.2}
tracker: {type: oracle}
controller: {follow_distance: 1.5}
people:
  - id: p0
    target: true
    height: 1.60
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [3.00, 0.00]
    path: [{to: [3.00, 0.80], speed: 1.0}, {to: [3.00, -0.80], speed: 1.0}, {to: [3.00, 0.80], speed: 1.0}, {to: [3.00, -0.80], speed: 1.0}, {to: [3.00, 0.80], speed: 1.0}, {to: [3.00, -0.80], speed: 1.0}, {to: [3.00, 0.80], speed: 1.0}, {to: [3.00, -0.80], speed: 1.0}]
  - id: p1
    height: 1.60
    clothes: {shirt: [0.9, 0.9, 0.9], pants: [0.15, 0.15, 0.25]}
    start: [5.50, 0.00]
    path: [{to: [5.50, -0.80], speed: 1.0}, {to: [5.50, 0.80], speed: 1.0}, {to: [5.50, -0.80], speed: 1.0}, {to: [5.50, 0.80], speed: 1.0}, {to: [5.50, -0.80], speed: 1.0}, {to: [5.50, 0.80], speed: 1.0}, {to: [5.50, -0.80], speed: 1.0}, {to: [5.50, 0.80], speed: 1.0}]
  - id: p2
    height: 1.60
    clothes: {shirt: [0.2, 0.6, 0.2], pants: [0.15, 0.15, 0.25]}
    start: [8.00, 0.00]
    path: [{to: [8.00, 0.80], speed: 1.0}, {to: [8.00, -0.80], speed: 1.0}, {to: [8.00, 0.80], speed: 1.0}, {to: [8.00, -0.80], speed: 1.0}, {to: [8.00, 0.80], speed: 1.0}, {to: [8.00, -0.80], speed: 1.0}, {to: [8.00, 0.80], speed: 1.0}, {to: [8.00, -0.80], speed: 1.0}]
  - id: p3
    height: 1.60
    clothes: {shirt: [0.9, 0.4, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [10.50, 0.00]
    path: [{to: [10.50, -0.80], speed: 1.0}, {to: [10.50, 0.80], speed: 1.0}, {to: [10.50, -0.80], speed: 1.0}, {to: [10.50, 0.80], speed: 1.0}, {to: [10.50, -0.80], speed: 1.0}, {to: [10.50, 0.80], speed: 1.0}, {to: [10.50, -0.80], speed: 1.0}, {to: [10.50, 0.80], speed: 1.0}]
  - id: p4
    height: 1.60
    clothes: {shirt: [0.5, 0.2, 0.6], pants: [0.15, 0.15, 0.25]}
    start: [13.00, 0.00]
    path: [{to: [13.00, 0.80], speed: 1.0}, {to: [13.00, -0.80], speed: 1.0}, {to: [13.00, 0.80], speed: 1.0}, {to: [13.00, -0.80], speed: 1.0}, {to: [13.00, 0.80], speed: 1.0}, {to: [13.00, -0.80], speed: 1.0}, {to: [13.00, 0.80], speed: 1.0}, {to: [13.00, -0.80], speed: 1.0}]
  - id: p5
    height: 1.60
    clothes: {shirt: [0.1, 0.5, 0.8], pants: [0.15, 0.15, 0.25]}
    start: [15.50, 0.00]
    path: [{to: [15.50, -0.80], speed: 1.0}, {to: [15.50, 0.80], speed: 1.0}, {to: [15.50, -0.80], speed: 1.0}, {to: [15.50, 0.80], speed: 1.0}, {to: [15.50, -0.80], speed: 1.0}, {to: [15.50, 0.80], speed: 1.0}, {to: [15.50, -0.80], speed: 1.0}, {to: [15.50, 0.80], speed: 1.0}]
  - id: p6
    height: 1.60
    clothes: {shirt: [0.3, 0.3, 0.3], pants: [0.15, 0.15, 0.25]}
    start: [18.00, 0.00]
    path: [{to: [18.00, 0.80], speed: 1.0}, {to: [18.00, -0.80], speed: 1.0}, {to: [18.00, 0.80], speed: 1.0}, {to: [18.00, -0.80], speed: 1.0}, {to: [18.00, 0.80], speed: 1.0}, {to: [18.00, -0.80], speed: 1.0}, {to: [18.00, 0.80], speed: 1.0}, {to: [18.00, -0.80], speed: 1.0}]
  - id: p7
    height: 1.60
    clothes: {shirt: [0.9, 0.7, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [20.50, 0.00]
    path: [{to: [20.50, -0.80], speed: 1.0}, {to: [20.50, 0.80], speed: 1.0}, {to: [20.50, -0.80], speed: 1.0}, {to: [20.50, 0.80], speed: 1.0}, {to: [20.50, -0.80], speed: 1.0}, {to: [20.50, 0.80], speed: 1.0}, {to: [20.50, -0.80], speed: 1.0}, {to: [20.50, 0.80], speed: 1.0}]
  - id: p8
    height: 1.60
    clothes: {shirt: [0.1, 0.5, 0.8], pants: [0.15, 0.15, 0.25]}
    start: [3.80, 0.73]
    path: [{to: [3.80, 1.53], speed: 1.0}, {to: [3.80, -0.07], speed: 1.0}, {to: [3.80, 1.53], speed: 1.0}, {to: [3.80, -0.07], speed: 1.0}, {to: [3.80, 1.53], speed: 1.0}, {to: [3.80, -0.07], speed: 1.0}, {to: [3.80, 1.53], speed: 1.0}, {to: [3.80, -0.07], speed: 1.0}]
  - id: p9
    height: 1.60
    clothes: {shirt: [0.3, 0.3, 0.3], pants: [0.15, 0.15, 0.25]}
    start: [6.30, 1.21]
    path: [{to: [6.30, 0.41], speed: 1.0}, {to: [6.30, 2.01], speed: 1.0}, {to: [6.30, 0.41], speed: 1.0}, {to: [6.30, 2.01], speed: 1.0}, {to: [6.30, 0.41], speed: 1.0}, {to: [6.30, 2.01], speed: 1.0}, {to: [6.30, 0.41], speed: 1.0}, {to: [6.30, 2.01], speed: 1.0}]
  - id: p10
    height: 1.60
    clothes: {shirt: [0.9, 0.7, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [8.80, 1.69]
    path: [{to: [8.80, 2.49], speed: 1.0}, {to: [8.80, 0.89], speed: 1.0}, {to: [8.80, 2.49], speed: 1.0}, {to: [8.80, 0.89], speed: 1.0}, {to: [8.80, 2.49], speed: 1.0}, {to: [8.80, 0.89], speed: 1.0}, {to: [8.80, 2.49], speed: 1.0}, {to: [8.80, 0.89], speed: 1.0}]
  - id: p11
    height: 1.60
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [11.30, 2.18]
    path: [{to: [11.30, 1.38], speed: 1.0}, {to: [11.30, 2.98], speed: 1.0}, {to: [11.30, 1.38], speed: 1.0}, {to: [11.30, 2.98], speed: 1.0}, {to: [11.30, 1.38], speed: 1.0}, {to: [11.30, 2.98], speed: 1.0}, {to: [11.30, 1.38], speed: 1.0}, {to: [11.30, 2.98], speed: 1.0}]
  - id: p12
    height: 1.60
    clothes: {shirt: [0.9, 0.9, 0.9], pants: [0.15, 0.15, 0.25]}
    start: [13.80, 2.25]
    path: [{to: [13.80, 3.05], speed: 1.0}, {to: [13.80, 1.45], speed: 1.0}, {to: [13.80, 3.05], speed: 1.0}, {to: [13.80, 1.45], speed: 1.0}, {to: [13.80, 3.05], speed: 1.0}, {to: [13.80, 1.45], speed: 1.0}, {to: [13.80, 3.05], speed: 1.0}, {to: [13.80, 1.45], speed: 1.0}]
  - id: p13
    height: 1.60
    clothes: {shirt: [0.2, 0.6, 0.2], pants: [0.15, 0.15, 0.25]}
    start: [16.30, 2.25]
    path: [{to: [16.30, 1.45], speed: 1.0}, {to: [16.30, 3.05], speed: 1.0}, {to: [16.30, 1.45], speed: 1.0}, {to: [16.30, 3.05], speed: 1.0}, {to: [16.30, 1.45], speed: 1.0}, {to: [16.30, 3.05], speed: 1.0}, {to: [16.30, 1.45], speed: 1.0}, {to: [16.30, 3.05], speed: 1.0}]
  - id: p14
    height: 1.60
    clothes: {shirt: [0.9, 0.4, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [18.80, 2.25]
    path: [{to: [18.80, 3.05], speed: 1.0}, {to: [18.80, 1.45], speed: 1.0}, {to: [18.80, 3.05], speed: 1.0}, {to: [18.80, 1.45], speed: 1.0}, {to: [18.80, 3.05], speed: 1.0}, {to: [18.80, 1.45], speed: 1.0}, {to: [18.80, 3.05], speed: 1.0}, {to: [18.80, 1.45], speed: 1.0}]
  - id: p15
    height: 1.60
    clothes: {shirt: [0.5, 0.2, 0.6], pants: [0.15, 0.15, 0.25]}
    start: [21.30, 2.25]
    path: [{to: [21.30, 1.45], speed: 1.0}, {to: [21.30, 3.05], speed: 1.0}, {to: [21.30, 1.45], speed: 1.0}, {to: [21.30, 3.05], speed: 1.0}, {to: [21.30, 1.45], speed: 1.0}, {to: [21.30, 3.05], speed: 1.0}, {to: [21.30, 1.45], speed: 1.0}, {to: [21.30, 3.05], speed: 1.0}]
  - id: p16
    height: 1.60
    clothes: {shirt: [0.2, 0.6, 0.2], pants: [0.15, 0.15, 0.25]}
    start: [3.00, 1.16]
    path: [{to: [3.00, 1.96], speed: 1.0}, {to: [3.00, 0.35], speed: 1.0}, {to: [3.00, 1.96], speed: 1.0}, {to: [3.00, 0.35], speed: 1.0}, {to: [3.00, 1.96], speed: 1.0}, {to: [3.00, 0.35], speed: 1.0}, {to: [3.00, 1.96], speed: 1.0}, {to: [3.00, 0.35], speed: 1.0}]
  - id: p17
    height: 1.60
    clothes: {shirt: [0.9, 0.4, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [5.50, 2.12]
    path: [{to: [5.50, 1.32], speed: 1.0}, {to: [5.50, 2.92], speed: 1.0}, {to: [5.50, 1.32], speed: 1.0}, {to: [5.50, 2.92], speed: 1.0}, {to: [5.50, 1.32], speed: 1.0}, {to: [5.50, 2.92], speed: 1.0}, {to: [5.50, 1.32], speed: 1.0}, {to: [5.50, 2.92], speed: 1.0}]
  - id: p18
    height: 1.60
    clothes: {shirt: [0.5, 0.2, 0.6], pants: [0.15, 0.15, 0.25]}
    start: [8.00, 3.08]
    path: [{to: [8.00, 3.88], speed: 1.0}, {to: [8.00, 2.28], speed: 1.0}, {to: [8.00, 3.88], speed: 1.0}, {to: [8.00, 2.28], speed: 1.0}, {to: [8.00, 3.88], speed: 1.0}, {to: [8.00, 2.28], speed: 1.0}, {to: [8.00, 3.88], speed: 1.0}, {to: [8.00, 2.28], speed: 1.0}]
  - id: p19
    height: 1.60
    clothes: {shirt: [0.1, 0.5, 0.8], pants: [0.15, 0.15, 0.25]}
    start: [10.50, 4.04]
    path: [{to: [10.50, 3.24], speed: 1.0}, {to: [10.50, 4.84], speed: 1.0}, {to: [10.50, 3.24], speed: 1.0}, {to: [10.50, 4.84], speed: 1.0}, {to: [10.50, 3.24], speed: 1.0}, {to: [10.50, 4.84], speed: 1.0}, {to: [10.50, 3.24], speed: 1.0}, {to: [10.50, 4.84], speed: 1.0}]
  - id: p20
    height: 1.60
    clothes: {shirt: [0.3, 0.3, 0.3], pants: [0.15, 0.15, 0.25]}
    start: [13.00, 4.50]
    path: [{to: [13.00, 5.30], speed: 1.0}, {to: [13.00, 3.70], speed: 1.0}, {to: [13.00, 5.30], speed: 1.0}, {to: [13.00, 3.70], speed: 1.0}, {to: [13.00, 5.30], speed: 1.0}, {to: [13.00, 3.70], speed: 1.0}, {to: [13.00, 5.30], speed: 1.0}, {to: [13.00, 3.70], speed: 1.0}]
  - id: p21
    height: 1.60
    clothes: {shirt: [0.9, 0.7, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [15.50, 4.50]
    path: [{to: [15.50, 3.70], speed: 1.0}, {to: [15.50, 5.30], speed: 1.0}, {to: [15.50, 3.70], speed: 1.0}, {to: [15.50, 5.30], speed: 1.0}, {to: [15.50, 3.70], speed: 1.0}, {to: [15.50, 5.30], speed: 1.0}, {to: [15.50, 3.70], speed: 1.0}, {to: [15.50, 5.30], speed: 1.0}]
  - id: p22
    height: 1.60
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [18.00, 4.50]
    path: [{to: [18.00, 5.30], speed: 1.0}, {to: [18.00, 3.70], speed: 1.0}, {to: [18.00, 5.30], speed: 1.0}, {to: [18.00, 3.70], speed: 1.0}, {to: [18.00, 5.30], speed: 1.0}, {to: [18.00, 3.70], speed: 1.0}, {to: [18.00, 5.30], speed: 1.0}, {to: [18.00, 3.70], speed: 1.0}]
  - id: p23
    height: 1.60
    clothes: {shirt: [0.9, 0.9, 0.9], pants: [0.15, 0.15, 0.25]}
    start: [20.50, 4.50]
    path: [{to: [20.50, 3.70], speed: 1.0}, {to: [20.50, 5.30], speed: 1.0}, {to: [20.50, 3.70], speed: 1.0}, {to: [20.50, 5.30], speed: 1.0}, {to: [20.50, 3.70], speed: 1.0}, {to: [20.50, 5.30], speed: 1.0}, {to: [20.50, 3.70], speed: 1.0}, {to: [20.50, 5.30], speed: 1.0}]
  - id: p24
    height: 1.60
    clothes: {shirt: [0.9, 0.7, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [3.00, -1.16]
    path: [{to: [3.00, -0.35], speed: 1.0}, {to: [3.00, -1.96], speed: 1.0}, {to: [3.00, -0.35], speed: 1.0}, {to: [3.00, -1.96], speed: 1.0}, {to: [3.00, -0.35], speed: 1.0}, {to: [3.00, -1.96], speed: 1.0}, {to: [3.00, -0.35], speed: 1.0}, {to: [3.00, -1.96], speed: 1.0}]
  - id: p25
    height: 1.60
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [5.50, -2.12]
    path: [{to: [5.50, -2.92], speed: 1.0}, {to: [5.50, -1.32], speed: 1.0}, {to: [5.50, -2.92], speed: 1.0}, {to: [5.50, -1.32], speed: 1.0}, {to: [5.50, -2.92], speed: 1.0}, {to: [5.50, -1.32], speed: 1.0}, {to: [5.50, -2.92], speed: 1.0}, {to: [5.50, -1.32], speed: 1.0}]
  - id: p26
    height: 1.60
    clothes: {shirt: [0.9, 0.9, 0.9], pants: [0.15, 0.15, 0.25]}
    start: [8.00, -3.08]
    path: [{to: [8.00, -2.28], speed: 1.0}, {to: [8.00, -3.88], speed: 1.0}, {to: [8.00, -2.28], speed: 1.0}, {to: [8.00, -3.88], speed: 1.0}, {to: [8.00, -2.28], speed: 1.0}, {to: [8.00, -3.88], speed: 1.0}, {to: [8.00, -2.28], speed: 1.0}, {to: [8.00, -3.88], speed: 1.0}]
  - id: p27
    height: 1.60
    clothes: {shirt: [0.2, 0.6, 0.2], pants: [0.15, 0.15, 0.25]}
    start: [10.50, -4.04]
    path: [{to: [10.50, -4.84], speed: 1.0}, {to: [10.50, -3.24], speed: 1.0}, {to: [10.50, -4.84], speed: 1.0}, {to: [10.50, -3.24], speed: 1.0}, {to: [10.50, -4.84], speed: 1.0}, {to: [10.50, -3.24], speed: 1.0}, {to: [10.50, -4.84], speed: 1.0}, {to: [10.50, -3.24], speed: 1.0}]
  - id: p28
    height: 1.60
    clothes: {shirt: [0.9, 0.4, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [13.00, -4.50]
    path: [{to: [13.00, -3.70], speed: 1.0}, {to: [13.00, -5.30], speed: 1.0}, {to: [13.00, -3.70], speed: 1.0}, {to: [13.00, -5.30], speed: 1.0}, {to: [13.00, -3.70], speed: 1.0}, {to: [13.00, -5.30], speed: 1.0}, {to: [13.00, -3.70], speed: 1.0}, {to: [13.00, -5.30], speed: 1.0}]
  - id: p29
    height: 1.60
    clothes: {shirt: [0.5, 0.2, 0.6], pants: [0.15, 0.15, 0.25]}
    start: [15.50, -4.50]
    path: [{to: [15.50, -5.30], speed: 1.0}, {to: [15.50, -3.70], speed: 1.0}, {to: [15.50, -5.30], speed: 1.0}, {to: [15.50, -3.70], speed: 1.0}, {to: [15.50, -5.30], speed: 1.0}, {to: [15.50, -3.70], speed: 1.0}, {to: [15.50, -5.30], speed: 1.0}, {to: [15.50, -3.70], speed: 1.0}]
  - id: p30
    height: 1.60
    clothes: {shirt: [0.1, 0.5, 0.8], pants: [0.15, 0.15, 0.25]}
    start: [18.00, -4.50]
    path: [{to: [18.00, -3.70], speed: 1.0}, {to: [18.00, -5.30], speed: 1.0}, {to: [18.00, -3.70], speed: 1.0}, {to: [18.00, -5.30], speed: 1.0}, {to: [18.00, -3.70], speed: 1.0}, {to: [18.00, -5.30], speed: 1.0}, {to: [18.00, -3.70], speed: 1.0}, {to: [18.00, -5.30], speed: 1.0}]
  - id: p31
    height: 1.60
    clothes: {shirt: [0.3, 0.3, 0.3], pants: [0.15, 0.15, 0.25]}
    start: [20.50, -4.50]
    path: [{to: [20.50, -5.30], speed: 1.0}, {to: [20.50, -3.70], speed: 1.0}, {to: [20.50, -5.30], speed: 1.0}, {to: [20.50, -3.70], speed: 1.0}, {to: [20.50, -5.30], speed: 1.0}, {to: [20.50, -3.70], speed: 1.0}, {to: [20.50, -5.30], speed: 1.0}, {to: [20.50, -3.70], speed: 1.0}]
  - id: p32
    height: 1.60
    clothes: {shirt: [0.5, 0.2, 0.6], pants: [0.15, 0.15, 0.25]}
    start: [3.80, -0.73]
    path: [{to: [3.80, 0.07], speed: 1.0}, {to: [3.80, -1.53], speed: 1.0}, {to: [3.80, 0.07], speed: 1.0}, {to: [3.80, -1.53], speed: 1.0}, {to: [3.80, 0.07], speed: 1.0}, {to: [3.80, -1.53], speed: 1.0}, {to: [3.80, 0.07], speed: 1.0}, {to: [3.80, -1.53], speed: 1.0}]
  - id: p33
    height: 1.60
    clothes: {shirt: [0.1, 0.5, 0.8], pants: [0.15, 0.15, 0.25]}
    start: [6.30, -1.21]
    path: [{to: [6.30, -2.01], speed: 1.0}, {to: [6.30, -0.41], speed: 1.0}, {to: [6.30, -2.01], speed: 1.0}, {to: [6.30, -0.41], speed: 1.0}, {to: [6.30, -2.01], speed: 1.0}, {to: [6.30, -0.41], speed: 1.0}, {to: [6.30, -2.01], speed: 1.0}, {to: [6.30, -0.41], speed: 1.0}]
  - id: p34
    height: 1.60
    clothes: {shirt: [0.3, 0.3, 0.3], pants: [0.15, 0.15, 0.25]}
    start: [8.80, -1.69]
    path: [{to: [8.80, -0.89], speed: 1.0}, {to: [8.80, -2.49], speed: 1.0}, {to: [8.80, -0.89], speed: 1.0}, {to: [8.80, -2.49], speed: 1.0}, {to: [8.80, -0.89], speed: 1.0}, {to: [8.80, -2.49], speed: 1.0}, {to: [8.80, -0.89], speed: 1.0}, {to: [8.80, -2.49], speed: 1.0}]
  - id: p35
    height: 1.60
    clothes: {shirt: [0.9, 0.7, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [11.30, -2.18]
    path: [{to: [11.30, -2.98], speed: 1.0}, {to: [11.30, -1.38], speed: 1.0}, {to: [11.30, -2.98], speed: 1.0}, {to: [11.30, -1.38], speed: 1.0}, {to: [11.30, -2.98], speed: 1.0}, {to: [11.30, -1.38], speed: 1.0}, {to: [11.30, -2.98], speed: 1.0}, {to: [11.30, -1.38], speed: 1.0}]
  - id: p36
    height: 1.60
    clothes: {shirt: [0.8, 0.1, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [13.80, -2.25]
    path: [{to: [13.80, -1.45], speed: 1.0}, {to: [13.80, -3.05], speed: 1.0}, {to: [13.80, -1.45], speed: 1.0}, {to: [13.80, -3.05], speed: 1.0}, {to: [13.80, -1.45], speed: 1.0}, {to: [13.80, -3.05], speed: 1.0}, {to: [13.80, -1.45], speed: 1.0}, {to: [13.80, -3.05], speed: 1.0}]
  - id: p37
    height: 1.60
    clothes: {shirt: [0.9, 0.9, 0.9], pants: [0.15, 0.15, 0.25]}
    start: [16.30, -2.25]
    path: [{to: [16.30, -3.05], speed: 1.0}, {to: [16.30, -1.45], speed: 1.0}, {to: [16.30, -3.05], speed: 1.0}, {to: [16.30, -1.45], speed: 1.0}, {to: [16.30, -3.05], speed: 1.0}, {to: [16.30, -1.45], speed: 1.0}, {to: [16.30, -3.05], speed: 1.0}, {to: [16.30, -1.45], speed: 1.0}]
  - id: p38
    height: 1.60
    clothes: {shirt: [0.2, 0.6, 0.2], pants: [0.15, 0.15, 0.25]}
    start: [18.80, -2.25]
    path: [{to: [18.80, -1.45], speed: 1.0}, {to: [18.80, -3.05], speed: 1.0}, {to: [18.80, -1.45], speed: 1.0}, {to: [18.80, -3.05], speed: 1.0}, {to: [18.80, -1.45], speed: 1.0}, {to: [18.80, -3.05], speed: 1.0}, {to: [18.80, -1.45], speed: 1.0}, {to: [18.80, -3.05], speed: 1.0}]
  - id: p39
    height: 1.60
    clothes: {shirt: [0.9, 0.4, 0.1], pants: [0.15, 0.15, 0.25]}
    start: [21.30, -2.25]
    path: [{to: [21.30, -3.05], speed: 1.0}, {to: [21.30, -1.45], speed: 1.0}, {to: [21.30, -3.05], speed: 1.0}, {to: [21.30, -1.45], speed: 1.0}, {to: [21.30, -3.05], speed: 1.0}, {to: [21.30, -1.45], speed: 1.0}, {to: [21.30, -3.05], speed: 1.0}, {to: [21.30, -1.45], speed: 1.0}]
