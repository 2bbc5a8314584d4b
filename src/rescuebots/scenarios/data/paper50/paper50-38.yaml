name: paper50-38
description: 'generated: graph tree, 5 robots, 11 parts, 3 obstacles, 2 moving'
goal:
  position: [67.59, 53.62]
  radius: 5.63
obstacles:
- id: b0
  shape: rect
  min: [18.82, 80.05]
  max: [21.45, 85.17]
- id: c1
  shape: circle
  position: [23.18, 70.19]
  radius: 5.48
- id: c2
  shape: circle
  position: [77.56, 33.2]
  radius: 4.36
dynamic_obstacles:
- id: d0
  position: [93.75, 50.61]
  radius: 2.26
  speed: 0.76
  heading: -1.08
  motion: random_walk
- id: d1
  position: [34.73, 58.37]
  radius: 1.89
  heading: 2.21
robots:
- id: pusher-0
  position: [49.62, 11.44]
  heading: 1.79
  speed: 0.85
  turn_rate: 0.48
  capabilities: [push]
  capacity: 3.57
  operating_cost: 1.16
  detection_range: 10.23
- id: allround-1
  position: [8.09, 33.61]
  heading: 1.16
  speed: 0.92
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.66
  operating_cost: 2.65
  detection_range: 7.31
- id: pusher-2
  position: [72.8, 69.93]
  heading: -2.3
  speed: 0.8
  turn_rate: 0.8
  capabilities: [push]
  capacity: 3.79
  operating_cost: 1.19
  detection_range: 13.97
- id: gripper-3
  position: [80.01, 23.97]
  heading: -2.81
  speed: 1.13
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.1
  detection_range: 12.9
- id: lifter-4
  position: [7.41, 35.42]
  heading: 3.07
  speed: 0.82
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 4.37
  operating_cost: 2.11
  detection_range: 10.46
parts:
- id: p0
  position: [34.17, 31.11]
  radius: 1.52
  weight: 3.81
  effort: 1.68
  capability: grip
- id: p1
  position: [63.68, 36.09]
  radius: 1.65
  weight: 3.07
  effort: 1.24
  capability: push
- id: p2
  position: [35.8, 23.71]
  radius: 1.45
  weight: 2.45
  effort: 1.49
  capability: lift
- id: p3
  position: [20.77, 95.83]
  radius: 0.8
  weight: 2.52
  effort: 1.99
  capability: push
- id: p4
  position: [48.04, 61.25]
  radius: 1.15
  weight: 0.36
  effort: 1.24
  capability: grip
- id: p5
  position: [69.64, 21.92]
  radius: 1.95
  weight: 1.35
  effort: 0.55
  capability: push
- id: p6
  position: [9.21, 52.91]
  radius: 1.73
  weight: 2.86
  effort: 1.77
  capability: push
- id: p7
  position: [60.61, 91.21]
  radius: 0.97
  weight: 2.75
  effort: 1.77
  capability: lift
- id: p8
  position: [72.94, 92.63]
  radius: 1.3
  weight: 3.8
  effort: 1.82
  capability: grip
- id: p9
  position: [65.9, 33.35]
  radius: 1.25
  weight: 0.35
  effort: 25.64
  capability: lift
- id: p10
  position: [8.42, 76.31]
  radius: 0.58
  weight: 2.38
  effort: 1.54
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p2, p4]
- [p3, p5]
- [p1, p6]
- [p2, p7]
- [p1, p8]
- [p8, p9]
- [p6, p10]
