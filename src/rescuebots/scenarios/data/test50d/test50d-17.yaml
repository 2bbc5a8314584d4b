name: test50d-17
description: 'generated: graph none, 8 robots, 4 parts, 4 obstacles, 3 moving'
goal:
  position: [69.78, 58.96]
  radius: 6.49
obstacles:
- id: b0
  shape: rect
  min: [42.51, 67.57]
  max: [44.59, 75.19]
- id: c1
  shape: circle
  position: [76.74, 91.65]
  radius: 4.76
- id: b2
  shape: rect
  min: [4.81, 41.51]
  max: [12.27, 45.26]
- id: c3
  shape: circle
  position: [51.62, 37.61]
  radius: 3.68
dynamic_obstacles:
- id: d0
  position: [28.64, 57.31]
  radius: 2.21
  speed: 0.44
  heading: -2.48
  motion: random_walk
- id: d1
  position: [60.96, 48.36]
  radius: 2.43
  speed: 0.3
  heading: 1.14
  motion: random_walk
- id: d2
  position: [48.38, 64.21]
  radius: 2.29
  speed: 0.66
  heading: 1.46
robots:
- id: allround-0
  position: [51.1, 46.38]
  heading: -1.03
  speed: 0.84
  turn_rate: 0.38
  capabilities: [push, grip, lift]
  capacity: 3.33
  operating_cost: 3.29
  detection_range: 8.7
- id: gripper-1
  position: [28.24, 81.21]
  heading: 2.72
  speed: 1.42
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.95
  operating_cost: 1.11
  detection_range: 9.3
- id: gripper-2
  position: [17.47, 8.9]
  heading: -3.13
  speed: 1.32
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 2.0
  operating_cost: 0.99
  detection_range: 9.55
- id: gripper-3
  position: [52.34, 61.14]
  heading: -0.13
  speed: 1.49
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.59
  operating_cost: 1.11
  detection_range: 12.13
- id: pusher-4
  position: [30.55, 40.92]
  heading: 1.59
  speed: 1.18
  turn_rate: 0.55
  capabilities: [push]
  capacity: 2.69
  operating_cost: 1.18
  detection_range: 6.5
- id: lifter-5
  position: [97.54, 60.67]
  heading: -2.07
  speed: 0.64
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 3.74
  operating_cost: 1.83
  detection_range: 7.02
- id: lifter-6
  position: [21.93, 58.86]
  heading: -1.03
  speed: 0.9
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 3.51
  operating_cost: 2.0
  detection_range: 9.64
- id: pusher-7
  position: [18.07, 34.45]
  heading: 0.78
  speed: 0.98
  turn_rate: 0.56
  capabilities: [push]
  capacity: 3.93
  operating_cost: 1.16
  detection_range: 7.95
parts:
- id: p0
  position: [94.93, 43.15]
  radius: 1.15
  weight: 0.45
  effort: 1.81
  capability: grip
- id: p1
  position: [16.81, 24.49]
  radius: 1.61
  weight: 1.96
  effort: 1.06
  capability: push
- id: p2
  position: [10.47, 34.14]
  radius: 1.39
  weight: 4.84
  effort: 0.66
  capability: lift
- id: p3
  position: [32.81, 79.07]
  radius: 0.82
  weight: 4.32
  effort: 1.91
  capability: grip
