name: test50e-44
description: 'generated: graph tree, 9 robots, 6 parts, 9 obstacles, 2 moving'
goal:
  position: [53.39, 46.33]
  radius: 7.39
obstacles:
- id: b0
  shape: rect
  min: [5.53, 37.29]
  max: [16.94, 45.95]
- id: c1
  shape: circle
  position: [8.37, 33.99]
  radius: 2.55
- id: c2
  shape: circle
  position: [45.15, 30.24]
  radius: 4.24
- id: c3
  shape: circle
  position: [25.12, 3.67]
  radius: 2.76
- id: c4
  shape: circle
  position: [25.25, 5.64]
  radius: 3.35
- id: b5
  shape: rect
  min: [23.76, 31.25]
  max: [35.32, 45.23]
- id: c6
  shape: circle
  position: [33.77, 96.68]
  radius: 2.69
- id: b7
  shape: rect
  min: [9.25, 50.63]
  max: [20.37, 61.47]
- id: c8
  shape: circle
  position: [12.87, 45.89]
  radius: 2.56
dynamic_obstacles:
- id: d0
  position: [93.51, 13.82]
  radius: 2.3
  speed: 0.24
  heading: 3.13
- id: d1
  position: [46.42, 54.93]
  radius: 1.97
  speed: 0.75
  heading: 0.44
robots:
- id: allround-0
  position: [96.51, 48.29]
  heading: -2.64
  speed: 0.95
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.84
  operating_cost: 2.8
  detection_range: 6.96
- id: allround-1
  position: [46.46, 79.72]
  heading: 0.84
  speed: 0.92
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 3.05
  operating_cost: 2.61
  detection_range: 8.82
- id: lifter-2
  position: [20.94, 76.33]
  heading: -0.65
  speed: 0.76
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 4.82
  operating_cost: 1.61
  detection_range: 12.6
- id: gripper-3
  position: [2.86, 22.44]
  heading: -2.91
  speed: 1.05
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 0.9
  detection_range: 12.89
- id: pusher-4
  position: [96.78, 91.19]
  heading: -0.17
  speed: 1.27
  turn_rate: 0.33
  capabilities: [push]
  capacity: 2.87
  operating_cost: 0.95
  detection_range: 10.51
- id: gripper-5
  position: [26.41, 62.69]
  heading: 1.93
  speed: 1.33
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 1.1
  detection_range: 9.71
- id: lifter-6
  position: [13.44, 24.68]
  heading: 1.84
  speed: 0.82
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 3.19
  operating_cost: 2.38
  detection_range: 8.6
- id: gripper-7
  position: [16.31, 30.63]
  heading: -0.67
  speed: 1.48
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.73
  operating_cost: 0.82
  detection_range: 10.36
- id: allround-8
  position: [42.2, 22.32]
  heading: -0.16
  speed: 0.83
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 3.11
  operating_cost: 3.27
  detection_range: 11.92
parts:
- id: p0
  position: [8.74, 13.55]
  radius: 1.29
  weight: 0.61
  effort: 1.78
  capability: lift
- id: p1
  position: [14.1, 82.42]
  radius: 0.95
  weight: 3.04
  effort: 1.96
  capability: push
- id: p2
  position: [91.27, 66.95]
  radius: 0.87
  weight: 3.28
  effort: 0.58
  capability: grip
- id: p3
  position: [71.62, 69.15]
  radius: 1.27
  weight: 0.38
  effort: 0.87
  capability: grip
- id: p4
  position: [74.43, 67.19]
  radius: 0.98
  weight: 1.29
  effort: 4.87
  capability: grip
- id: p5
  position: [68.29, 17.67]
  radius: 1.64
  weight: 2.63
  effort: 2.92
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p0, p4]
- [p0, p5]
