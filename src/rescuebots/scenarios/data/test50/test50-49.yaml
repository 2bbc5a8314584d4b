name: test50-49
description: 'generated: graph chain, 7 robots, 9 parts, 0 obstacles, 0 moving'
goal:
  position: [35.02, 52.87]
  radius: 5.4
robots:
- id: gripper-0
  position: [97.94, 24.28]
  heading: 0.14
  speed: 1.25
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 0.9
  detection_range: 9.45
- id: gripper-1
  position: [98.15, 63.4]
  heading: 2.46
  speed: 1.53
  turn_rate: 0.3
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 0.94
  detection_range: 7.25
- id: lifter-2
  position: [2.42, 62.41]
  heading: -1.64
  speed: 0.69
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 5.45
  operating_cost: 1.99
  detection_range: 6.05
- id: pusher-3
  position: [79.09, 8.72]
  heading: -1.86
  speed: 1.28
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.22
  operating_cost: 1.01
  detection_range: 10.35
- id: allround-4
  position: [77.95, 3.86]
  heading: -0.92
  speed: 0.96
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.0
  operating_cost: 2.61
  detection_range: 12.65
- id: pusher-5
  position: [23.35, 17.51]
  heading: 0.24
  speed: 1.11
  turn_rate: 0.39
  capabilities: [push]
  capacity: 2.1
  operating_cost: 1.18
  detection_range: 11.85
- id: pusher-6
  position: [86.67, 89.47]
  heading: 3.13
  speed: 1.15
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.94
  operating_cost: 0.86
  detection_range: 8.62
parts:
- id: p0
  position: [37.94, 11.96]
  radius: 0.98
  weight: 4.83
  effort: 0.56
  capability: lift
- id: p1
  position: [91.71, 97.81]
  radius: 0.84
  weight: 3.59
  effort: 1.55
  capability: push
- id: p2
  position: [25.05, 36.01]
  radius: 0.85
  weight: 1.61
  effort: 0.96
  capability: grip
- id: p3
  position: [94.74, 46.2]
  radius: 1.18
  weight: 4.92
  effort: 2.76
  capability: lift
- id: p4
  position: [27.43, 28.48]
  radius: 1.01
  weight: 1.35
  effort: 0.95
  capability: grip
- id: p5
  position: [26.23, 61.31]
  radius: 1.83
  weight: 3.74
  effort: 1.48
  capability: lift
- id: p6
  position: [87.95, 71.66]
  radius: 1.12
  weight: 7.18
  effort: 1.75
  capability: push
- id: p7
  position: [80.58, 83.3]
  radius: 1.66
  weight: 1.83
  effort: 0.52
  capability: grip
- id: p8
  position: [61.45, 45.61]
  radius: 1.45
  weight: 0.94
  effort: 4.61
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
