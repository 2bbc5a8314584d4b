name: test50-01
description: 'generated: graph chain, 7 robots, 8 parts, 8 obstacles, 2 moving'
goal:
  position: [63.57, 42.44]
  radius: 6.33
obstacles:
- id: c0
  shape: circle
  position: [17.0, 91.54]
  radius: 4.97
- id: c1
  shape: circle
  position: [79.93, 35.5]
  radius: 5.36
- id: b2
  shape: rect
  min: [38.98, 60.62]
  max: [52.65, 69.95]
- id: b3
  shape: rect
  min: [15.47, 82.82]
  max: [21.51, 95.67]
- id: c4
  shape: circle
  position: [83.53, 10.64]
  radius: 3.3
- id: b5
  shape: rect
  min: [5.63, 60.62]
  max: [11.04, 67.74]
- id: b6
  shape: rect
  min: [36.7, 22.12]
  max: [41.04, 30.54]
- id: c7
  shape: circle
  position: [15.78, 69.33]
  radius: 5.21
dynamic_obstacles:
- id: d0
  position: [79.45, 25.39]
  radius: 1.04
  speed: 0.49
  heading: -3.1
  motion: random_walk
- id: d1
  position: [32.0, 41.06]
  radius: 2.4
  speed: 0.26
  heading: 0.02
robots:
- id: lifter-0
  position: [7.14, 85.16]
  heading: -1.21
  speed: 0.94
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 3.18
  operating_cost: 2.04
  detection_range: 10.53
- id: allround-1
  position: [2.12, 46.75]
  heading: 2.63
  speed: 0.95
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 2.24
  operating_cost: 2.97
  detection_range: 10.45
- id: lifter-2
  position: [17.52, 21.93]
  heading: -2.05
  speed: 0.86
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.49
  operating_cost: 2.19
  detection_range: 7.34
- id: gripper-3
  position: [81.1, 96.06]
  heading: 1.31
  speed: 1.33
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.21
  operating_cost: 0.94
  detection_range: 7.67
- id: pusher-4
  position: [42.1, 14.79]
  heading: -1.44
  speed: 0.84
  turn_rate: 0.74
  capabilities: [push]
  capacity: 2.31
  operating_cost: 0.83
  detection_range: 8.7
- id: gripper-5
  position: [68.25, 20.03]
  heading: -0.12
  speed: 1.23
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.5
  operating_cost: 1.07
  detection_range: 7.51
- id: lifter-6
  position: [24.81, 72.76]
  heading: -2.99
  speed: 0.98
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 4.7
  operating_cost: 1.95
  detection_range: 13.86
parts:
- id: p0
  position: [75.74, 84.53]
  radius: 1.1
  weight: 1.53
  effort: 2.95
  capability: grip
- id: p1
  position: [69.32, 97.15]
  radius: 1.68
  weight: 3.69
  effort: 1.93
  capability: grip
- id: p2
  position: [95.87, 16.19]
  radius: 1.89
  weight: 0.59
  effort: 9.55
  capability: grip
- id: p3
  position: [5.96, 16.51]
  radius: 1.18
  weight: 1.97
  effort: 0.56
  capability: grip
- id: p4
  position: [74.83, 87.98]
  radius: 1.25
  weight: 0.86
  effort: 4.44
  capability: grip
- id: p5
  position: [23.46, 28.56]
  radius: 1.56
  weight: 3.69
  effort: 1.34
  capability: lift
- id: p6
  position: [30.84, 16.87]
  radius: 0.5
  weight: 2.33
  effort: 1.66
  capability: lift
- id: p7
  position: [96.91, 41.12]
  radius: 1.52
  weight: 6.61
  effort: 2.0
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
