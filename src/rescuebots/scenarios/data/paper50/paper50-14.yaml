name: paper50-14
description: 'generated: graph tree, 7 robots, 7 parts, 2 obstacles, 3 moving'
goal:
  position: [38.73, 64.68]
  radius: 6.97
obstacles:
- id: b0
  shape: rect
  min: [85.85, 30.9]
  max: [94.15, 40.41]
- id: b1
  shape: rect
  min: [82.75, 15.25]
  max: [85.04, 17.37]
dynamic_obstacles:
- id: d0
  position: [12.64, 76.14]
  radius: 1.55
  speed: 0.52
  heading: 0.08
- id: d1
  position: [20.09, 16.11]
  radius: 1.24
  speed: 0.39
  heading: -0.74
  motion: random_walk
- id: d2
  position: [4.55, 68.77]
  radius: 1.43
  speed: 0.44
  heading: -0.63
  motion: random_walk
robots:
- id: allround-0
  position: [29.36, 47.71]
  heading: 0.6
  speed: 1.18
  turn_rate: 0.76
  capabilities: [push, grip, lift]
  capacity: 3.47
  operating_cost: 2.77
  detection_range: 8.4
- id: gripper-1
  position: [13.15, 91.79]
  heading: 2.27
  speed: 1.04
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.01
  operating_cost: 0.88
  detection_range: 13.95
- id: allround-2
  position: [47.15, 41.17]
  heading: 1.75
  speed: 1.16
  turn_rate: 0.79
  capabilities: [push, grip, lift]
  capacity: 2.19
  operating_cost: 3.56
  detection_range: 12.2
- id: pusher-3
  position: [23.12, 86.86]
  heading: 2.52
  speed: 1.15
  turn_rate: 0.63
  capabilities: [push]
  capacity: 3.72
  operating_cost: 0.82
  detection_range: 12.71
- id: lifter-4
  position: [7.08, 11.11]
  heading: -1.62
  speed: 0.61
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 4.31
  operating_cost: 1.7
  detection_range: 9.46
- id: pusher-5
  position: [57.46, 2.42]
  heading: -0.71
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.05
  operating_cost: 1.0
  detection_range: 12.3
- id: pusher-6
  position: [42.6, 49.65]
  heading: -2.01
  speed: 1.27
  turn_rate: 0.33
  capabilities: [push]
  capacity: 3.43
  operating_cost: 1.09
  detection_range: 11.37
parts:
- id: p0
  position: [96.94, 84.64]
  radius: 0.64
  weight: 0.93
  effort: 1.75
  capability: lift
- id: p1
  position: [2.21, 41.28]
  radius: 1.15
  weight: 3.29
  effort: 1.11
  capability: push
- id: p2
  position: [72.26, 6.06]
  radius: 1.02
  weight: 2.47
  effort: 1.32
  capability: lift
- id: p3
  position: [92.28, 48.42]
  radius: 0.78
  weight: 4.26
  effort: 1.38
  capability: lift
- id: p4
  position: [44.51, 43.63]
  radius: 1.92
  weight: 2.92
  effort: 1.69
  capability: grip
- id: p5
  position: [90.32, 24.63]
  radius: 1.7
  weight: 2.61
  effort: 0.7
  capability: grip
- id: p6
  position: [46.43, 81.0]
  radius: 1.5
  weight: 3.57
  effort: 1.18
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p0, p4]
- [p0, p5]
- [p4, p6]
