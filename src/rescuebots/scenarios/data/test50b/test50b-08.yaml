name: test50b-08
description: 'generated: graph tree, 4 robots, 11 parts, 11 obstacles, 1 moving'
goal:
  position: [61.31, 61.89]
  radius: 5.56
obstacles:
- id: c0
  shape: circle
  position: [42.7, 65.61]
  radius: 5.42
- id: c1
  shape: circle
  position: [84.42, 34.97]
  radius: 2.5
- id: c2
  shape: circle
  position: [37.91, 8.77]
  radius: 3.74
- id: c3
  shape: circle
  position: [83.88, 64.14]
  radius: 3.24
- id: c4
  shape: circle
  position: [45.61, 58.38]
  radius: 3.79
- id: b5
  shape: rect
  min: [9.44, 4.48]
  max: [17.53, 14.06]
- id: b6
  shape: rect
  min: [82.28, 11.96]
  max: [94.46, 18.7]
- id: b7
  shape: rect
  min: [88.91, 5.31]
  max: [93.65, 8.74]
- id: b8
  shape: rect
  min: [37.41, 67.39]
  max: [44.68, 80.31]
- id: c9
  shape: circle
  position: [7.48, 66.16]
  radius: 2.91
- id: c10
  shape: circle
  position: [43.62, 74.03]
  radius: 4.97
dynamic_obstacles:
- id: d0
  position: [28.66, 24.94]
  radius: 1.85
  speed: 0.33
  heading: -2.18
  motion: random_walk
robots:
- id: pusher-0
  position: [65.07, 20.01]
  heading: -1.34
  speed: 1.28
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.65
  operating_cost: 0.98
  detection_range: 9.74
- id: gripper-1
  position: [37.85, 28.46]
  heading: -0.72
  speed: 1.15
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.22
  operating_cost: 1.15
  detection_range: 11.52
- id: allround-2
  position: [61.36, 42.5]
  heading: 2.99
  speed: 0.84
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.02
  operating_cost: 3.22
  detection_range: 10.23
- id: lifter-3
  position: [68.2, 92.52]
  heading: -1.1
  speed: 0.85
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 4.33
  operating_cost: 1.93
  detection_range: 9.59
parts:
- id: p0
  position: [22.15, 61.64]
  radius: 0.68
  weight: 6.43
  effort: 0.53
  capability: lift
- id: p1
  position: [16.15, 18.96]
  radius: 1.48
  weight: 3.17
  capability: grip
- id: p2
  position: [28.85, 13.38]
  radius: 1.02
  weight: 3.19
  effort: 1.93
  capability: grip
- id: p3
  position: [21.08, 88.24]
  radius: 1.08
  weight: 5.57
  effort: 1.05
  capability: push
- id: p4
  position: [15.03, 35.3]
  radius: 0.76
  weight: 1.36
  effort: 1.06
  capability: grip
- id: p5
  position: [94.37, 23.67]
  radius: 1.53
  weight: 1.65
  effort: 1.32
  capability: push
- id: p6
  position: [43.17, 41.63]
  radius: 0.85
  weight: 1.21
  effort: 1.45
  capability: grip
- id: p7
  position: [20.46, 82.36]
  radius: 1.98
  weight: 3.46
  effort: 1.58
  capability: grip
- id: p8
  position: [55.9, 16.69]
  radius: 0.57
  weight: 0.47
  effort: 1.77
  capability: lift
- id: p9
  position: [20.16, 71.26]
  radius: 1.8
  weight: 5.13
  effort: 1.98
  capability: lift
- id: p10
  position: [17.52, 47.5]
  radius: 1.07
  weight: 0.6
  effort: 1.81
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p0, p4]
- [p4, p5]
- [p5, p6]
- [p4, p7]
- [p0, p8]
- [p8, p9]
- [p6, p10]
