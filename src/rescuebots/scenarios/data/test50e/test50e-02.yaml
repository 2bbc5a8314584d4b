name: test50e-02
description: 'generated: graph tree, 8 robots, 6 parts, 5 obstacles, 1 moving'
goal:
  position: [50.9, 57.56]
  radius: 7.22
obstacles:
- id: c0
  shape: circle
  position: [5.53, 33.55]
  radius: 2.69
- id: b1
  shape: rect
  min: [41.21, 19.56]
  max: [55.12, 24.57]
- id: c2
  shape: circle
  position: [57.48, 5.31]
  radius: 2.83
- id: b3
  shape: rect
  min: [60.32, 21.49]
  max: [72.22, 27.13]
- id: c4
  shape: circle
  position: [70.83, 95.41]
  radius: 4.3
dynamic_obstacles:
- id: d0
  position: [53.52, 94.58]
  radius: 2.23
  speed: 0.6
  heading: 2.42
  motion: random_walk
robots:
- id: lifter-0
  position: [20.27, 87.51]
  heading: -2.22
  speed: 0.69
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 4.32
  operating_cost: 2.35
  detection_range: 10.07
- id: allround-1
  position: [63.07, 76.57]
  heading: -2.33
  speed: 0.99
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 3.09
  detection_range: 9.92
- id: gripper-2
  position: [50.71, 45.59]
  heading: -1.98
  speed: 1.09
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.45
  operating_cost: 1.14
  detection_range: 8.82
- id: pusher-3
  position: [10.25, 19.95]
  heading: -0.51
  speed: 1.17
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.87
  operating_cost: 0.97
  detection_range: 13.82
- id: lifter-4
  position: [42.2, 65.46]
  heading: -2.25
  speed: 0.61
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 3.6
  operating_cost: 1.61
  detection_range: 9.35
- id: allround-5
  position: [9.67, 74.01]
  heading: -0.32
  speed: 1.15
  turn_rate: 0.56
  capabilities: [push, grip, lift]
  capacity: 2.15
  operating_cost: 2.77
  detection_range: 6.87
- id: pusher-6
  position: [79.83, 73.14]
  heading: 0.81
  speed: 1.14
  turn_rate: 0.52
  capabilities: [push]
  capacity: 2.14
  operating_cost: 0.92
  detection_range: 6.83
- id: pusher-7
  position: [19.19, 68.6]
  heading: 0.72
  speed: 1.1
  capabilities: [push]
  capacity: 3.31
  operating_cost: 1.12
  detection_range: 10.14
parts:
- id: p0
  position: [87.51, 72.96]
  radius: 1.76
  weight: 0.41
  effort: 1.16
  capability: lift
- id: p1
  position: [61.03, 90.59]
  radius: 0.83
  weight: 0.6
  effort: 1.08
  capability: lift
- id: p2
  position: [46.88, 73.63]
  radius: 1.44
  weight: 1.05
  effort: 0.81
  capability: grip
- id: p3
  position: [68.2, 79.27]
  radius: 1.91
  weight: 5.77
  effort: 1.77
  capability: lift
- id: p4
  position: [20.29, 71.47]
  radius: 1.23
  weight: 3.03
  effort: 0.84
  capability: lift
- id: p5
  position: [76.51, 14.97]
  radius: 0.68
  weight: 1.4
  effort: 1.5
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p0, p4]
- [p2, p5]
