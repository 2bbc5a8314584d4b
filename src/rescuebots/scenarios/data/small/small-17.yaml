name: small-17
description: 'generated: graph tree, 3 robots, 4 parts, 1 obstacles, 1 moving'
goal:
  position: [45.57, 36.14]
  radius: 5.98
obstacles:
- id: b0
  shape: rect
  min: [81.8, 78.04]
  max: [92.09, 80.16]
dynamic_obstacles:
- id: d0
  position: [21.89, 8.67]
  radius: 2.4
  speed: 0.2
  heading: -1.56
  motion: random_walk
robots:
- id: lifter-0
  position: [49.9, 90.65]
  heading: 2.83
  speed: 0.82
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 3.46
  operating_cost: 2.08
  detection_range: 8.45
- id: pusher-1
  position: [7.46, 5.76]
  heading: -2.66
  speed: 0.98
  turn_rate: 0.8
  capabilities: [push]
  capacity: 2.83
  operating_cost: 1.0
  detection_range: 11.83
- id: gripper-2
  position: [30.5, 54.23]
  heading: 1.4
  speed: 1.54
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 1.2
  detection_range: 6.24
parts:
- id: p0
  position: [33.64, 83.14]
  radius: 1.26
  weight: 2.56
  effort: 0.97
  capability: lift
- id: p1
  position: [76.0, 10.83]
  radius: 1.62
  weight: 0.41
  effort: 1.6
  capability: push
- id: p2
  position: [60.33, 73.15]
  radius: 1.64
  weight: 0.59
  effort: 6.57
  capability: grip
- id: p3
  position: [89.03, 72.76]
  radius: 1.22
  weight: 1.77
  effort: 7.62
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
