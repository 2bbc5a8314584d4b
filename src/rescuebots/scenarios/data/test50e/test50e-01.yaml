name: test50e-01
description: 'generated: graph chain, 5 robots, 7 parts, 3 obstacles, 2 moving'
goal:
  position: [41.65, 34.98]
  radius: 6.86
obstacles:
- id: c0
  shape: circle
  position: [87.22, 96.02]
  radius: 3.62
- id: b1
  shape: rect
  min: [30.25, 11.98]
  max: [38.37, 21.45]
- id: c2
  shape: circle
  position: [64.76, 51.72]
  radius: 4.93
dynamic_obstacles:
- id: d0
  position: [59.16, 74.03]
  radius: 1.91
  speed: 0.36
  heading: 2.48
- id: d1
  position: [89.84, 34.32]
  radius: 2.43
  speed: 0.21
  heading: -1.72
  motion: random_walk
robots:
- id: pusher-0
  position: [38.2, 88.85]
  heading: 0.38
  speed: 1.18
  turn_rate: 0.76
  capabilities: [push]
  capacity: 2.57
  operating_cost: 1.02
  detection_range: 13.7
- id: gripper-1
  position: [20.38, 40.0]
  heading: -3.12
  speed: 1.14
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 1.02
  detection_range: 13.97
- id: lifter-2
  position: [69.74, 83.69]
  heading: -0.73
  speed: 0.61
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.36
  operating_cost: 2.39
  detection_range: 9.37
- id: lifter-3
  position: [51.23, 85.69]
  heading: -1.51
  speed: 0.83
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 5.01
  operating_cost: 2.38
  detection_range: 8.97
- id: allround-4
  position: [15.15, 34.64]
  heading: -1.27
  speed: 0.93
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.18
  operating_cost: 2.68
  detection_range: 12.67
parts:
- id: p0
  position: [26.57, 23.82]
  radius: 1.81
  weight: 1.89
  effort: 6.84
  capability: push
- id: p1
  position: [43.14, 59.63]
  radius: 1.97
  weight: 0.7
  effort: 1.51
  capability: grip
- id: p2
  position: [33.03, 88.5]
  radius: 0.59
  weight: 0.35
  effort: 19.95
  capability: grip
- id: p3
  position: [65.05, 80.27]
  radius: 1.24
  weight: 1.14
  effort: 0.7
  capability: push
- id: p4
  position: [79.96, 13.68]
  radius: 0.62
  weight: 0.97
  effort: 1.2
  capability: push
- id: p5
  position: [44.61, 82.02]
  radius: 1.84
  weight: 3.9
  effort: 1.09
  capability: push
- id: p6
  position: [12.45, 57.06]
  radius: 1.45
  weight: 4.09
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
