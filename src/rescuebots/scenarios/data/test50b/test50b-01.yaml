name: test50b-01
description: 'generated: graph chain, 10 robots, 8 parts, 6 obstacles, 1 moving'
goal:
  position: [38.58, 65.41]
  radius: 5.51
obstacles:
- id: c0
  shape: circle
  position: [55.91, 34.47]
  radius: 3.04
- id: b1
  shape: rect
  min: [60.85, 46.55]
  max: [69.04, 56.41]
- id: b2
  shape: rect
  min: [23.44, 15.01]
  max: [30.0, 25.75]
- id: c3
  shape: circle
  position: [59.41, 52.29]
  radius: 3.69
- id: b4
  shape: rect
  min: [92.23, 89.75]
  max: [97.68, 98.2]
- id: c5
  shape: circle
  position: [90.54, 36.02]
  radius: 3.09
dynamic_obstacles:
- id: d0
  position: [40.19, 60.1]
  radius: 1.58
  speed: 0.34
  heading: -2.06
  motion: random_walk
robots:
- id: lifter-0
  position: [13.51, 87.14]
  heading: 0.62
  speed: 0.94
  capabilities: [lift, push]
  capacity: 5.85
  operating_cost: 1.92
  detection_range: 9.53
- id: pusher-1
  position: [41.93, 36.38]
  heading: -1.84
  speed: 1.21
  turn_rate: 0.39
  capabilities: [push]
  capacity: 2.1
  operating_cost: 1.12
  detection_range: 8.48
- id: gripper-2
  position: [81.92, 71.32]
  heading: -1.42
  speed: 1.34
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.55
  operating_cost: 0.81
  detection_range: 11.65
- id: pusher-3
  position: [34.86, 26.46]
  heading: 2.17
  speed: 1.27
  turn_rate: 0.64
  capabilities: [push]
  capacity: 2.87
  operating_cost: 1.19
  detection_range: 13.65
- id: lifter-4
  position: [81.28, 78.29]
  heading: 0.78
  speed: 0.89
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 5.7
  operating_cost: 1.63
  detection_range: 12.55
- id: gripper-5
  position: [65.2, 3.24]
  heading: -1.16
  speed: 1.05
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.61
  operating_cost: 0.9
  detection_range: 10.28
- id: allround-6
  position: [88.53, 57.45]
  heading: 0.59
  speed: 0.84
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 3.4
  operating_cost: 3.07
  detection_range: 6.56
- id: pusher-7
  position: [10.81, 26.53]
  heading: -1.2
  speed: 1.16
  turn_rate: 0.59
  capabilities: [push]
  capacity: 2.13
  operating_cost: 0.86
  detection_range: 9.62
- id: lifter-8
  position: [35.46, 56.11]
  heading: 0.19
  speed: 0.67
  capabilities: [lift, push]
  capacity: 3.53
  operating_cost: 1.78
  detection_range: 9.5
- id: pusher-9
  position: [48.82, 43.22]
  heading: -1.24
  speed: 1.04
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.05
  operating_cost: 0.83
  detection_range: 10.22
parts:
- id: p0
  position: [52.86, 89.7]
  radius: 1.62
  weight: 5.76
  effort: 1.04
  capability: push
- id: p1
  position: [59.8, 12.18]
  radius: 0.71
  weight: 5.32
  effort: 0.88
  capability: lift
- id: p2
  position: [98.0, 45.42]
  radius: 0.52
  weight: 3.1
  effort: 1.66
  capability: lift
- id: p3
  position: [43.38, 77.63]
  radius: 1.96
  weight: 9.11
  effort: 1.91
  capability: lift
- id: p4
  position: [4.85, 22.5]
  radius: 0.87
  weight: 10.85
  effort: 1.94
  capability: push
- id: p5
  position: [83.83, 94.57]
  radius: 0.94
  weight: 3.34
  effort: 1.57
  capability: lift
- id: p6
  position: [88.85, 65.23]
  radius: 1.21
  weight: 5.72
  effort: 1.7
  capability: push
- id: p7
  position: [57.29, 79.67]
  radius: 1.57
  weight: 3.22
  effort: 1.25
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
