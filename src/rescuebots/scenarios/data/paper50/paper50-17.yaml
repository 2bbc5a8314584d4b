name: paper50-17
description: 'generated: graph none, 5 robots, 9 parts, 6 obstacles, 3 moving'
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
  position: [69.58, 46.83]
  radius: 1.78
  speed: 0.34
  heading: -1.49
  motion: random_walk
- id: d1
  position: [16.72, 31.33]
  radius: 1.95
  speed: 0.47
  heading: -2.14
  motion: random_walk
- id: d2
  position: [55.3, 29.44]
  radius: 2.19
  speed: 0.33
  heading: 2.41
  motion: random_walk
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
  position: [96.23, 34.56]
  radius: 0.92
  weight: 3.4
  effort: 1.85
  capability: grip
- id: p1
  position: [6.53, 62.56]
  radius: 0.9
  weight: 4.43
  effort: 1.76
  capability: grip
- id: p2
  position: [5.29, 77.02]
  radius: 0.9
  weight: 2.63
  effort: 1.29
  capability: grip
- id: p3
  position: [21.92, 65.13]
  radius: 1.09
  weight: 0.82
  effort: 1.64
  capability: push
- id: p4
  position: [88.75, 59.75]
  radius: 1.39
  weight: 1.24
  effort: 0.54
  capability: lift
- id: p5
  position: [90.73, 30.95]
  radius: 1.62
  weight: 4.72
  effort: 0.7
  capability: grip
- id: p6
  position: [96.97, 47.07]
  radius: 1.29
  weight: 2.5
  effort: 1.66
  capability: grip
- id: p7
  position: [8.11, 28.39]
  radius: 1.27
  weight: 4.99
  effort: 1.2
  capability: push
- id: p8
  position: [57.0, 13.2]
  radius: 1.27
  weight: 2.05
  effort: 1.61
  capability: lift
