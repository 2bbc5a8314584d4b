name: test50e-16
description: 'generated: graph random, 5 robots, 9 parts, 3 obstacles, 0 moving'
goal:
  position: [31.04, 31.24]
  radius: 6.28
obstacles:
- id: b0
  shape: rect
  min: [42.28, 7.25]
  max: [54.56, 15.06]
- id: b2
  shape: rect
  min: [13.27, 34.3]
  max: [17.71, 38.93]
- id: b3
  shape: rect
  min: [25.09, 10.97]
  max: [29.11, 13.52]
robots:
- id: gripper-0
  position: [56.63, 41.66]
  heading: 3.1
  speed: 1.26
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.81
  operating_cost: 1.16
  detection_range: 12.41
- id: pusher-1
  position: [45.39, 63.42]
  heading: -1.68
  speed: 0.85
  turn_rate: 0.74
  capabilities: [push]
  capacity: 2.7
  operating_cost: 1.03
  detection_range: 9.91
- id: lifter-2
  position: [46.5, 35.37]
  heading: 0.97
  speed: 0.65
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 5.03
  operating_cost: 2.32
  detection_range: 7.56
- id: gripper-3
  position: [71.34, 20.9]
  heading: -2.88
  speed: 1.54
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.69
  operating_cost: 0.89
  detection_range: 13.91
- id: allround-4
  position: [12.64, 30.43]
  heading: -0.78
  speed: 1.13
  turn_rate: 0.6
  capabilities: [push, grip, lift]
  capacity: 3.46
  operating_cost: 2.85
  detection_range: 8.74
parts:
- id: p0
  position: [31.2, 4.97]
  radius: 1.05
  weight: 4.73
  effort: 0.64
  capability: grip
- id: p1
  position: [43.31, 25.91]
  radius: 1.82
  weight: 2.92
  effort: 0.7
  capability: lift
- id: p2
  position: [75.0, 17.29]
  radius: 0.94
  weight: 3.97
  effort: 1.85
  capability: grip
- id: p3
  position: [87.85, 33.14]
  radius: 1.98
  weight: 1.72
  effort: 1.31
  capability: push
- id: p4
  position: [19.75, 49.2]
  radius: 0.76
  weight: 2.97
  effort: 1.21
  capability: push
- id: p5
  position: [65.72, 10.26]
  radius: 1.35
  weight: 2.02
  effort: 1.07
  capability: grip
- id: p6
  position: [85.45, 89.84]
  radius: 1.09
  weight: 2.51
  effort: 0.84
  capability: grip
- id: p7
  position: [36.73, 71.58]
  radius: 1.7
  weight: 5.95
  effort: 1.82
  capability: lift
- id: p8
  position: [94.14, 30.17]
  radius: 1.37
  weight: 8.17
  effort: 1.89
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p4, p5]
- [p1, p6]
- [p4, p7]
- [p6, p8]
- [p6, p4]
- [p8, p0]
