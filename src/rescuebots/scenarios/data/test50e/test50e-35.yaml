name: test50e-35
description: 'generated: graph none, 7 robots, 10 parts, 10 obstacles, 3 moving'
goal:
  position: [57.94, 57.58]
  radius: 7.66
obstacles:
- id: c0
  shape: circle
  position: [72.41, 68.97]
  radius: 4.16
- id: c1
  shape: circle
  position: [13.27, 21.69]
  radius: 5.2
- id: c2
  shape: circle
  position: [9.41, 90.28]
  radius: 5.53
- id: b3
  shape: rect
  min: [69.71, 20.27]
  max: [77.47, 33.79]
- id: b4
  shape: rect
  min: [66.79, 27.04]
  max: [69.14, 31.01]
- id: c5
  shape: circle
  position: [85.36, 20.68]
  radius: 2.08
- id: b6
  shape: rect
  min: [20.6, 75.45]
  max: [31.72, 82.06]
- id: b7
  shape: rect
  min: [79.53, 13.82]
  max: [84.56, 25.14]
- id: b8
  shape: rect
  min: [37.0, 10.26]
  max: [42.12, 22.87]
- id: c9
  shape: circle
  position: [12.42, 21.12]
  radius: 4.58
dynamic_obstacles:
- id: d0
  position: [86.0, 58.79]
  radius: 2.27
  speed: 0.76
  heading: -1.1
  motion: random_walk
- id: d1
  position: [81.2, 56.09]
  radius: 2.15
  speed: 0.43
  heading: -1.88
- id: d2
  position: [52.89, 65.1]
  radius: 1.39
  speed: 0.67
  heading: -2.14
  motion: random_walk
robots:
- id: lifter-0
  position: [83.82, 87.48]
  heading: -2.44
  speed: 0.69
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 4.76
  operating_cost: 1.96
  detection_range: 13.08
- id: pusher-1
  position: [66.82, 79.06]
  heading: 0.25
  speed: 1.27
  turn_rate: 0.31
  capabilities: [push]
  capacity: 2.67
  operating_cost: 0.92
  detection_range: 7.53
- id: allround-2
  position: [19.67, 42.56]
  heading: -2.26
  speed: 1.12
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 2.19
  operating_cost: 2.68
  detection_range: 8.48
- id: lifter-3
  position: [26.28, 38.71]
  heading: -1.51
  speed: 0.91
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 3.68
  operating_cost: 2.09
  detection_range: 13.63
- id: gripper-4
  position: [4.13, 19.32]
  heading: 1.58
  speed: 1.45
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 1.19
  detection_range: 13.94
- id: pusher-5
  position: [7.44, 61.78]
  heading: -2.91
  speed: 1.12
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.91
  operating_cost: 0.81
  detection_range: 10.6
- id: allround-6
  position: [52.7, 8.24]
  heading: 1.79
  speed: 0.96
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 2.78
  detection_range: 13.45
parts:
- id: p0
  position: [12.46, 4.16]
  radius: 1.22
  weight: 2.71
  effort: 1.11
  capability: lift
- id: p1
  position: [97.48, 20.28]
  radius: 0.73
  weight: 1.91
  effort: 1.8
  capability: lift
- id: p2
  position: [68.44, 41.09]
  radius: 1.69
  weight: 4.41
  effort: 0.54
  capability: push
- id: p3
  position: [18.61, 31.51]
  radius: 1.6
  weight: 0.94
  effort: 1.15
  capability: lift
- id: p4
  position: [45.44, 69.99]
  radius: 1.93
  weight: 1.93
  effort: 1.1
  capability: push
- id: p5
  position: [17.03, 44.89]
  radius: 0.84
  weight: 1.35
  effort: 1.55
  capability: grip
- id: p6
  position: [96.46, 58.6]
  radius: 1.37
  weight: 4.56
  effort: 0.8
  capability: push
- id: p7
  position: [40.61, 46.22]
  radius: 1.19
  weight: 1.76
  effort: 5.37
  capability: push
- id: p8
  position: [96.49, 34.7]
  radius: 0.82
  weight: 0.46
  effort: 1.49
  capability: grip
- id: p9
  position: [94.69, 47.15]
  radius: 0.92
  weight: 1.09
  effort: 0.53
  capability: push
