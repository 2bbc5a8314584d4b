name: test50b-34
description: 'generated: graph random, 5 robots, 12 parts, 3 obstacles, 3 moving'
goal:
  position: [43.54, 62.06]
  radius: 6.42
obstacles:
- id: u-base
  shape: rect
  min: [65.9, 46.03]
  max: [82.08, 47.53]
- id: u-left
  shape: rect
  min: [64.4, 29.85]
  max: [65.9, 47.53]
- id: u-right
  shape: rect
  min: [82.08, 29.85]
  max: [83.58, 47.53]
dynamic_obstacles:
- id: d0
  position: [86.52, 83.3]
  radius: 1.26
  speed: 0.75
  heading: -2.75
- id: d1
  position: [96.78, 6.14]
  radius: 1.89
  speed: 0.65
  heading: -0.5
  motion: random_walk
- id: d2
  position: [53.87, 59.61]
  radius: 1.28
  speed: 0.77
  heading: -2.63
robots:
- id: gripper-0
  position: [76.22, 3.04]
  heading: 0.03
  speed: 1.55
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 0.95
  detection_range: 7.92
- id: lifter-1
  position: [19.74, 57.21]
  heading: 2.45
  speed: 0.86
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 3.99
  operating_cost: 2.09
  detection_range: 12.33
- id: allround-2
  position: [79.3, 32.09]
  heading: -1.55
  speed: 1.14
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 2.26
  operating_cost: 2.62
  detection_range: 6.81
- id: gripper-3
  position: [98.46, 59.51]
  heading: 2.29
  speed: 1.27
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.3
  operating_cost: 0.87
  detection_range: 8.21
- id: pusher-4
  position: [9.69, 82.27]
  heading: 2.85
  speed: 0.93
  turn_rate: 0.36
  capabilities: [push]
  capacity: 3.62
  operating_cost: 1.05
  detection_range: 13.75
parts:
- id: p0
  position: [29.67, 83.57]
  radius: 1.61
  weight: 1.56
  effort: 1.41
  capability: push
- id: p1
  position: [25.08, 56.18]
  radius: 1.28
  weight: 1.21
  effort: 5.9
  capability: grip
- id: p2
  position: [92.82, 60.32]
  radius: 1.82
  weight: 2.06
  effort: 1.88
  capability: lift
- id: p3
  position: [96.2, 95.05]
  radius: 1.27
  weight: 0.52
  effort: 1.74
  capability: lift
- id: p4
  position: [30.56, 91.21]
  radius: 0.53
  effort: 0.81
  capability: grip
- id: p5
  position: [8.01, 51.15]
  radius: 0.99
  weight: 3.45
  effort: 2.92
  capability: push
- id: p6
  position: [57.4, 50.04]
  radius: 1.39
  weight: 2.35
  effort: 1.86
  capability: push
- id: p7
  position: [97.38, 24.01]
  radius: 0.75
  weight: 1.43
  effort: 1.69
  capability: grip
- id: p8
  position: [23.4, 36.74]
  radius: 1.45
  weight: 2.51
  effort: 1.34
  capability: lift
- id: p9
  position: [19.16, 83.49]
  radius: 0.76
  weight: 2.52
  effort: 1.26
  capability: push
- id: p10
  position: [36.51, 25.21]
  radius: 1.68
  weight: 1.49
  capability: grip
- id: p11
  position: [7.61, 65.84]
  radius: 0.82
  weight: 0.88
  effort: 9.86
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p0, p4]
- [p2, p5]
- [p5, p6]
- [p4, p7]
- [p4, p8]
- [p7, p9]
- [p3, p10]
- [p7, p11]
- [p7, p3]
- [p7, p8]
- [p4, p9]
- [p8, p1]
