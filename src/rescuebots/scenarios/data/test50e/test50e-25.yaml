name: test50e-25
description: 'generated: graph chain, 5 robots, 6 parts, 6 obstacles, 1 moving'
goal:
  position: [37.22, 44.66]
  radius: 5.23
obstacles:
- id: c1
  shape: circle
  position: [33.57, 5.61]
  radius: 3.11
- id: c2
  shape: circle
  position: [32.73, 64.0]
  radius: 4.4
- id: b3
  shape: rect
  min: [34.13, 82.42]
  max: [44.77, 85.76]
- id: c4
  shape: circle
  position: [38.69, 65.41]
  radius: 4.87
- id: b5
  shape: rect
  min: [86.36, 63.2]
  max: [94.47, 74.88]
- id: b6
  shape: rect
  min: [75.77, 78.62]
  max: [83.27, 87.86]
dynamic_obstacles:
- id: d0
  position: [24.11, 62.53]
  radius: 2.22
  speed: 0.4
  heading: -2.31
  motion: random_walk
robots:
- id: gripper-0
  position: [32.27, 77.97]
  heading: -1.36
  speed: 1.36
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.44
  operating_cost: 1.19
  detection_range: 6.6
- id: allround-1
  position: [29.1, 40.53]
  heading: -3.14
  speed: 1.01
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.16
  operating_cost: 3.54
  detection_range: 8.09
- id: lifter-2
  position: [77.49, 10.87]
  heading: 1.62
  speed: 0.81
  turn_rate: 0.44
  capabilities: [lift, push]
  capacity: 4.69
  operating_cost: 1.82
  detection_range: 11.66
- id: pusher-3
  position: [19.16, 71.07]
  heading: -1.52
  speed: 1.24
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.27
  operating_cost: 0.89
  detection_range: 13.95
- id: allround-4
  position: [49.13, 28.59]
  heading: -2.82
  speed: 1.17
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 2.47
  operating_cost: 3.14
  detection_range: 12.06
parts:
- id: p0
  position: [65.9, 34.1]
  radius: 1.85
  weight: 1.68
  effort: 4.86
  capability: grip
- id: p1
  position: [92.93, 53.26]
  radius: 1.32
  weight: 4.57
  effort: 1.35
  capability: push
- id: p2
  position: [44.21, 72.85]
  radius: 0.65
  weight: 4.86
  effort: 0.73
  capability: push
- id: p3
  position: [55.3, 29.39]
  radius: 1.61
  weight: 3.52
  effort: 0.53
  capability: push
- id: p4
  position: [61.47, 58.67]
  radius: 0.76
  weight: 5.44
  effort: 1.79
  capability: push
- id: p5
  position: [88.62, 50.84]
  radius: 1.43
  weight: 1.8
  effort: 3.6
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
