name: test50-26
description: 'generated: graph tree, 7 robots, 5 parts, 3 obstacles, 2 moving'
goal:
  position: [51.54, 51.28]
  radius: 7.16
obstacles:
- id: c0
  shape: circle
  position: [97.65, 15.41]
  radius: 2.08
- id: c1
  shape: circle
  position: [25.28, 78.34]
  radius: 3.04
- id: c2
  shape: circle
  position: [26.01, 41.95]
  radius: 5.06
dynamic_obstacles:
- id: d0
  position: [96.21, 96.54]
  radius: 1.12
  speed: 0.23
  heading: 1.14
  motion: random_walk
- id: d1
  position: [64.77, 64.98]
  radius: 1.47
  speed: 0.21
  heading: 2.42
robots:
- id: allround-0
  position: [34.15, 91.37]
  heading: 0.85
  speed: 1.15
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 2.42
  detection_range: 6.49
- id: allround-1
  position: [10.99, 79.7]
  heading: -1.69
  speed: 1.08
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 3.24
  operating_cost: 3.33
  detection_range: 9.02
- id: lifter-2
  position: [62.41, 12.22]
  heading: 1.41
  speed: 0.89
  turn_rate: 0.67
  capabilities: [lift, push]
  capacity: 4.84
  operating_cost: 1.88
  detection_range: 12.51
- id: pusher-3
  position: [27.51, 7.67]
  heading: -2.88
  speed: 1.3
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.64
  operating_cost: 1.05
  detection_range: 13.45
- id: gripper-4
  position: [96.48, 91.15]
  heading: 1.64
  speed: 1.29
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.53
  operating_cost: 0.96
  detection_range: 13.7
- id: lifter-5
  position: [70.03, 15.57]
  heading: 1.0
  speed: 0.68
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 3.18
  operating_cost: 1.85
  detection_range: 13.67
- id: gripper-6
  position: [52.73, 97.23]
  heading: -1.94
  speed: 1.24
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 1.1
  detection_range: 13.27
parts:
- id: p0
  position: [58.8, 28.47]
  radius: 0.88
  weight: 3.14
  effort: 0.58
  capability: grip
- id: p1
  position: [91.19, 79.18]
  radius: 1.7
  weight: 4.02
  effort: 1.15
  capability: push
- id: p2
  position: [9.96, 72.19]
  radius: 1.42
  weight: 2.75
  effort: 0.94
  capability: grip
- id: p3
  position: [58.16, 94.84]
  radius: 1.13
  weight: 2.05
  effort: 1.68
  capability: push
- id: p4
  position: [78.45, 38.97]
  radius: 1.14
  weight: 3.78
  effort: 0.87
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p0, p4]
