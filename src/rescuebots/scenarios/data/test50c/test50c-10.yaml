name: test50c-10
description: 'generated: graph random, 8 robots, 10 parts, 7 obstacles, 0 moving'
goal:
  position: [41.84, 59.21]
  radius: 5.97
obstacles:
- id: b0
  shape: rect
  min: [73.66, 38.27]
  max: [79.11, 51.28]
- id: c1
  shape: circle
  position: [91.39, 17.07]
  radius: 4.12
- id: c2
  shape: circle
  position: [32.91, 71.67]
  radius: 2.44
- id: b3
  shape: rect
  min: [49.38, 92.64]
  max: [55.97, 97.09]
- id: c4
  shape: circle
  position: [57.16, 84.85]
  radius: 5.73
- id: b5
  shape: rect
  min: [7.34, 49.11]
  max: [10.18, 62.51]
- id: c6
  shape: circle
  position: [25.78, 13.24]
  radius: 2.92
robots:
- id: lifter-0
  position: [27.84, 28.4]
  heading: 0.38
  speed: 0.71
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 4.66
  operating_cost: 2.1
  detection_range: 9.74
- id: lifter-1
  position: [65.81, 32.54]
  heading: -0.64
  speed: 0.77
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 2.09
  detection_range: 13.58
- id: gripper-2
  position: [87.83, 47.9]
  heading: 1.5
  speed: 1.36
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 1.11
  detection_range: 13.28
- id: pusher-3
  position: [47.19, 65.09]
  heading: -2.63
  speed: 0.93
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.34
  operating_cost: 0.9
  detection_range: 9.91
- id: gripper-4
  position: [33.7, 47.38]
  heading: 0.31
  speed: 1.59
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.69
  operating_cost: 0.88
  detection_range: 13.52
- id: allround-5
  position: [36.75, 87.87]
  heading: 2.6
  speed: 0.86
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.31
  operating_cost: 3.17
  detection_range: 13.4
- id: gripper-6
  position: [80.24, 72.62]
  heading: -1.64
  speed: 1.44
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 1.16
  detection_range: 13.92
- id: pusher-7
  position: [85.38, 80.17]
  heading: 0.93
  speed: 0.88
  turn_rate: 0.48
  capabilities: [push]
  capacity: 3.06
  operating_cost: 1.05
  detection_range: 13.03
parts:
- id: p0
  position: [95.78, 80.8]
  radius: 1.66
  weight: 3.18
  effort: 0.62
  capability: grip
- id: p1
  position: [76.53, 66.85]
  radius: 1.01
  weight: 1.97
  effort: 1.62
  capability: grip
- id: p2
  position: [61.11, 14.24]
  radius: 1.44
  weight: 4.15
  effort: 1.48
  capability: lift
- id: p3
  position: [20.0, 88.87]
  radius: 1.71
  weight: 1.36
  effort: 4.37
  capability: grip
- id: p4
  position: [5.23, 24.91]
  radius: 1.98
  weight: 5.63
  effort: 1.65
  capability: push
- id: p5
  position: [15.41, 21.33]
  radius: 1.87
  weight: 0.48
  effort: 9.12
  capability: grip
- id: p6
  position: [53.79, 44.0]
  radius: 1.61
  weight: 1.88
  capability: grip
- id: p7
  position: [8.77, 68.8]
  radius: 1.5
  weight: 0.49
  effort: 1.12
  capability: grip
- id: p8
  position: [57.74, 45.52]
  radius: 0.56
  weight: 2.37
  effort: 1.2
  capability: lift
- id: p9
  position: [24.66, 36.03]
  radius: 0.63
  weight: 3.97
  effort: 1.07
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p3, p4]
- [p3, p5]
- [p3, p6]
- [p1, p7]
- [p0, p8]
- [p6, p9]
- [p5, p7]
- [p1, p4]
- [p8, p3]
- [p4, p0]
