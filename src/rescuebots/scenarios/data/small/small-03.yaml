name: small-03
description: 'generated: graph none, 3 robots, 1 parts, 3 obstacles, 1 moving'
goal:
  position: [68.58, 63.96]
  radius: 5.0
obstacles:
- id: u-base
  shape: rect
  min: [23.33, 51.85]
  max: [40.49, 53.35]
- id: u-left
  shape: rect
  min: [21.83, 34.69]
  max: [23.33, 53.35]
- id: u-right
  shape: rect
  min: [40.49, 34.69]
  max: [41.99, 53.35]
dynamic_obstacles:
- id: d0
  position: [87.86, 88.19]
  radius: 1.34
  speed: 0.2
  heading: 1.7
  motion: random_walk
robots:
- id: gripper-0
  position: [9.21, 60.55]
  heading: 1.28
  speed: 1.3
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.01
  operating_cost: 0.85
  detection_range: 7.04
- id: lifter-1
  position: [39.56, 77.84]
  heading: -2.12
  speed: 0.71
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.03
  operating_cost: 1.99
  detection_range: 6.75
- id: pusher-2
  position: [81.29, 82.06]
  heading: 2.88
  speed: 0.95
  turn_rate: 0.78
  capabilities: [push]
  capacity: 2.91
  operating_cost: 0.98
  detection_range: 11.38
parts:
- id: p0
  position: [77.43, 82.05]
  radius: 1.9
  weight: 0.95
  effort: 0.54
  capability: grip
