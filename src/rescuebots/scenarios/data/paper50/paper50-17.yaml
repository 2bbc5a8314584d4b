name: paper50-17
description: 'generated: graph none, 5 robots, 9 parts, 6 obstacles, 2 moving'
goal:
  position: [68.02, 67.94]
  radius: 7.73
obstacles:
- id: b0
  shape: rect
  min: [92.03, 80.55]
  max: [95.7, 87.85]
- id: b1
  shape: rect
  min: [48.55, 33.63]
  max: [52.23, 35.75]
- id: c2
  shape: circle
  position: [54.81, 88.38]
  radius: 4.31
- id: b3
  shape: rect
  min: [67.78, 50.83]
  max: [79.1, 53.89]
- id: b4
  shape: rect
  min: [92.24, 39.96]
  max: [95.98, 42.28]
- id: c6
  shape: circle
  position: [12.65, 83.62]
  radius: 4.49
dynamic_obstacles:
- id: d0
  position: [13.65, 63.53]
  radius: 1.86
  speed: 0.51
  heading: 1.3
- id: d1
  position: [27.47, 94.49]
  radius: 1.36
  speed: 0.58
  heading: -2.22
robots:
- id: gripper-0
  position: [48.41, 26.31]
  heading: -2.39
  speed: 1.01
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 0.9
  detection_range: 10.8
- id: lifter-1
  position: [18.78, 89.44]
  heading: -2.42
  speed: 0.82
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 3.25
  operating_cost: 1.73
  detection_range: 6.97
- id: pusher-2
  position: [46.49, 18.38]
  heading: -1.12
  speed: 1.17
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.46
  operating_cost: 0.98
  detection_range: 8.65
- id: allround-3
  position: [18.9, 26.62]
  heading: 2.77
  speed: 1.12
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.73
  operating_cost: 2.64
  detection_range: 9.23
- id: allround-4
  position: [63.14, 64.65]
  heading: 1.03
  speed: 1.17
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 2.73
  operating_cost: 2.94
  detection_range: 8.93
parts:
- id: p0
  position: [45.52, 47.11]
  radius: 0.94
  weight: 3.4
  effort: 1.85
  capability: grip
- id: p1
  position: [51.13, 95.42]
  radius: 1.76
  weight: 0.96
  effort: 1.41
  capability: lift
- id: p2
  position: [34.89, 7.47]
  radius: 1.94
  weight: 4.39
  effort: 1.2
  capability: push
- id: p3
  position: [62.52, 5.43]
  radius: 1.05
  weight: 1.15
  effort: 1.86
  capability: push
- id: p4
  position: [76.91, 21.92]
  radius: 1.09
  weight: 4.84
  effort: 1.81
  capability: grip
- id: p5
  position: [65.04, 88.75]
  radius: 1.39
  weight: 0.37
  effort: 1.77
  capability: lift
- id: p6
  position: [30.58, 97.55]
  radius: 0.7
  weight: 0.3
  effort: 1.58
  capability: lift
- id: p7
  position: [47.09, 8.46]
  radius: 1.66
  weight: 1.89
  effort: 1.86
  capability: grip
- id: p8
  position: [28.15, 53.13]
  radius: 0.74
  weight: 1.86
  effort: 1.92
  capability: lift
