name: test50-10
description: 'generated: graph random, 4 robots, 5 parts, 1 obstacles, 3 moving'
goal:
  position: [38.82, 59.28]
  radius: 5.26
obstacles:
- id: b0
  shape: rect
  min: [10.58, 72.55]
  max: [13.13, 74.62]
dynamic_obstacles:
- id: d0
  position: [61.33, 9.91]
  radius: 1.28
  speed: 0.66
  heading: -2.83
- id: d1
  position: [94.74, 88.86]
  radius: 2.2
  speed: 0.79
  heading: -0.88
- id: d2
  position: [57.06, 43.85]
  radius: 1.25
  speed: 0.59
  heading: -1.87
  motion: random_walk
robots:
- id: lifter-0
  position: [4.27, 25.88]
  heading: 2.1
  speed: 0.64
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 4.14
  operating_cost: 2.03
  detection_range: 10.14
- id: gripper-1
  position: [72.48, 38.55]
  heading: -1.23
  speed: 1.17
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.61
  operating_cost: 1.07
  detection_range: 13.41
- id: pusher-2
  position: [79.63, 54.14]
  heading: -1.3
  speed: 1.27
  turn_rate: 0.77
  capabilities: [push]
  capacity: 2.01
  operating_cost: 1.13
  detection_range: 9.31
- id: allround-3
  position: [15.5, 60.72]
  heading: -1.08
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 3.13
  detection_range: 9.81
parts:
- id: p0
  position: [2.75, 36.45]
  radius: 0.69
  weight: 1.19
  effort: 1.6
  capability: lift
- id: p1
  position: [87.98, 87.17]
  radius: 0.59
  weight: 1.28
  effort: 5.11
  capability: push
- id: p2
  position: [63.19, 31.53]
  radius: 0.78
  weight: 3.01
  effort: 1.73
  capability: lift
- id: p3
  position: [57.39, 70.09]
  radius: 1.31
  weight: 3.73
  effort: 1.32
  capability: lift
- id: p4
  position: [74.1, 92.72]
  radius: 0.98
  weight: 1.93
  effort: 1.42
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p4, p3]
- [p2, p0]
