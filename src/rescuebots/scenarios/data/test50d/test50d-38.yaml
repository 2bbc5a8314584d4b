name: test50d-38
description: 'generated: graph tree, 4 robots, 5 parts, 1 obstacles, 0 moving'
goal:
  position: [45.5, 46.0]
  radius: 6.41
obstacles:
- id: c0
  shape: circle
  position: [10.19, 33.78]
  radius: 3.37
robots:
- id: allround-0
  position: [88.26, 2.48]
  heading: 1.85
  speed: 1.09
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 2.73
  operating_cost: 2.42
  detection_range: 13.74
- id: lifter-1
  position: [3.67, 23.71]
  heading: -1.04
  speed: 0.61
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 3.33
  operating_cost: 2.06
  detection_range: 7.15
- id: pusher-2
  position: [89.3, 40.32]
  heading: 0.8
  speed: 0.82
  turn_rate: 0.49
  capabilities: [push]
  capacity: 2.51
  operating_cost: 1.02
  detection_range: 10.93
- id: gripper-3
  position: [49.87, 41.24]
  heading: -1.8
  speed: 1.37
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.95
  detection_range: 11.23
parts:
- id: p0
  position: [59.87, 27.79]
  radius: 0.85
  weight: 2.01
  effort: 0.77
  capability: grip
- id: p1
  position: [97.56, 53.48]
  radius: 1.37
  weight: 3.26
  effort: 0.83
  capability: push
- id: p2
  position: [51.63, 58.98]
  radius: 1.26
  weight: 3.43
  effort: 1.98
  capability: push
- id: p3
  position: [90.27, 42.77]
  radius: 1.05
  weight: 1.76
  effort: 4.56
  capability: lift
- id: p4
  position: [69.88, 56.41]
  radius: 0.83
  weight: 0.67
  effort: 14.16
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
