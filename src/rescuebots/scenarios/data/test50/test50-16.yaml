name: test50-16
description: 'generated: graph random, 5 robots, 5 parts, 2 obstacles, 1 moving'
goal:
  position: [44.73, 46.26]
  radius: 7.54
obstacles:
- id: c0
  shape: circle
  position: [49.28, 8.62]
  radius: 5.36
- id: b1
  shape: rect
  min: [68.91, 3.34]
  max: [79.21, 15.32]
dynamic_obstacles:
- id: d0
  position: [3.66, 60.03]
  radius: 2.24
  speed: 0.25
  heading: -1.07
  motion: random_walk
robots:
- id: lifter-0
  position: [12.02, 53.85]
  heading: -1.48
  speed: 0.61
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 4.68
  operating_cost: 1.75
  detection_range: 12.73
- id: lifter-1
  position: [54.17, 86.16]
  heading: 2.17
  speed: 0.93
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 4.61
  operating_cost: 1.69
  detection_range: 11.24
- id: allround-2
  position: [31.11, 83.39]
  heading: -2.39
  speed: 1.07
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.38
  operating_cost: 2.81
  detection_range: 12.85
- id: gripper-3
  position: [6.93, 68.93]
  heading: 0.41
  speed: 1.42
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.76
  operating_cost: 1.03
  detection_range: 13.5
- id: pusher-4
  position: [10.97, 87.45]
  heading: -1.6
  speed: 1.29
  turn_rate: 0.78
  capabilities: [push]
  capacity: 2.01
  operating_cost: 0.8
  detection_range: 11.3
parts:
- id: p0
  position: [4.76, 72.84]
  radius: 1.16
  weight: 2.31
  effort: 0.97
  capability: lift
- id: p1
  position: [4.8, 15.83]
  radius: 1.99
  weight: 2.91
  effort: 2.48
  capability: grip
- id: p2
  position: [3.53, 69.65]
  radius: 0.83
  weight: 5.92
  effort: 1.08
  capability: push
- id: p3
  position: [63.34, 70.69]
  radius: 1.48
  weight: 4.44
  effort: 0.97
  capability: push
- id: p4
  position: [61.62, 77.14]
  radius: 0.84
  weight: 8.49
  effort: 1.1
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p0, p4]
- [p3, p0]
- [p2, p4]
