name: test50d-01
description: 'generated: graph chain, 5 robots, 5 parts, 5 obstacles, 1 moving'
goal:
  position: [49.58, 63.28]
  radius: 6.21
obstacles:
- id: c0
  shape: circle
  position: [11.0, 86.82]
  radius: 3.78
- id: c1
  shape: circle
  position: [74.29, 61.22]
  radius: 4.14
- id: b2
  shape: rect
  min: [50.58, 39.67]
  max: [59.3, 49.75]
- id: b3
  shape: rect
  min: [62.34, 61.67]
  max: [68.12, 70.1]
- id: b4
  shape: rect
  min: [69.64, 61.98]
  max: [79.13, 75.29]
dynamic_obstacles:
- id: d0
  position: [30.14, 65.11]
  radius: 1.68
  speed: 0.34
  heading: -1.37
robots:
- id: gripper-0
  position: [23.39, 80.02]
  heading: 2.02
  speed: 1.3
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 0.87
  detection_range: 7.76
- id: lifter-1
  position: [61.59, 33.95]
  heading: -1.06
  speed: 0.99
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 4.13
  operating_cost: 2.35
  detection_range: 13.43
- id: pusher-2
  position: [51.83, 11.56]
  heading: -0.01
  speed: 0.94
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.22
  operating_cost: 0.83
  detection_range: 10.26
- id: allround-3
  position: [28.01, 66.78]
  heading: -2.34
  speed: 1.04
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.09
  operating_cost: 3.43
  detection_range: 7.04
- id: lifter-4
  position: [5.2, 19.1]
  heading: 1.1
  speed: 0.92
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 5.19
  operating_cost: 1.8
  detection_range: 10.23
parts:
- id: p0
  position: [74.38, 11.15]
  radius: 1.42
  weight: 5.55
  effort: 2.29
  capability: lift
- id: p1
  position: [40.17, 35.1]
  radius: 0.62
  weight: 1.01
  effort: 1.38
  capability: lift
- id: p2
  position: [39.67, 47.81]
  radius: 1.8
  weight: 2.82
  effort: 4.5
  capability: push
- id: p3
  position: [70.6, 29.1]
  radius: 1.09
  weight: 0.56
  effort: 0.68
  capability: lift
- id: p4
  position: [22.9, 69.05]
  radius: 1.19
  weight: 1.76
  effort: 1.6
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
