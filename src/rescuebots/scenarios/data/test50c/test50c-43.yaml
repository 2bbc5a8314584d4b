name: test50c-43
description: 'generated: graph chain, 6 robots, 11 parts, 6 obstacles, 1 moving'
goal:
  position: [48.43, 46.16]
  radius: 5.6
obstacles:
- id: b0
  shape: rect
  min: [11.02, 50.91]
  max: [14.46, 57.47]
- id: b1
  shape: rect
  min: [83.31, 33.2]
  max: [87.56, 40.81]
- id: b2
  shape: rect
  min: [38.54, 10.26]
  max: [46.2, 19.07]
- id: b3
  shape: rect
  min: [4.26, 14.0]
  max: [9.02, 16.11]
- id: b4
  shape: rect
  min: [88.81, 71.77]
  max: [94.36, 81.42]
- id: c5
  shape: circle
  position: [83.82, 5.12]
  radius: 3.89
dynamic_obstacles:
- id: d0
  position: [81.11, 20.42]
  radius: 1.16
  speed: 0.43
  heading: -2.89
robots:
- id: pusher-0
  position: [85.09, 45.17]
  heading: 2.17
  speed: 1.01
  turn_rate: 0.67
  capabilities: [push]
  capacity: 2.8
  operating_cost: 0.93
  detection_range: 13.23
- id: gripper-1
  position: [60.26, 92.81]
  heading: 0.33
  speed: 1.18
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.05
  operating_cost: 1.15
  detection_range: 12.42
- id: lifter-2
  position: [19.5, 78.78]
  heading: -1.93
  speed: 0.73
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 3.2
  operating_cost: 2.21
  detection_range: 13.63
- id: allround-3
  position: [23.25, 54.85]
  heading: -1.76
  speed: 1.09
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.54
  operating_cost: 2.9
  detection_range: 6.44
- id: lifter-4
  position: [21.53, 27.77]
  heading: 2.88
  speed: 0.74
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 5.61
  operating_cost: 2.06
  detection_range: 12.58
- id: allround-5
  position: [59.59, 49.7]
  heading: -2.44
  speed: 0.91
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.69
  operating_cost: 2.64
  detection_range: 7.55
parts:
- id: p0
  position: [57.5, 58.5]
  radius: 0.9
  weight: 8.18
  effort: 1.81
  capability: lift
- id: p1
  position: [13.64, 85.99]
  radius: 1.49
  weight: 1.39
  effort: 5.63
  capability: lift
- id: p2
  position: [31.23, 88.32]
  radius: 1.87
  weight: 2.05
  effort: 4.38
  capability: grip
- id: p3
  position: [43.55, 81.82]
  radius: 1.64
  weight: 8.35
  effort: 2.0
  capability: lift
- id: p4
  position: [26.86, 22.61]
  radius: 1.73
  weight: 0.52
  effort: 0.95
  capability: lift
- id: p5
  position: [60.76, 46.04]
  radius: 0.83
  weight: 0.75
  effort: 1.02
  capability: lift
- id: p6
  position: [76.39, 3.62]
  radius: 1.87
  weight: 0.69
  effort: 1.78
  capability: grip
- id: p7
  position: [5.23, 54.51]
  radius: 0.72
  weight: 3.13
  effort: 2.26
  capability: grip
- id: p8
  position: [32.0, 79.68]
  radius: 1.46
  weight: 1.06
  effort: 0.94
  capability: grip
- id: p9
  position: [54.28, 9.0]
  radius: 1.98
  weight: 1.99
  effort: 1.61
  capability: lift
- id: p10
  position: [68.51, 9.31]
  radius: 1.7
  weight: 5.1
  effort: 0.54
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
- [p9, p10]
