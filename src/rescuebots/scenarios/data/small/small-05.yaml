name: small-05
description: 'generated: graph tree, 2 robots, 4 parts, 3 obstacles, 1 moving'
goal:
  position: [33.01, 32.11]
  radius: 6.16
obstacles:
- id: b0
  shape: rect
  min: [10.08, 34.13]
  max: [18.65, 47.79]
- id: b1
  shape: rect
  min: [47.15, 58.89]
  max: [58.76, 64.03]
- id: c2
  shape: circle
  position: [95.26, 95.2]
  radius: 3.97
dynamic_obstacles:
- id: d0
  position: [80.22, 28.91]
  radius: 2.3
  speed: 0.31
  heading: 2.61
  motion: random_walk
robots:
- id: pusher-0
  position: [9.74, 54.5]
  heading: -0.77
  speed: 1.2
  turn_rate: 0.44
  capabilities: [push]
  capacity: 3.21
  operating_cost: 0.9
  detection_range: 10.06
- id: gripper-1
  position: [57.34, 46.25]
  heading: -1.38
  speed: 1.03
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 0.96
  detection_range: 8.52
parts:
- id: p0
  position: [97.93, 12.17]
  radius: 1.05
  weight: 2.92
  effort: 1.86
  capability: push
- id: p1
  position: [88.63, 58.1]
  weight: 1.06
  effort: 0.78
  capability: push
- id: p2
  position: [39.55, 71.81]
  radius: 1.14
  weight: 0.3
  effort: 1.77
  capability: push
- id: p3
  position: [63.37, 43.01]
  radius: 1.62
  weight: 0.4
  effort: 1.2
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
