name: test50e-13
description: 'generated: graph chain, 6 robots, 8 parts, 0 obstacles, 1 moving'
goal:
  position: [48.33, 43.96]
  radius: 5.46
dynamic_obstacles:
- id: d0
  position: [11.08, 55.12]
  radius: 1.68
  speed: 0.34
  heading: -1.94
robots:
- id: lifter-0
  position: [51.75, 89.36]
  heading: 3.06
  speed: 0.99
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 4.9
  operating_cost: 1.76
  detection_range: 11.19
- id: allround-1
  position: [51.21, 59.95]
  heading: 0.22
  speed: 1.16
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.06
  operating_cost: 3.5
  detection_range: 7.31
- id: pusher-2
  position: [56.1, 95.23]
  heading: -3.07
  speed: 1.14
  turn_rate: 0.39
  capabilities: [push]
  capacity: 3.55
  operating_cost: 1.12
  detection_range: 12.79
- id: allround-3
  position: [5.6, 25.5]
  heading: -3.01
  speed: 0.94
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.14
  operating_cost: 3.28
  detection_range: 11.32
- id: gripper-4
  position: [32.14, 16.45]
  heading: 0.45
  speed: 1.35
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.09
  detection_range: 9.73
- id: pusher-5
  position: [15.2, 58.94]
  heading: 2.71
  speed: 0.92
  turn_rate: 0.31
  capabilities: [push]
  capacity: 2.74
  operating_cost: 0.94
  detection_range: 6.55
parts:
- id: p0
  position: [62.28, 76.33]
  radius: 1.53
  weight: 7.11
  effort: 1.32
  capability: push
- id: p1
  position: [24.99, 15.38]
  radius: 0.77
  weight: 2.65
  effort: 3.06
  capability: push
- id: p2
  position: [23.37, 82.81]
  radius: 0.55
  weight: 5.61
  effort: 1.69
  capability: lift
- id: p3
  position: [23.93, 47.86]
  radius: 1.72
  weight: 4.85
  effort: 0.73
  capability: push
- id: p4
  position: [30.18, 52.17]
  radius: 0.68
  weight: 4.27
  effort: 2.42
  capability: push
- id: p5
  position: [77.35, 25.89]
  radius: 1.26
  weight: 1.5
  effort: 0.82
  capability: grip
- id: p6
  position: [31.06, 23.95]
  radius: 1.74
  weight: 1.4
  effort: 1.68
  capability: grip
- id: p7
  position: [52.62, 27.41]
  radius: 1.91
  weight: 4.95
  effort: 1.07
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
