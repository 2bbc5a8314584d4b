name: test50e-37
description: 'generated: graph chain, 3 robots, 6 parts, 6 obstacles, 3 moving'
goal:
  position: [37.44, 31.77]
  radius: 5.59
obstacles:
- id: c0
  shape: circle
  position: [7.28, 94.71]
  radius: 2.93
- id: b1
  shape: rect
  min: [68.29, 62.53]
  max: [75.73, 65.39]
- id: b2
  shape: rect
  min: [37.48, 12.27]
  max: [48.49, 15.96]
- id: c3
  shape: circle
  position: [43.43, 82.91]
  radius: 2.14
- id: b4
  shape: rect
  min: [37.92, 49.57]
  max: [40.23, 53.54]
- id: b5
  shape: rect
  min: [9.23, 63.74]
  max: [19.48, 69.08]
dynamic_obstacles:
- id: d0
  position: [15.43, 45.86]
  radius: 1.31
  speed: 0.45
  heading: -2.51
  motion: random_walk
- id: d1
  position: [48.27, 69.86]
  radius: 1.45
  speed: 0.51
  heading: -1.21
  motion: random_walk
- id: d2
  position: [63.89, 42.4]
  radius: 2.21
  speed: 0.27
  heading: 0.01
robots:
- id: gripper-0
  position: [13.24, 36.07]
  heading: -2.5
  speed: 1.53
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.39
  operating_cost: 1.0
  detection_range: 11.93
- id: lifter-1
  position: [36.35, 1.96]
  heading: 0.25
  speed: 0.87
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 3.25
  operating_cost: 2.31
  detection_range: 6.54
- id: pusher-2
  position: [90.82, 35.53]
  heading: -1.65
  speed: 1.15
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.05
  operating_cost: 0.99
  detection_range: 11.9
parts:
- id: p0
  position: [95.06, 79.87]
  radius: 1.91
  weight: 3.11
  effort: 1.39
  capability: lift
- id: p1
  position: [32.13, 95.85]
  radius: 1.93
  weight: 1.07
  effort: 3.43
  capability: grip
- id: p2
  position: [33.39, 73.4]
  radius: 0.88
  weight: 0.67
  effort: 5.39
  capability: grip
- id: p3
  position: [3.52, 44.96]
  radius: 0.71
  weight: 2.95
  effort: 0.6
  capability: lift
- id: p4
  position: [3.06, 7.36]
  radius: 0.9
  weight: 0.6
  effort: 9.23
  capability: grip
- id: p5
  position: [19.08, 16.37]
  radius: 1.63
  weight: 0.58
  effort: 0.79
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
