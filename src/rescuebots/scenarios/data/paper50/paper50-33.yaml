name: paper50-33
description: 'generated: graph star, 6 robots, 9 parts, 9 obstacles, 3 moving'
goal:
  position: [34.45, 67.61]
  radius: 7.73
obstacles:
- id: c0
  shape: circle
  position: [6.31, 90.94]
  radius: 3.05
- id: c1
  shape: circle
  position: [82.22, 58.82]
  radius: 4.63
- id: b3
  shape: rect
  min: [42.25, 45.83]
  max: [46.68, 57.32]
- id: c4
  shape: circle
  position: [4.47, 68.19]
  radius: 2.55
- id: b5
  shape: rect
  min: [3.89, 65.55]
  max: [9.45, 68.47]
- id: c6
  shape: circle
  position: [79.59, 35.37]
  radius: 5.61
- id: b7
  shape: rect
  min: [47.7, 24.11]
  max: [60.92, 36.31]
- id: c8
  shape: circle
  position: [6.58, 89.28]
  radius: 2.38
- id: b9
  shape: rect
  min: [65.18, 64.94]
  max: [71.24, 68.73]
dynamic_obstacles:
- id: d0
  position: [86.87, 5.83]
  radius: 1.54
  speed: 0.56
  heading: 0.97
- id: d1
  position: [48.64, 73.53]
  radius: 1.04
  speed: 0.34
  heading: 1.56
- id: d2
  position: [58.76, 70.53]
  radius: 2.07
  speed: 0.6
  heading: -0.61
  motion: random_walk
robots:
- id: lifter-0
  position: [57.82, 56.45]
  heading: 2.51
  speed: 0.69
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 3.05
  operating_cost: 2.02
  detection_range: 13.44
- id: allround-1
  position: [70.04, 95.47]
  heading: -0.8
  speed: 0.98
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 2.67
  detection_range: 13.98
- id: gripper-2
  position: [90.08, 97.06]
  heading: 2.14
  speed: 1.33
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.84
  operating_cost: 0.93
  detection_range: 12.97
- id: pusher-3
  position: [74.02, 11.61]
  heading: 2.8
  speed: 0.81
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.0
  operating_cost: 1.16
  detection_range: 11.59
- id: lifter-4
  position: [94.22, 42.79]
  heading: 2.9
  speed: 0.81
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 4.14
  operating_cost: 1.98
  detection_range: 13.93
- id: gripper-5
  position: [29.48, 6.96]
  heading: 0.19
  speed: 1.57
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 1.11
  detection_range: 8.3
parts:
- id: p0
  position: [90.58, 22.69]
  radius: 1.95
  weight: 3.16
  effort: 1.92
  capability: grip
- id: p1
  position: [11.89, 25.54]
  radius: 1.55
  weight: 4.02
  effort: 0.63
  capability: push
- id: p2
  position: [16.42, 83.89]
  radius: 1.72
  weight: 1.76
  effort: 1.87
  capability: push
- id: p3
  position: [94.48, 5.76]
  radius: 0.78
  weight: 3.36
  effort: 1.39
  capability: lift
- id: p4
  position: [11.54, 41.13]
  radius: 1.48
  weight: 0.43
  effort: 0.58
  capability: grip
- id: p5
  position: [64.54, 60.36]
  radius: 1.29
  weight: 2.29
  effort: 1.71
  capability: push
- id: p6
  position: [90.64, 41.82]
  radius: 0.57
  weight: 1.86
  effort: 0.92
  capability: push
- id: p7
  position: [57.89, 21.35]
  radius: 1.17
  weight: 1.77
  effort: 1.33
  capability: lift
- id: p8
  position: [95.91, 53.09]
  radius: 0.9
  weight: 1.52
  effort: 0.93
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
