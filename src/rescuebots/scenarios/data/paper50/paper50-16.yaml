name: paper50-16
description: 'generated: graph random, 5 robots, 3 parts, 0 obstacles, 1 moving'
goal:
  position: [31.6, 67.59]
  radius: 7.1
dynamic_obstacles:
- id: d0
  position: [50.69, 14.19]
  radius: 1.21
  speed: 0.75
  heading: 0.45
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
  position: [89.33, 42.93]
  radius: 0.51
  weight: 2.76
  effort: 0.77
  capability: grip
- id: p1
  position: [46.25, 44.02]
  radius: 0.92
  weight: 6.93
  effort: 1.37
  capability: push
- id: p2
  position: [54.36, 74.6]
  radius: 0.52
  weight: 3.63
  effort: 1.44
  capability: push
edges:
- [p0, p1]
- [p0, p2]
