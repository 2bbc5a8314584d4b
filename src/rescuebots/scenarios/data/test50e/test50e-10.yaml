name: test50e-10
description: 'generated: graph random, 9 robots, 3 parts, 2 obstacles, 2 moving'
goal:
  position: [43.44, 47.44]
  radius: 7.27
obstacles:
- id: b0
  shape: rect
  min: [77.35, 17.85]
  max: [85.34, 20.19]
- id: c1
  shape: circle
  position: [44.42, 68.61]
  radius: 2.68
dynamic_obstacles:
- id: d0
  position: [14.7, 8.74]
  radius: 1.25
  heading: 2.75
- id: d1
  position: [71.82, 94.03]
  radius: 2.24
  heading: 2.28
robots:
- id: lifter-0
  position: [92.55, 50.14]
  heading: 1.2
  speed: 0.85
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.0
  operating_cost: 1.82
  detection_range: 13.01
- id: allround-1
  position: [88.11, 13.86]
  heading: -2.56
  speed: 1.1
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 3.21
  operating_cost: 3.11
  detection_range: 7.04
- id: gripper-2
  position: [31.18, 85.2]
  heading: 0.32
  speed: 1.47
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.93
  operating_cost: 1.18
  detection_range: 7.54
- id: pusher-3
  position: [26.33, 48.59]
  heading: -2.18
  speed: 1.23
  turn_rate: 0.42
  capabilities: [push]
  capacity: 2.57
  operating_cost: 0.81
  detection_range: 7.78
- id: pusher-4
  position: [37.73, 31.05]
  heading: 3.14
  speed: 1.24
  turn_rate: 0.6
  capabilities: [push]
  capacity: 3.02
  operating_cost: 1.17
  detection_range: 11.94
- id: allround-5
  position: [5.41, 70.37]
  heading: 0.5
  speed: 1.07
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 2.27
  operating_cost: 3.44
  detection_range: 11.36
- id: pusher-6
  position: [26.11, 62.27]
  heading: 0.22
  speed: 0.94
  turn_rate: 0.55
  capabilities: [push]
  capacity: 2.89
  operating_cost: 1.12
  detection_range: 10.72
- id: allround-7
  position: [31.67, 37.61]
  heading: -0.24
  speed: 0.96
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 2.28
  operating_cost: 3.11
  detection_range: 7.86
- id: pusher-8
  position: [23.99, 50.69]
  heading: 0.33
  speed: 0.89
  turn_rate: 0.74
  capabilities: [push]
  capacity: 2.96
  operating_cost: 0.95
  detection_range: 6.89
parts:
- id: p0
  position: [70.77, 3.32]
  radius: 0.95
  weight: 1.51
  effort: 4.67
  capability: lift
- id: p1
  position: [65.21, 35.74]
  radius: 1.38
  weight: 1.84
  effort: 1.25
  capability: grip
- id: p2
  position: [23.84, 37.79]
  radius: 1.29
  weight: 2.76
  effort: 1.18
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p1]
