name: test50d-08
description: 'generated: graph tree, 3 robots, 11 parts, 6 obstacles, 2 moving'
goal:
  position: [42.81, 48.0]
  radius: 7.42
obstacles:
- id: b0
  shape: rect
  min: [54.75, 68.07]
  max: [67.39, 80.56]
- id: c1
  shape: circle
  position: [28.07, 31.58]
  radius: 2.74
- id: c2
  shape: circle
  position: [86.47, 84.68]
  radius: 2.38
- id: c3
  shape: circle
  position: [64.36, 50.11]
  radius: 3.0
- id: c4
  shape: circle
  position: [8.22, 8.9]
  radius: 2.4
- id: c5
  shape: circle
  position: [11.41, 64.83]
  radius: 4.87
dynamic_obstacles:
- id: d0
  position: [30.3, 20.35]
  radius: 1.82
  speed: 0.72
  heading: -0.87
- id: d1
  position: [85.31, 25.41]
  radius: 1.75
  speed: 0.61
  heading: -1.72
  motion: random_walk
robots:
- id: lifter-0
  position: [69.13, 54.16]
  heading: 1.89
  speed: 0.8
  capabilities: [lift, push]
  capacity: 5.61
  operating_cost: 2.35
  detection_range: 6.29
- id: pusher-1
  position: [82.53, 48.86]
  heading: 0.45
  speed: 0.96
  turn_rate: 0.35
  capabilities: [push]
  capacity: 2.53
  operating_cost: 1.1
  detection_range: 12.82
- id: gripper-2
  position: [52.66, 9.82]
  heading: 2.39
  speed: 1.5
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.85
  operating_cost: 1.13
  detection_range: 6.75
parts:
- id: p0
  position: [22.66, 42.44]
  radius: 1.33
  weight: 1.01
  effort: 0.95
  capability: push
- id: p1
  position: [86.32, 94.51]
  radius: 1.73
  weight: 3.91
  effort: 1.66
  capability: push
- id: p2
  position: [84.34, 56.94]
  radius: 1.72
  weight: 0.58
  effort: 1.99
  capability: grip
- id: p3
  position: [17.38, 52.99]
  radius: 1.77
  weight: 1.1
  effort: 0.54
  capability: grip
- id: p4
  position: [63.72, 16.09]
  radius: 0.95
  weight: 0.55
  effort: 0.73
  capability: grip
- id: p5
  position: [85.3, 52.99]
  radius: 1.2
  weight: 2.42
  effort: 0.56
  capability: push
- id: p6
  position: [96.25, 80.21]
  radius: 1.78
  weight: 0.61
  effort: 7.68
  capability: grip
- id: p7
  position: [38.63, 31.38]
  radius: 1.02
  weight: 1.48
  effort: 0.97
  capability: grip
- id: p8
  position: [58.97, 93.27]
  radius: 0.7
  weight: 3.03
  effort: 1.39
  capability: lift
- id: p9
  position: [79.64, 36.47]
  radius: 1.42
  weight: 1.22
  effort: 1.18
  capability: grip
- id: p10
  position: [96.8, 63.59]
  radius: 0.83
  weight: 5.45
  effort: 1.94
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p0, p4]
- [p4, p5]
- [p4, p6]
- [p3, p7]
- [p5, p8]
- [p1, p9]
- [p1, p10]
