name: paper50-35
description: 'generated: graph none, 9 robots, 3 parts, 5 obstacles, 1 moving'
goal:
  position: [36.08, 58.03]
  radius: 7.88
obstacles:
- id: b0
  shape: rect
  min: [18.91, 28.09]
  max: [25.53, 37.64]
- id: b2
  shape: rect
  min: [48.68, 13.24]
  max: [52.62, 24.19]
- id: c3
  shape: circle
  position: [54.23, 66.74]
  radius: 5.76
- id: b4
  shape: rect
  min: [78.56, 44.1]
  max: [85.66, 52.31]
- id: c6
  shape: circle
  position: [18.35, 16.92]
  radius: 4.96
dynamic_obstacles:
- id: d0
  position: [15.55, 9.1]
  radius: 1.92
  speed: 0.32
  heading: 0.34
  motion: random_walk
robots:
- id: gripper-0
  position: [85.88, 77.26]
  heading: 3.05
  speed: 1.55
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.95
  operating_cost: 0.92
  detection_range: 10.88
- id: allround-1
  position: [65.91, 60.24]
  heading: -3.04
  speed: 1.09
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.3
  operating_cost: 2.8
  detection_range: 9.94
- id: pusher-2
  position: [55.14, 87.28]
  heading: 1.99
  speed: 1.14
  turn_rate: 0.79
  capabilities: [push]
  capacity: 2.25
  operating_cost: 0.89
  detection_range: 7.6
- id: lifter-3
  position: [64.22, 95.41]
  heading: 1.17
  speed: 0.84
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 4.21
  operating_cost: 1.82
  detection_range: 13.49
- id: gripper-4
  position: [18.31, 78.51]
  heading: -1.27
  speed: 1.17
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.83
  detection_range: 9.26
- id: allround-5
  position: [77.77, 69.42]
  heading: -0.01
  speed: 1.06
  turn_rate: 0.56
  capabilities: [push, grip, lift]
  capacity: 2.87
  operating_cost: 2.43
  detection_range: 7.86
- id: pusher-6
  position: [92.88, 4.08]
  heading: -2.4
  speed: 1.16
  turn_rate: 0.77
  capabilities: [push]
  capacity: 3.09
  operating_cost: 0.83
  detection_range: 8.88
- id: pusher-7
  position: [57.89, 44.26]
  heading: 1.53
  speed: 1.09
  turn_rate: 0.77
  capabilities: [push]
  capacity: 2.85
  operating_cost: 1.19
  detection_range: 13.11
- id: lifter-8
  position: [39.72, 87.51]
  heading: -1.4
  speed: 0.78
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 5.71
  operating_cost: 1.77
  detection_range: 7.8
parts:
- id: p0
  position: [4.65, 71.08]
  radius: 0.54
  weight: 1.03
  effort: 0.64
  capability: push
- id: p1
  position: [77.49, 21.43]
  radius: 1.4
  weight: 2.68
  effort: 0.67
  capability: lift
- id: p2
  position: [67.57, 81.72]
  radius: 1.06
  weight: 4.82
  effort: 2.2
  capability: lift
