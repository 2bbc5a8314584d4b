name: small-04
description: 'generated: graph chain, 3 robots, 4 parts, 1 obstacles, 1 moving'
goal:
  position: [35.92, 40.16]
  radius: 6.65
obstacles:
- id: b0
  shape: rect
  min: [17.07, 74.3]
  max: [30.34, 80.37]
dynamic_obstacles:
- id: d0
  position: [14.87, 14.11]
  radius: 1.5
  speed: 0.46
  heading: 2.77
  motion: random_walk
robots:
- id: gripper-0
  position: [35.16, 80.65]
  heading: 2.79
  speed: 1.19
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 1.2
  detection_range: 8.28
- id: pusher-1
  position: [96.39, 24.55]
  heading: 0.7
  speed: 1.08
  turn_rate: 0.47
  capabilities: [push]
  capacity: 3.8
  operating_cost: 0.83
  detection_range: 6.39
- id: lifter-2
  position: [60.02, 38.89]
  heading: -1.92
  speed: 0.96
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 5.3
  operating_cost: 2.09
  detection_range: 12.44
parts:
- id: p0
  position: [78.25, 5.41]
  radius: 0.79
  weight: 2.94
  effort: 1.75
  capability: push
- id: p1
  position: [51.89, 42.16]
  radius: 0.8
  weight: 1.06
  effort: 1.15
  capability: push
- id: p2
  position: [39.29, 27.9]
  radius: 0.78
  weight: 4.59
  effort: 1.6
  capability: lift
- id: p3
  position: [80.57, 53.88]
  radius: 0.69
  weight: 3.02
  effort: 5.52
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
