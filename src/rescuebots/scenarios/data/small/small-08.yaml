name: small-08
description: 'generated: graph chain, 3 robots, 2 parts, 3 obstacles, 1 moving'
goal:
  position: [58.99, 42.03]
  radius: 7.38
obstacles:
- id: u-base
  shape: rect
  min: [43.89, 62.06]
  max: [61.61, 63.56]
- id: u-left
  shape: rect
  min: [42.39, 63.56]
  max: [43.89, 82.78]
- id: u-right
  shape: rect
  min: [61.61, 63.56]
  max: [63.11, 82.78]
dynamic_obstacles:
- id: d0
  position: [86.39, 21.08]
  radius: 1.84
  speed: 0.8
  heading: -1.47
  motion: random_walk
robots:
- id: pusher-0
  position: [95.59, 21.88]
  heading: 2.65
  speed: 1.15
  turn_rate: 0.37
  capabilities: [push]
  capacity: 2.15
  operating_cost: 1.2
  detection_range: 12.98
- id: gripper-1
  position: [55.83, 24.07]
  heading: -2.67
  speed: 1.15
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.08
  operating_cost: 1.08
  detection_range: 7.78
- id: lifter-2
  position: [46.8, 21.13]
  heading: 1.45
  speed: 0.83
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 5.06
  operating_cost: 2.1
  detection_range: 11.47
parts:
- id: p0
  position: [95.61, 51.43]
  radius: 1.48
  weight: 3.63
  effort: 0.75
  capability: lift
- id: p1
  position: [43.93, 29.11]
  radius: 1.97
  weight: 0.78
  effort: 0.52
  capability: grip
edges:
- [p0, p1]
