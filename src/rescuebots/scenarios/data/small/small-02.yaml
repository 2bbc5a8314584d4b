name: small-02
description: 'generated: graph star, 2 robots, 2 parts, 1 obstacles, 1 moving'
goal:
  position: [65.89, 45.85]
  radius: 6.78
obstacles:
- id: c0
  shape: circle
  position: [81.46, 9.29]
  radius: 3.67
dynamic_obstacles:
- id: d0
  position: [25.98, 37.53]
  radius: 2.17
  speed: 0.58
  heading: -0.9
  motion: random_walk
robots:
- id: pusher-0
  position: [81.35, 49.21]
  heading: -0.98
  speed: 0.85
  turn_rate: 0.45
  capabilities: [push]
  capacity: 2.35
  operating_cost: 0.89
  detection_range: 11.18
- id: gripper-1
  position: [21.37, 12.75]
  heading: -1.3
  speed: 1.17
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 0.95
  detection_range: 13.62
parts:
- id: p0
  position: [53.26, 22.01]
  radius: 0.62
  weight: 1.45
  effort: 1.01
  capability: grip
- id: p1
  position: [37.0, 89.57]
  radius: 0.68
  weight: 1.63
  effort: 3.53
  capability: grip
edges:
- [p0, p1]
