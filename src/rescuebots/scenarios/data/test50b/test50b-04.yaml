name: test50b-04
description: 'generated: graph random, 8 robots, 3 parts, 10 obstacles, 2 moving'
goal:
  position: [49.64, 31.61]
  radius: 7.14
obstacles:
- id: b0
  shape: rect
  min: [83.53, 76.5]
  max: [90.24, 87.32]
- id: c1
  shape: circle
  position: [88.79, 38.64]
  radius: 5.06
- id: b2
  shape: rect
  min: [84.37, 56.34]
  max: [87.36, 60.46]
- id: c3
  shape: circle
  position: [16.8, 18.44]
  radius: 5.96
- id: c4
  shape: circle
  position: [16.56, 95.57]
  radius: 4.13
- id: b5
  shape: rect
  min: [69.5, 32.69]
  max: [77.38, 45.93]
- id: c6
  shape: circle
  position: [51.8, 89.03]
  radius: 4.18
- id: b7
  shape: rect
  min: [16.03, 50.34]
  max: [27.12, 59.57]
- id: c8
  shape: circle
  position: [47.96, 9.4]
  radius: 5.69
- id: c9
  shape: circle
  position: [58.04, 76.71]
  radius: 5.33
dynamic_obstacles:
- id: d0
  position: [42.2, 86.11]
  radius: 1.72
  speed: 0.69
  heading: -0.75
- id: d1
  position: [3.31, 83.38]
  radius: 1.98
  speed: 0.38
  heading: 2.98
robots:
- id: pusher-0
  position: [51.95, 64.08]
  heading: 2.3
  speed: 0.85
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.3
  operating_cost: 1.16
  detection_range: 10.71
- id: gripper-1
  position: [34.84, 77.89]
  heading: -0.1
  speed: 1.11
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 0.98
  detection_range: 7.72
- id: lifter-2
  position: [31.63, 46.02]
  heading: -2.64
  speed: 0.62
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 5.97
  operating_cost: 1.75
  detection_range: 11.83
- id: gripper-3
  position: [68.04, 75.45]
  heading: -0.58
  speed: 1.02
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.98
  operating_cost: 1.19
  detection_range: 8.0
- id: allround-4
  position: [18.46, 80.61]
  heading: -0.95
  speed: 1.07
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.77
  operating_cost: 3.4
  detection_range: 12.32
- id: allround-5
  position: [61.64, 37.1]
  heading: 2.53
  speed: 0.81
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 3.1
  operating_cost: 2.76
  detection_range: 11.92
- id: pusher-6
  position: [64.42, 50.65]
  heading: -1.85
  speed: 1.27
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.36
  operating_cost: 1.15
  detection_range: 13.61
- id: gripper-7
  position: [3.84, 35.07]
  heading: 1.36
  speed: 1.37
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 1.12
  detection_range: 7.21
parts:
- id: p0
  position: [26.27, 83.09]
  radius: 1.05
  weight: 6.54
  effort: 1.23
  capability: push
- id: p1
  position: [30.99, 29.97]
  radius: 1.37
  weight: 5.77
  effort: 0.57
  capability: lift
- id: p2
  position: [88.11, 13.23]
  radius: 1.55
  weight: 4.42
  effort: 2.72
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p0, p2]
