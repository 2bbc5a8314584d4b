name: smoke-03
description: 'generated: graph none, 4 robots, 4 parts, 0 obstacles, 1 moving'
goal:
  position: [69.0, 65.38]
  radius: 5.7
dynamic_obstacles:
- id: d0
  position: [10.13, 47.62]
  radius: 1.77
  speed: 0.59
  heading: 0.53
robots:
- id: lifter-0
  position: [42.81, 89.84]
  heading: 2.85
  speed: 0.73
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 3.96
  operating_cost: 1.73
  detection_range: 13.21
- id: pusher-1
  position: [88.48, 64.65]
  heading: 0.5
  speed: 0.89
  turn_rate: 0.75
  capabilities: [push]
  capacity: 3.99
  operating_cost: 0.95
  detection_range: 7.64
- id: gripper-2
  position: [49.05, 61.52]
  heading: 1.52
  speed: 1.04
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 1.0
  detection_range: 7.32
- id: allround-3
  position: [60.17, 25.08]
  heading: 0.83
  speed: 1.04
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 3.32
  operating_cost: 3.09
  detection_range: 9.45
parts:
- id: p0
  position: [73.05, 2.66]
  radius: 1.3
  weight: 3.14
  effort: 3.21
  capability: grip
- id: p1
  position: [23.87, 69.48]
  radius: 1.62
  weight: 0.71
  effort: 1.72
  capability: grip
- id: p2
  position: [46.76, 79.13]
  radius: 0.91
  weight: 0.52
  effort: 0.89
  capability: push
- id: p3
  position: [47.7, 54.58]
  radius: 0.89
  weight: 4.23
  effort: 1.38
  capability: push
