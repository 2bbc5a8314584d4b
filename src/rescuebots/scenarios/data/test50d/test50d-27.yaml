name: test50d-27
description: 'generated: graph star, 3 robots, 12 parts, 10 obstacles, 0 moving'
goal:
  position: [48.91, 31.47]
  radius: 7.25
obstacles:
- id: c0
  shape: circle
  position: [16.8, 7.09]
  radius: 2.94
- id: c1
  shape: circle
  position: [60.07, 64.01]
  radius: 4.39
- id: b2
  shape: rect
  min: [40.45, 75.45]
  max: [45.31, 81.61]
- id: b3
  shape: rect
  min: [7.89, 86.98]
  max: [12.88, 93.36]
- id: b4
  shape: rect
  min: [86.04, 60.06]
  max: [91.33, 63.16]
- id: c5
  shape: circle
  position: [29.47, 46.6]
  radius: 3.18
- id: b6
  shape: rect
  min: [81.2, 68.27]
  max: [85.33, 75.7]
- id: c7
  shape: circle
  position: [20.89, 60.77]
  radius: 3.14
- id: b8
  shape: rect
  min: [68.71, 24.65]
  max: [78.98, 29.08]
- id: c9
  shape: circle
  position: [70.58, 71.65]
  radius: 3.86
robots:
- id: pusher-0
  position: [40.29, 37.18]
  heading: 2.17
  speed: 1.26
  turn_rate: 0.77
  capabilities: [push]
  capacity: 3.23
  operating_cost: 1.06
  detection_range: 13.06
- id: lifter-1
  position: [12.88, 1.9]
  heading: -1.34
  speed: 0.76
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 4.73
  operating_cost: 2.25
  detection_range: 9.45
- id: gripper-2
  position: [60.38, 23.61]
  heading: 0.23
  speed: 1.07
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.83
  operating_cost: 1.05
  detection_range: 11.07
parts:
- id: p0
  position: [53.6, 74.81]
  radius: 1.93
  weight: 1.39
  effort: 1.62
  capability: push
- id: p1
  position: [95.23, 60.67]
  radius: 0.51
  weight: 4.92
  effort: 1.9
  capability: push
- id: p2
  position: [90.84, 86.05]
  radius: 1.62
  weight: 0.92
  effort: 0.75
  capability: grip
- id: p3
  position: [7.28, 44.39]
  radius: 1.25
  weight: 1.38
  effort: 5.24
  capability: grip
- id: p4
  position: [20.85, 12.88]
  radius: 1.1
  weight: 0.39
  effort: 1.51
  capability: lift
- id: p5
  position: [63.19, 12.51]
  radius: 0.89
  weight: 3.88
  effort: 1.34
  capability: lift
- id: p6
  position: [60.37, 91.92]
  radius: 0.58
  weight: 2.36
  effort: 1.93
  capability: lift
- id: p7
  position: [33.92, 25.04]
  radius: 0.77
  weight: 0.33
  effort: 0.96
  capability: grip
- id: p8
  position: [57.31, 53.01]
  radius: 1.26
  weight: 1.72
  effort: 1.5
  capability: grip
- id: p9
  position: [32.68, 19.01]
  radius: 1.91
  weight: 1.18
  effort: 1.86
  capability: grip
- id: p10
  position: [64.82, 90.07]
  radius: 1.68
  weight: 1.38
  effort: 1.49
  capability: grip
- id: p11
  position: [71.35, 3.21]
  radius: 1.73
  weight: 4.3
  effort: 1.88
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
- [p0, p11]
