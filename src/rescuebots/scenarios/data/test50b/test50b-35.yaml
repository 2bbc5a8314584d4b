name: test50b-35
description: 'generated: graph none, 9 robots, 4 parts, 4 obstacles, 3 moving'
goal:
  position: [49.27, 49.97]
  radius: 5.95
obstacles:
- id: c0
  shape: circle
  position: [60.39, 86.02]
  radius: 5.67
- id: c1
  shape: circle
  position: [88.27, 59.48]
  radius: 5.62
- id: c2
  shape: circle
  position: [42.28, 85.61]
  radius: 5.55
- id: b3
  shape: rect
  min: [13.16, 2.79]
  max: [26.38, 15.07]
dynamic_obstacles:
- id: d0
  position: [64.07, 20.0]
  radius: 1.77
  speed: 0.28
  heading: 1.41
- id: d1
  position: [75.26, 43.15]
  radius: 2.07
  speed: 0.22
  heading: 2.56
- id: d2
  position: [6.99, 32.41]
  radius: 2.27
  speed: 0.64
  heading: 0.32
robots:
- id: pusher-0
  position: [83.25, 34.27]
  heading: 2.73
  speed: 0.95
  turn_rate: 0.58
  capabilities: [push]
  capacity: 2.22
  operating_cost: 0.85
  detection_range: 6.57
- id: pusher-1
  position: [94.47, 15.39]
  heading: -2.45
  speed: 1.16
  turn_rate: 0.77
  capabilities: [push]
  capacity: 2.92
  operating_cost: 1.19
  detection_range: 11.22
- id: pusher-2
  position: [90.14, 34.52]
  heading: -1.94
  speed: 0.85
  turn_rate: 0.58
  capabilities: [push]
  capacity: 3.56
  operating_cost: 0.98
  detection_range: 7.15
- id: gripper-3
  position: [81.76, 42.21]
  heading: 2.81
  speed: 1.44
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.77
  operating_cost: 0.85
  detection_range: 12.85
- id: allround-4
  position: [68.6, 17.84]
  heading: -1.76
  speed: 1.15
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 3.13
  operating_cost: 2.78
  detection_range: 6.24
- id: lifter-5
  position: [35.33, 67.6]
  heading: -0.68
  speed: 0.7
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 4.66
  operating_cost: 1.66
  detection_range: 10.74
- id: gripper-6
  position: [59.54, 77.81]
  heading: 2.51
  speed: 1.01
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.97
  operating_cost: 0.96
  detection_range: 6.4
- id: allround-7
  position: [56.67, 14.76]
  heading: -1.34
  speed: 1.15
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.58
  detection_range: 12.34
- id: allround-8
  position: [31.27, 47.68]
  heading: 1.03
  speed: 1.14
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 2.63
  operating_cost: 2.48
  detection_range: 11.93
parts:
- id: p0
  position: [63.94, 64.54]
  radius: 0.66
  weight: 7.41
  effort: 1.59
  capability: lift
- id: p1
  position: [23.09, 23.87]
  radius: 1.05
  weight: 2.03
  effort: 0.93
  capability: push
- id: p2
  position: [13.88, 23.64]
  radius: 1.57
  weight: 3.6
  effort: 0.81
  capability: grip
- id: p3
  position: [20.55, 59.69]
  radius: 1.84
  weight: 5.25
  effort: 0.63
  capability: grip
