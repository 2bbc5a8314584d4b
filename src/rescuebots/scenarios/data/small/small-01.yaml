name: small-01
description: 'generated: graph tree, 3 robots, 1 parts, 1 obstacles, 1 moving'
goal:
  position: [38.1, 66.89]
  radius: 7.76
obstacles:
- id: b0
  shape: rect
  min: [90.94, 33.53]
  max: [97.25, 47.4]
dynamic_obstacles:
- id: d0
  position: [19.75, 35.67]
  radius: 1.02
  speed: 0.72
  heading: -0.23
robots:
- id: lifter-0
  position: [81.56, 91.45]
  heading: -2.89
  speed: 0.6
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 3.89
  operating_cost: 2.18
  detection_range: 9.95
- id: gripper-1
  position: [38.05, 16.21]
  heading: 0.29
  speed: 1.33
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.99
  operating_cost: 1.03
  detection_range: 6.11
- id: pusher-2
  position: [11.47, 75.28]
  heading: -2.84
  speed: 0.85
  turn_rate: 0.45
  capabilities: [push]
  capacity: 3.54
  operating_cost: 1.2
  detection_range: 11.55
parts:
- id: p0
  position: [85.15, 66.89]
  radius: 1.09
  weight: 2.07
  effort: 0.99
  capability: push
