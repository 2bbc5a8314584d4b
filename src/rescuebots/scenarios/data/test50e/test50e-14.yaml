name: test50e-14
description: 'generated: graph tree, 3 robots, 7 parts, 0 obstacles, 1 moving'
goal:
  position: [64.42, 45.32]
  radius: 5.75
dynamic_obstacles:
- id: d0
  position: [14.5, 23.87]
  radius: 1.8
  speed: 0.65
  heading: -2.34
  motion: random_walk
robots:
- id: gripper-0
  position: [25.79, 98.12]
  heading: 1.53
  speed: 1.17
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.54
  operating_cost: 0.83
  detection_range: 10.65
- id: pusher-1
  position: [78.93, 4.93]
  heading: 0.52
  speed: 0.93
  turn_rate: 0.71
  capabilities: [push]
  capacity: 3.26
  operating_cost: 0.92
  detection_range: 13.44
- id: lifter-2
  position: [96.15, 53.14]
  heading: 0.03
  speed: 0.66
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 4.91
  operating_cost: 2.12
  detection_range: 10.34
parts:
- id: p0
  position: [35.97, 76.03]
  radius: 0.69
  weight: 1.29
  effort: 1.07
  capability: grip
- id: p1
  position: [84.62, 93.9]
  radius: 0.81
  weight: 4.68
  effort: 1.35
  capability: push
- id: p2
  position: [53.37, 20.9]
  radius: 1.28
  weight: 0.4
  effort: 12.06
  capability: grip
- id: p3
  position: [36.32, 95.76]
  radius: 1.85
  weight: 1.76
  effort: 1.1
  capability: push
- id: p4
  position: [18.79, 25.88]
  radius: 1.02
  weight: 2.69
  effort: 0.71
  capability: lift
- id: p5
  position: [24.62, 15.17]
  radius: 1.69
  weight: 1.79
  effort: 10.15
  capability: lift
- id: p6
  position: [28.44, 22.15]
  radius: 0.83
  weight: 0.32
  effort: 1.17
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p2, p4]
- [p0, p5]
- [p1, p6]
