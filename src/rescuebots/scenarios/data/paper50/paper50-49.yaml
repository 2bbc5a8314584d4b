name: paper50-49
description: 'generated: graph chain, 10 robots, 9 parts, 6 obstacles, 3 moving'
goal:
  position: [57.24, 38.21]
  radius: 7.62
obstacles:
- id: c0
  shape: circle
  position: [81.59, 54.4]
  radius: 5.32
- id: b1
  shape: rect
  min: [15.99, 68.9]
  max: [21.61, 75.62]
- id: b2
  shape: rect
  min: [92.23, 41.14]
  max: [98.63, 47.59]
- id: b3
  shape: rect
  min: [35.26, 57.1]
  max: [44.68, 66.99]
- id: b4
  shape: rect
  min: [74.98, 10.33]
  max: [85.28, 18.27]
- id: c5
  shape: circle
  position: [53.63, 22.2]
  radius: 3.27
dynamic_obstacles:
- id: d0
  position: [9.77, 35.64]
  radius: 1.94
  speed: 0.33
  heading: -1.79
  motion: random_walk
- id: d1
  position: [88.75, 65.74]
  radius: 2.02
  speed: 0.37
  heading: 2.81
  motion: random_walk
- id: d2
  position: [3.84, 66.08]
  radius: 1.93
  speed: 0.32
  heading: 0.72
  motion: random_walk
robots:
- id: allround-0
  position: [87.85, 29.43]
  heading: 2.56
  speed: 0.99
  turn_rate: 0.42
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 2.51
  detection_range: 10.38
- id: pusher-1
  position: [35.12, 52.06]
  heading: -2.28
  speed: 1.13
  turn_rate: 0.48
  capabilities: [push]
  capacity: 2.55
  operating_cost: 0.99
  detection_range: 7.21
- id: pusher-2
  position: [6.92, 75.68]
  heading: 2.82
  speed: 1.02
  turn_rate: 0.56
  capabilities: [push]
  capacity: 2.43
  operating_cost: 0.81
  detection_range: 13.86
- id: gripper-3
  position: [71.03, 83.96]
  heading: -1.0
  speed: 1.54
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 1.04
  detection_range: 7.27
- id: lifter-4
  position: [83.99, 95.91]
  heading: 1.56
  speed: 0.79
  turn_rate: 0.39
  capabilities: [lift, push]
  capacity: 4.47
  operating_cost: 1.72
  detection_range: 11.5
- id: lifter-5
  position: [28.04, 85.09]
  heading: 0.53
  speed: 0.69
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 3.17
  operating_cost: 1.83
  detection_range: 12.31
- id: allround-6
  position: [17.58, 8.36]
  heading: 0.78
  speed: 0.94
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.81
  operating_cost: 2.47
  detection_range: 9.79
- id: allround-7
  position: [25.11, 60.39]
  heading: -0.76
  speed: 1.1
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 3.49
  operating_cost: 2.73
  detection_range: 10.86
- id: allround-8
  position: [96.28, 68.24]
  heading: 0.5
  speed: 1.17
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.28
  operating_cost: 2.78
  detection_range: 8.99
- id: lifter-9
  position: [49.34, 41.99]
  heading: 1.54
  speed: 0.72
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 5.83
  operating_cost: 1.78
  detection_range: 13.68
parts:
- id: p0
  position: [60.31, 86.65]
  radius: 0.99
  weight: 5.13
  effort: 1.11
  capability: push
- id: p1
  position: [76.64, 71.95]
  radius: 0.84
  weight: 6.44
  effort: 1.86
  capability: lift
- id: p2
  position: [76.46, 78.29]
  radius: 0.58
  weight: 3.73
  effort: 1.71
  capability: push
- id: p3
  position: [36.1, 21.41]
  radius: 0.83
  weight: 9.06
  effort: 1.38
  capability: lift
- id: p4
  position: [83.14, 29.32]
  radius: 1.29
  weight: 5.68
  effort: 0.73
  capability: lift
- id: p5
  position: [49.77, 65.38]
  radius: 1.41
  weight: 3.48
  effort: 1.61
  capability: lift
- id: p6
  position: [97.74, 79.07]
  radius: 0.99
  weight: 3.09
  effort: 1.75
  capability: lift
- id: p7
  position: [91.53, 31.61]
  radius: 0.53
  weight: 3.37
  effort: 0.97
  capability: grip
- id: p8
  position: [72.68, 27.38]
  radius: 1.08
  weight: 1.26
  effort: 0.6
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
