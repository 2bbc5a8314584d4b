name: smoke-01
description: 'generated: graph tree, 3 robots, 4 parts, 0 obstacles, 1 moving'
goal:
  position: [60.81, 34.48]
  radius: 5.57
dynamic_obstacles:
- id: d0
  position: [85.63, 26.79]
  radius: 1.8
  speed: 0.71
  heading: 2.83
  motion: random_walk
robots:
- id: gripper-0
  position: [97.8, 31.22]
  heading: -1.09
  speed: 1.31
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.11
  detection_range: 13.26
- id: pusher-1
  position: [83.55, 34.71]
  heading: -0.86
  speed: 1.06
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.35
  operating_cost: 0.98
  detection_range: 10.12
- id: lifter-2
  position: [8.87, 38.91]
  heading: -2.33
  speed: 0.61
  turn_rate: 0.48
  capabilities: [lift, push]
  capacity: 3.28
  operating_cost: 1.76
  detection_range: 6.42
parts:
- id: p0
  position: [85.05, 56.62]
  radius: 1.42
  weight: 3.21
  effort: 0.66
  capability: lift
- id: p1
  position: [19.67, 75.72]
  radius: 0.84
  weight: 0.63
  effort: 0.59
  capability: grip
- id: p2
  position: [17.62, 34.29]
  radius: 1.57
  weight: 1.99
  effort: 1.49
  capability: lift
- id: p3
  position: [71.31, 9.89]
  radius: 0.62
  weight: 1.74
  effort: 1.09
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
