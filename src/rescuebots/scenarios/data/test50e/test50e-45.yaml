name: test50e-45
description: 'generated: graph star, 3 robots, 4 parts, 6 obstacles, 0 moving'
goal:
  position: [55.91, 31.94]
  radius: 5.45
obstacles:
- id: c0
  shape: circle
  position: [69.13, 39.07]
  radius: 3.69
- id: c2
  shape: circle
  position: [10.89, 85.08]
  radius: 2.86
- id: c3
  shape: circle
  position: [4.55, 34.7]
  radius: 2.58
- id: c4
  shape: circle
  position: [41.77, 41.91]
  radius: 2.13
- id: b5
  shape: rect
  min: [32.06, 85.96]
  max: [43.53, 95.07]
- id: c6
  shape: circle
  position: [29.34, 63.96]
  radius: 5.23
robots:
- id: gripper-0
  position: [53.49, 91.87]
  heading: -2.86
  speed: 1.57
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.68
  operating_cost: 1.16
  detection_range: 11.2
- id: pusher-1
  position: [80.33, 36.09]
  heading: -2.59
  speed: 1.1
  turn_rate: 0.71
  capabilities: [push]
  capacity: 2.36
  operating_cost: 1.03
  detection_range: 9.83
- id: lifter-2
  position: [90.07, 73.12]
  heading: 1.44
  speed: 0.97
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 4.03
  operating_cost: 2.31
  detection_range: 9.43
parts:
- id: p0
  position: [32.16, 42.85]
  radius: 1.74
  weight: 0.77
  effort: 1.57
  capability: lift
- id: p1
  position: [7.93, 11.74]
  radius: 1.72
  weight: 0.78
  effort: 0.76
  capability: grip
- id: p2
  position: [16.54, 58.49]
  radius: 1.25
  weight: 1.46
  effort: 3.37
  capability: grip
- id: p3
  position: [6.54, 25.1]
  radius: 0.96
  weight: 3.11
  effort: 0.72
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
