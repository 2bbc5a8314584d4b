name: small-14
description: 'generated: graph star, 2 robots, 2 parts, 3 obstacles, 1 moving'
goal:
  position: [45.19, 38.45]
  radius: 7.75
obstacles:
- id: b0
  shape: rect
  min: [43.69, 91.17]
  max: [52.37, 94.41]
- id: b1
  shape: rect
  min: [18.46, 40.25]
  max: [23.68, 42.62]
- id: b2
  shape: rect
  min: [86.47, 55.41]
  max: [88.6, 67.66]
dynamic_obstacles:
- id: d0
  position: [63.51, 48.85]
  radius: 1.88
  speed: 0.63
  heading: -2.22
  motion: random_walk
robots:
- id: gripper-0
  position: [36.6, 51.73]
  heading: -0.85
  speed: 1.43
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 0.87
  detection_range: 6.59
- id: pusher-1
  position: [4.15, 58.87]
  heading: 2.38
  speed: 1.26
  turn_rate: 0.59
  capabilities: [push]
  capacity: 2.46
  operating_cost: 0.97
  detection_range: 10.76
parts:
- id: p0
  position: [79.12, 21.44]
  radius: 1.61
  weight: 2.33
  effort: 1.15
  capability: push
- id: p1
  position: [20.4, 92.24]
  radius: 1.48
  weight: 2.3
  effort: 1.67
  capability: push
edges:
- [p0, p1]
