name: test50c-14
description: 'generated: graph tree, 3 robots, 12 parts, 5 obstacles, 0 moving'
goal:
  position: [67.32, 56.42]
  radius: 6.1
obstacles:
- id: c0
  shape: circle
  position: [54.66, 22.08]
  radius: 3.61
- id: b1
  shape: rect
  min: [33.38, 0.13]
  max: [46.26, 6.11]
- id: b2
  shape: rect
  min: [86.24, 42.01]
  max: [90.51, 48.61]
- id: c3
  shape: circle
  position: [12.48, 25.95]
  radius: 2.35
- id: c4
  shape: circle
  position: [65.39, 24.21]
  radius: 4.86
robots:
- id: gripper-0
  position: [35.55, 90.98]
  heading: 0.39
  speed: 1.15
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.8
  operating_cost: 0.85
  detection_range: 13.23
- id: lifter-1
  position: [72.71, 3.54]
  heading: -1.92
  speed: 0.87
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 3.1
  operating_cost: 1.97
  detection_range: 11.51
- id: pusher-2
  position: [32.26, 28.25]
  heading: 0.99
  speed: 1.24
  turn_rate: 0.36
  capabilities: [push]
  capacity: 3.52
  operating_cost: 0.89
  detection_range: 6.33
parts:
- id: p0
  position: [31.69, 95.69]
  radius: 0.52
  weight: 1.25
  effort: 1.53
  capability: grip
- id: p1
  position: [70.96, 11.56]
  radius: 1.37
  weight: 5.69
  effort: 1.15
  capability: push
- id: p2
  position: [30.02, 69.88]
  radius: 1.28
  weight: 2.61
  capability: lift
- id: p3
  position: [82.45, 28.55]
  radius: 1.22
  weight: 0.34
  effort: 1.35
  capability: grip
- id: p4
  position: [84.37, 60.61]
  radius: 1.22
  weight: 3.25
  effort: 1.49
  capability: push
- id: p5
  position: [39.97, 63.32]
  radius: 1.19
  weight: 2.15
  effort: 1.52
  capability: push
- id: p6
  position: [10.54, 15.54]
  radius: 0.86
  weight: 3.07
  effort: 1.19
  capability: push
- id: p7
  position: [46.13, 34.43]
  radius: 0.63
  weight: 5.04
  effort: 1.91
  capability: push
- id: p8
  position: [15.23, 66.47]
  radius: 1.75
  weight: 1.6
  effort: 1.08
  capability: grip
- id: p9
  position: [88.57, 83.76]
  radius: 1.06
  weight: 1.74
  effort: 0.97
  capability: push
- id: p10
  position: [2.63, 91.97]
  radius: 0.96
  weight: 0.58
  effort: 0.77
  capability: lift
- id: p11
  position: [26.1, 17.3]
  radius: 0.98
  weight: 0.97
  effort: 0.79
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p3, p4]
- [p0, p5]
- [p0, p6]
- [p4, p7]
- [p1, p8]
- [p0, p9]
- [p1, p10]
- [p3, p11]
