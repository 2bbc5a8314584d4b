name: test50b-02
description: 'generated: graph tree, 5 robots, 12 parts, 8 obstacles, 0 moving'
goal:
  position: [33.43, 59.75]
  radius: 5.12
obstacles:
- id: b0
  shape: rect
  min: [31.68, 29.37]
  max: [41.82, 34.71]
- id: b1
  shape: rect
  min: [81.0, 15.47]
  max: [83.84, 17.52]
- id: b2
  shape: rect
  min: [16.63, 71.3]
  max: [23.03, 74.87]
- id: b3
  shape: rect
  min: [43.03, 19.76]
  max: [50.95, 23.02]
- id: c4
  shape: circle
  position: [82.9, 83.71]
  radius: 2.19
- id: b5
  shape: rect
  min: [30.86, 25.9]
  max: [34.96, 29.61]
- id: b6
  shape: rect
  min: [85.52, 16.48]
  max: [93.29, 25.4]
- id: c7
  shape: circle
  position: [82.51, 28.54]
  radius: 4.97
robots:
- id: allround-0
  position: [79.7, 12.87]
  heading: -1.9
  speed: 0.9
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 3.14
  operating_cost: 2.5
  detection_range: 7.53
- id: lifter-1
  position: [87.19, 7.5]
  heading: -2.68
  speed: 0.63
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 4.44
  operating_cost: 2.37
  detection_range: 9.26
- id: gripper-2
  position: [11.48, 5.53]
  heading: 3.11
  speed: 1.49
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.7
  operating_cost: 1.07
  detection_range: 13.48
- id: pusher-3
  position: [35.71, 11.5]
  heading: -2.17
  speed: 1.11
  turn_rate: 0.31
  capabilities: [push]
  capacity: 2.18
  operating_cost: 0.87
  detection_range: 9.93
- id: gripper-4
  position: [5.35, 3.07]
  heading: -0.55
  speed: 1.48
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 0.96
  detection_range: 8.09
parts:
- id: p0
  position: [55.14, 8.98]
  radius: 0.64
  weight: 5.84
  effort: 0.89
  capability: push
- id: p1
  position: [37.61, 41.34]
  radius: 1.89
  weight: 5.86
  effort: 0.74
  capability: lift
- id: p2
  position: [23.13, 40.42]
  radius: 1.73
  weight: 5.9
  effort: 1.5
  capability: push
- id: p3
  position: [53.96, 59.39]
  radius: 1.5
  weight: 0.35
  effort: 1.58
  capability: push
- id: p4
  position: [6.08, 83.3]
  radius: 1.83
  weight: 3.03
  effort: 1.09
  capability: grip
- id: p5
  position: [33.06, 44.18]
  radius: 1.49
  weight: 5.55
  effort: 1.47
  capability: lift
- id: p6
  position: [24.32, 12.04]
  radius: 1.57
  weight: 0.76
  effort: 1.61
  capability: push
- id: p7
  position: [24.52, 67.5]
  radius: 0.64
  weight: 2.84
  effort: 0.95
  capability: push
- id: p8
  position: [77.19, 43.16]
  radius: 0.82
  weight: 2.22
  effort: 0.9
  capability: grip
- id: p9
  position: [96.22, 23.68]
  radius: 0.68
  weight: 0.44
  effort: 1.36
  capability: grip
- id: p10
  position: [5.87, 87.68]
  radius: 1.41
  weight: 1.08
  effort: 0.59
  capability: push
- id: p11
  position: [18.51, 10.63]
  radius: 0.83
  weight: 1.95
  effort: 4.34
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p2, p4]
- [p0, p5]
- [p1, p6]
- [p0, p7]
- [p2, p8]
- [p7, p9]
- [p2, p10]
- [p0, p11]
