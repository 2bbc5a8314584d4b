name: paper50-38
description: 'generated: graph tree, 5 robots, 11 parts, 3 obstacles, 1 moving'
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
  position: [72.88, 92.53]
  radius: 1.41
  speed: 0.6
  heading: -1.1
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
  position: [57.99, 75.7]
  radius: 1.95
  weight: 3.81
  effort: 1.68
  capability: grip
- id: p1
  position: [3.37, 14.5]
  radius: 1.24
  weight: 3.79
  effort: 1.52
  capability: push
- id: p2
  position: [13.99, 5.64]
  radius: 1.29
  weight: 3.42
  effort: 1.18
  capability: lift
- id: p3
  position: [49.96, 58.83]
  radius: 1.87
  weight: 2.89
  effort: 1.44
  capability: lift
- id: p4
  position: [86.7, 68.87]
  radius: 0.8
  weight: 2.64
  effort: 1.11
  capability: grip
- id: p5
  position: [38.45, 6.95]
  radius: 1.15
  weight: 5.74
  effort: 1.59
  capability: lift
- id: p6
  position: [33.85, 30.72]
  radius: 0.55
  weight: 3.59
  effort: 0.89
  capability: grip
- id: p7
  position: [63.65, 36.13]
  radius: 1.77
  weight: 1.98
  effort: 1.44
  capability: push
- id: p8
  position: [35.92, 23.93]
  radius: 1.84
  weight: 3.64
  effort: 1.05
  capability: push
- id: p9
  position: [20.66, 96.01]
  radius: 0.61
  weight: 1.91
  effort: 0.97
  capability: push
- id: p10
  position: [69.91, 21.54]
  radius: 1.3
  weight: 2.38
  effort: 1.94
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p3, p4]
- [p2, p5]
- [p2, p6]
- [p4, p7]
- [p0, p8]
- [p8, p9]
- [p1, p10]
