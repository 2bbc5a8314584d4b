name: paper50-46
description: 'generated: graph random, 9 robots, 3 parts, 3 obstacles, 1 moving'
goal:
  position: [66.16, 61.09]
  radius: 7.95
obstacles:
- id: c0
  shape: circle
  position: [90.46, 83.46]
  radius: 2.04
- id: c1
  shape: circle
  position: [49.58, 87.09]
  radius: 5.66
- id: b2
  shape: rect
  min: [18.14, 60.59]
  max: [26.09, 73.49]
dynamic_obstacles:
- id: d0
  position: [63.39, 22.14]
  radius: 1.91
  speed: 0.47
  heading: -0.7
  motion: random_walk
robots:
- id: pusher-0
  position: [55.3, 52.19]
  heading: -0.71
  speed: 1.2
  turn_rate: 0.36
  capabilities: [push]
  capacity: 3.03
  operating_cost: 0.95
  detection_range: 11.56
- id: allround-1
  position: [51.71, 69.78]
  heading: 1.59
  speed: 0.85
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.02
  operating_cost: 3.29
  detection_range: 9.32
- id: lifter-2
  position: [86.52, 97.72]
  heading: 2.18
  speed: 0.74
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 4.24
  operating_cost: 1.6
  detection_range: 6.41
- id: gripper-3
  position: [6.83, 47.25]
  heading: 0.45
  speed: 1.08
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 1.09
  detection_range: 13.35
- id: allround-4
  position: [38.74, 40.35]
  heading: -1.77
  speed: 1.01
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 2.84
  operating_cost: 2.6
  detection_range: 9.86
- id: gripper-5
  position: [1.7, 39.78]
  heading: 2.23
  speed: 1.22
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.07
  operating_cost: 1.05
  detection_range: 12.07
- id: lifter-6
  position: [15.91, 34.24]
  heading: 1.28
  speed: 0.97
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 3.14
  operating_cost: 2.06
  detection_range: 7.04
- id: gripper-7
  position: [26.76, 85.76]
  heading: -1.46
  speed: 1.55
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.93
  operating_cost: 1.13
  detection_range: 7.48
- id: allround-8
  position: [54.43, 45.32]
  heading: -2.15
  speed: 1.04
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 2.71
  detection_range: 9.35
parts:
- id: p0
  position: [15.61, 22.11]
  radius: 1.82
  weight: 3.25
  effort: 0.85
  capability: push
- id: p1
  position: [29.94, 53.0]
  radius: 0.84
  weight: 6.94
  effort: 0.72
  capability: push
- id: p2
  position: [51.3, 42.76]
  radius: 0.93
  weight: 3.24
  effort: 1.29
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
