name: smoke-01
description: 'generated: graph tree, 3 robots, 4 parts, 0 obstacles, 0 moving'
goal:
  position: [60.81, 34.48]
  radius: 5.57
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
  position: [34.3, 70.88]
  radius: 1.61
  weight: 3.21
  effort: 0.66
  capability: lift
- id: p1
  position: [10.61, 88.77]
  radius: 1.49
  weight: 0.48
  effort: 0.84
  capability: lift
- id: p2
  position: [53.22, 72.6]
  radius: 1.21
  weight: 0.83
  effort: 1.52
  capability: grip
- id: p3
  position: [7.31, 86.43]
  radius: 0.74
  weight: 6.21
  effort: 1.95
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
