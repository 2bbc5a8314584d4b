name: small-00
description: 'generated: graph chain, 2 robots, 4 parts, 3 obstacles, 1 moving'
goal:
  position: [35.14, 49.97]
  radius: 6.8
obstacles:
- id: u-base
  shape: rect
  min: [71.19, 28.71]
  max: [88.75, 30.21]
- id: u-left
  shape: rect
  min: [69.69, 11.15]
  max: [71.19, 30.21]
- id: u-right
  shape: rect
  min: [88.75, 11.15]
  max: [90.25, 30.21]
dynamic_obstacles:
- id: d0
  position: [83.17, 58.43]
  radius: 1.05
  speed: 0.39
  heading: -1.15
robots:
- id: pusher-0
  position: [61.82, 37.29]
  heading: 0.07
  speed: 1.13
  turn_rate: 0.44
  capabilities: [push]
  capacity: 2.28
  operating_cost: 1.12
  detection_range: 11.36
- id: gripper-1
  position: [51.2, 80.72]
  heading: 0.31
  speed: 1.59
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.55
  operating_cost: 0.99
  detection_range: 8.83
parts:
- id: p0
  position: [89.24, 69.07]
  radius: 0.69
  weight: 0.77
  effort: 1.7
  capability: push
- id: p1
  position: [34.62, 3.76]
  radius: 1.14
  weight: 0.88
  effort: 6.77
  capability: grip
- id: p2
  position: [17.23, 97.83]
  radius: 0.83
  weight: 1.63
  effort: 0.8
  capability: push
- id: p3
  position: [46.15, 68.26]
  radius: 1.2
  weight: 0.37
  effort: 0.8
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
