name: test50-13
description: 'generated: graph chain, 6 robots, 7 parts, 3 obstacles, 3 moving'
goal:
  position: [44.55, 46.85]
  radius: 6.07
obstacles:
- id: c0
  shape: circle
  position: [95.26, 38.77]
  radius: 4.32
- id: c1
  shape: circle
  position: [82.55, 11.93]
  radius: 5.21
- id: b2
  shape: rect
  min: [40.59, 66.31]
  max: [45.39, 73.65]
dynamic_obstacles:
- id: d0
  position: [94.28, 10.19]
  radius: 1.73
  speed: 0.43
  heading: -1.53
  motion: random_walk
- id: d1
  position: [89.54, 78.44]
  radius: 1.37
  speed: 0.69
  heading: -2.24
- id: d2
  position: [87.72, 19.49]
  radius: 1.26
  speed: 0.6
  heading: 3.03
robots:
- id: pusher-0
  position: [59.77, 16.51]
  heading: -0.16
  speed: 0.96
  turn_rate: 0.65
  capabilities: [push]
  capacity: 3.53
  operating_cost: 0.95
  detection_range: 10.72
- id: lifter-1
  position: [16.87, 14.99]
  heading: -0.04
  speed: 0.6
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 5.56
  operating_cost: 2.23
  detection_range: 6.09
- id: gripper-2
  position: [54.16, 80.83]
  heading: -3.14
  speed: 1.03
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 1.08
  detection_range: 9.26
- id: gripper-3
  position: [95.14, 4.53]
  heading: 1.61
  speed: 1.58
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 0.98
  detection_range: 13.47
- id: allround-4
  position: [9.59, 58.24]
  heading: 0.43
  speed: 1.18
  turn_rate: 0.79
  capabilities: [push, grip, lift]
  capacity: 2.43
  operating_cost: 3.02
  detection_range: 13.02
- id: pusher-5
  position: [62.5, 19.1]
  heading: -1.72
  speed: 1.03
  turn_rate: 0.77
  capabilities: [push]
  capacity: 3.6
  operating_cost: 0.89
  detection_range: 13.34
parts:
- id: p0
  position: [18.3, 8.75]
  radius: 0.82
  weight: 7.71
  effort: 1.96
  capability: push
- id: p1
  position: [24.44, 13.72]
  radius: 1.57
  weight: 4.51
  effort: 2.0
  capability: push
- id: p2
  position: [11.66, 87.68]
  radius: 1.06
  weight: 3.07
  effort: 0.7
  capability: push
- id: p3
  position: [79.32, 95.09]
  radius: 1.12
  weight: 3.03
  effort: 1.41
  capability: push
- id: p4
  position: [14.69, 23.72]
  radius: 0.98
  weight: 4.57
  effort: 3.32
  capability: lift
- id: p5
  position: [54.42, 20.18]
  radius: 1.57
  weight: 1.1
  effort: 0.72
  capability: lift
- id: p6
  position: [3.39, 86.52]
  radius: 1.2
  weight: 0.56
  effort: 1.4
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
