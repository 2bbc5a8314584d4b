name: paper50-16
description: 'generated: graph random, 5 robots, 3 parts, 0 obstacles, 3 moving'
goal:
  position: [31.6, 67.59]
  radius: 7.1
dynamic_obstacles:
- id: d0
  position: [90.7, 22.25]
  radius: 1.86
  speed: 0.77
  heading: 0.86
- id: d1
  position: [48.99, 44.04]
  radius: 1.89
  heading: 2.87
  motion: random_walk
- id: d2
  position: [4.64, 38.21]
  radius: 1.42
  speed: 0.66
  heading: 0.12
  motion: random_walk
robots:
- id: allround-0
  position: [86.11, 89.2]
  heading: -2.91
  speed: 1.16
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 3.26
  operating_cost: 3.11
  detection_range: 6.96
- id: gripper-1
  position: [47.88, 21.61]
  heading: 2.86
  speed: 1.21
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 0.86
  detection_range: 6.65
- id: lifter-2
  position: [95.65, 56.15]
  heading: -0.6
  speed: 0.94
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 5.13
  operating_cost: 2.16
  detection_range: 7.19
- id: pusher-3
  position: [3.96, 24.79]
  heading: -2.97
  speed: 0.85
  turn_rate: 0.33
  capabilities: [push]
  capacity: 3.75
  operating_cost: 1.09
  detection_range: 7.19
- id: allround-4
  position: [54.11, 68.9]
  heading: -2.37
  speed: 1.18
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.39
  operating_cost: 3.32
  detection_range: 13.52
parts:
- id: p0
  position: [54.29, 74.26]
  radius: 1.2
  weight: 2.76
  effort: 2.28
  capability: grip
- id: p1
  position: [34.1, 27.39]
  radius: 1.53
  weight: 1.64
  effort: 0.54
  capability: push
- id: p2
  position: [15.82, 50.69]
  radius: 1.16
  weight: 5.43
  effort: 1.14
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
