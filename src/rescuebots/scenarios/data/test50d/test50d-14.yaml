name: test50d-14
description: 'generated: graph tree, 8 robots, 7 parts, 3 obstacles, 2 moving'
goal:
  position: [51.88, 46.65]
  radius: 6.46
obstacles:
- id: c0
  shape: circle
  position: [83.9, 7.66]
  radius: 2.79
- id: b1
  shape: rect
  min: [77.92, 71.07]
  max: [85.38, 82.74]
- id: b2
  shape: rect
  min: [65.66, 16.14]
  max: [72.45, 23.29]
dynamic_obstacles:
- id: d0
  position: [40.13, 63.42]
  radius: 1.51
  heading: -2.07
  motion: random_walk
- id: d1
  position: [69.3, 37.34]
  radius: 1.34
  speed: 0.76
  heading: -0.2
robots:
- id: gripper-0
  position: [6.55, 80.03]
  heading: -1.42
  speed: 1.55
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 1.01
  detection_range: 13.18
- id: allround-1
  position: [56.53, 11.41]
  heading: 0.73
  speed: 0.92
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.67
  operating_cost: 3.14
  detection_range: 7.61
- id: gripper-2
  position: [92.73, 41.57]
  heading: 1.48
  speed: 1.01
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 1.03
  detection_range: 8.2
- id: allround-3
  position: [23.76, 80.18]
  heading: 2.28
  speed: 0.98
  capabilities: [push, grip, lift]
  capacity: 2.08
  operating_cost: 3.19
  detection_range: 8.94
- id: lifter-4
  position: [2.39, 31.0]
  heading: -2.84
  speed: 0.69
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 3.94
  operating_cost: 1.62
  detection_range: 13.18
- id: lifter-5
  position: [68.6, 29.87]
  heading: 1.95
  speed: 0.82
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 3.77
  operating_cost: 1.89
  detection_range: 8.7
- id: pusher-6
  position: [3.65, 43.13]
  heading: 1.83
  speed: 1.19
  turn_rate: 0.32
  capabilities: [push]
  capacity: 2.79
  operating_cost: 0.89
  detection_range: 13.73
- id: pusher-7
  position: [77.0, 48.69]
  heading: -1.96
  speed: 1.04
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.04
  operating_cost: 0.96
  detection_range: 8.69
parts:
- id: p0
  position: [77.95, 38.08]
  radius: 0.82
  weight: 2.92
  effort: 1.67
  capability: push
- id: p1
  position: [55.22, 64.62]
  radius: 1.52
  weight: 2.46
  effort: 3.75
  capability: push
- id: p2
  position: [16.6, 3.52]
  radius: 1.24
  weight: 1.87
  effort: 0.7
  capability: push
- id: p3
  position: [60.22, 85.53]
  radius: 1.95
  weight: 3.0
  effort: 1.51
  capability: lift
- id: p4
  position: [15.32, 55.73]
  radius: 0.67
  weight: 4.28
  effort: 2.27
  capability: lift
- id: p5
  position: [95.08, 82.78]
  weight: 2.56
  effort: 1.15
  capability: grip
- id: p6
  position: [27.23, 95.9]
  radius: 1.86
  weight: 3.21
  effort: 0.62
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p0, p4]
- [p2, p5]
- [p1, p6]
