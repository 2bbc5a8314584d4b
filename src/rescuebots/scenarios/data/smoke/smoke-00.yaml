name: smoke-00
description: 'generated: graph chain, 3 robots, 4 parts, 3 obstacles, 1 moving'
goal:
  position: [55.0, 65.89]
  radius: 7.33
obstacles:
- id: b0
  shape: rect
  min: [78.06, 41.25]
  max: [80.12, 53.1]
- id: c1
  shape: circle
  position: [27.01, 44.85]
  radius: 3.11
- id: b2
  shape: rect
  min: [72.42, 53.54]
  max: [81.06, 67.49]
dynamic_obstacles:
- id: d0
  position: [65.15, 15.6]
  radius: 2.31
  speed: 0.71
  heading: 2.8
  motion: random_walk
robots:
- id: pusher-0
  position: [22.38, 17.04]
  heading: 0.71
  speed: 0.82
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.03
  operating_cost: 0.99
  detection_range: 13.34
- id: gripper-1
  position: [62.53, 51.37]
  heading: -0.02
  speed: 1.15
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 1.08
  detection_range: 7.6
- id: lifter-2
  position: [37.35, 1.86]
  heading: 2.07
  speed: 0.66
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.64
  operating_cost: 2.01
  detection_range: 12.78
parts:
- id: p0
  position: [44.3, 25.13]
  radius: 1.26
  weight: 0.96
  effort: 0.64
  capability: grip
- id: p1
  position: [40.64, 11.27]
  radius: 0.98
  weight: 0.62
  effort: 5.91
  capability: grip
- id: p2
  position: [94.0, 23.19]
  radius: 1.97
  weight: 1.1
  effort: 1.72
  capability: lift
- id: p3
  position: [66.58, 30.73]
  radius: 0.73
  weight: 0.84
  effort: 1.46
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
