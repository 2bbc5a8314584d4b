name: test50e-26
description: 'generated: graph tree, 7 robots, 3 parts, 0 obstacles, 3 moving'
goal:
  position: [61.88, 30.61]
  radius: 5.76
dynamic_obstacles:
- id: d0
  position: [92.76, 7.03]
  radius: 2.12
  speed: 0.48
  heading: 1.28
  motion: random_walk
- id: d1
  position: [78.06, 48.72]
  radius: 1.81
  speed: 0.72
  heading: 0.49
- id: d2
  position: [89.8, 20.03]
  radius: 1.82
  speed: 0.76
  heading: 0.26
robots:
- id: allround-0
  position: [84.07, 12.6]
  heading: 1.5
  speed: 1.1
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.26
  operating_cost: 2.93
  detection_range: 10.5
- id: gripper-1
  position: [16.31, 28.64]
  heading: -0.42
  speed: 1.21
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.69
  operating_cost: 1.0
  detection_range: 13.12
- id: allround-2
  position: [71.02, 12.58]
  heading: -0.49
  speed: 0.82
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.94
  operating_cost: 2.56
  detection_range: 9.64
- id: pusher-3
  position: [40.39, 6.21]
  heading: 0.32
  speed: 1.23
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.43
  operating_cost: 0.98
  detection_range: 10.15
- id: lifter-4
  position: [92.76, 93.48]
  heading: -2.22
  speed: 0.94
  turn_rate: 0.67
  capabilities: [lift, push]
  capacity: 4.29
  operating_cost: 1.67
  detection_range: 8.16
- id: allround-5
  position: [90.38, 86.87]
  heading: -0.99
  speed: 0.87
  turn_rate: 0.8
  capabilities: [push, grip, lift]
  capacity: 2.7
  operating_cost: 3.19
  detection_range: 9.17
- id: gripper-6
  position: [27.53, 33.02]
  heading: -2.89
  speed: 1.38
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 2.0
  operating_cost: 1.02
  detection_range: 12.09
parts:
- id: p0
  position: [10.64, 63.07]
  radius: 0.59
  weight: 5.81
  effort: 1.34
  capability: push
- id: p1
  position: [42.64, 31.29]
  radius: 0.62
  weight: 2.88
  effort: 0.97
  capability: push
- id: p2
  position: [17.86, 10.64]
  radius: 1.62
  weight: 4.3
  effort: 1.64
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
