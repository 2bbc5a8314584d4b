name: test50b-17
description: 'generated: graph none, 4 robots, 7 parts, 10 obstacles, 2 moving'
goal:
  position: [33.64, 53.93]
  radius: 5.64
obstacles:
- id: c1
  shape: circle
  position: [48.47, 19.92]
  radius: 3.84
- id: c2
  shape: circle
  position: [6.98, 16.23]
  radius: 5.94
- id: c3
  shape: circle
  position: [11.14, 52.27]
  radius: 4.32
- id: c4
  shape: circle
  position: [24.39, 71.96]
  radius: 5.52
- id: b5
  shape: rect
  min: [76.69, 28.21]
  max: [85.93, 31.23]
- id: c6
  shape: circle
  position: [57.4, 8.73]
  radius: 3.14
- id: c7
  shape: circle
  position: [64.63, 14.77]
  radius: 5.92
- id: b8
  shape: rect
  min: [68.72, 93.37]
  max: [77.58, 97.68]
- id: b9
  shape: rect
  min: [78.95, 82.6]
  max: [81.28, 95.0]
- id: b10
  shape: rect
  min: [23.13, 0.96]
  max: [30.24, 7.35]
dynamic_obstacles:
- id: d0
  position: [39.97, 20.06]
  radius: 1.62
  speed: 0.33
  heading: -1.62
  motion: random_walk
- id: d1
  position: [5.78, 35.82]
  radius: 1.63
  speed: 0.25
  heading: -0.16
robots:
- id: lifter-0
  position: [37.74, 88.45]
  heading: 2.72
  speed: 0.73
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 4.74
  operating_cost: 1.9
  detection_range: 8.51
- id: gripper-1
  position: [4.6, 30.97]
  heading: 0.65
  speed: 1.19
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.01
  operating_cost: 0.91
  detection_range: 12.39
- id: pusher-2
  position: [50.55, 97.67]
  heading: -1.31
  speed: 1.13
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.34
  operating_cost: 1.12
  detection_range: 7.04
- id: allround-3
  position: [63.16, 26.32]
  heading: -2.99
  speed: 0.81
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 3.02
  operating_cost: 3.06
  detection_range: 7.27
parts:
- id: p0
  position: [50.34, 72.26]
  radius: 0.82
  weight: 2.14
  effort: 1.75
  capability: lift
- id: p1
  position: [40.34, 85.48]
  radius: 1.81
  weight: 2.1
  effort: 1.19
  capability: grip
- id: p2
  position: [18.14, 12.74]
  radius: 0.85
  weight: 3.37
  effort: 1.31
  capability: push
- id: p3
  position: [37.57, 70.47]
  radius: 1.57
  weight: 2.18
  effort: 1.78
  capability: lift
- id: p4
  position: [64.94, 82.82]
  radius: 1.73
  weight: 1.17
  effort: 8.42
  capability: push
- id: p5
  position: [81.25, 2.29]
  radius: 1.13
  weight: 3.96
  effort: 0.96
  capability: push
- id: p6
  position: [91.63, 76.99]
  radius: 1.03
  weight: 2.0
  effort: 2.53
  capability: grip
