name: test50c-15
description: 'generated: graph star, 4 robots, 7 parts, 8 obstacles, 1 moving'
goal:
  position: [65.3, 42.48]
  radius: 7.92
obstacles:
- id: u-base
  shape: rect
  min: [15.2, 29.51]
  max: [40.88, 31.01]
- id: u-left
  shape: rect
  min: [13.7, 3.83]
  max: [15.2, 31.01]
- id: u-right
  shape: rect
  min: [40.88, 3.83]
  max: [42.38, 31.01]
- id: b0
  shape: rect
  min: [52.72, 79.59]
  max: [57.96, 85.91]
- id: b1
  shape: rect
  min: [91.81, 55.35]
  max: [94.53, 65.22]
- id: b2
  shape: rect
  min: [83.41, 4.01]
  max: [88.56, 10.57]
- id: c3
  shape: circle
  position: [61.61, 83.45]
  radius: 2.55
- id: b4
  shape: rect
  min: [90.7, 40.49]
  max: [95.57, 52.54]
dynamic_obstacles:
- id: d0
  position: [32.1, 22.44]
  radius: 1.08
  speed: 0.24
  heading: -1.35
robots:
- id: pusher-0
  position: [70.4, 68.13]
  heading: 2.05
  speed: 1.17
  turn_rate: 0.48
  capabilities: [push]
  capacity: 3.45
  operating_cost: 0.93
  detection_range: 8.93
- id: gripper-1
  position: [46.38, 86.26]
  heading: -1.13
  speed: 1.25
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.93
  detection_range: 8.48
- id: allround-2
  position: [3.47, 37.64]
  speed: 1.16
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 2.66
  operating_cost: 3.58
  detection_range: 9.95
- id: lifter-3
  position: [61.32, 76.75]
  heading: 2.28
  speed: 0.76
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 4.11
  operating_cost: 2.13
  detection_range: 10.43
parts:
- id: p0
  position: [66.65, 3.95]
  radius: 1.32
  weight: 2.81
  effort: 1.97
  capability: grip
- id: p1
  position: [6.01, 87.35]
  radius: 1.24
  weight: 2.3
  effort: 1.42
  capability: grip
- id: p2
  position: [48.22, 17.18]
  radius: 1.28
  weight: 3.96
  effort: 0.69
  capability: lift
- id: p3
  position: [68.5, 80.93]
  radius: 1.54
  weight: 3.16
  effort: 1.93
  capability: grip
- id: p4
  position: [86.83, 37.49]
  radius: 1.62
  weight: 1.58
  effort: 1.37
  capability: lift
- id: p5
  position: [2.09, 16.76]
  radius: 0.63
  weight: 1.94
  effort: 1.42
  capability: push
- id: p6
  position: [80.33, 72.12]
  radius: 0.84
  weight: 2.55
  effort: 1.61
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
