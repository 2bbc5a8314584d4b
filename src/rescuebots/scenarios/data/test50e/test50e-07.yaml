name: test50e-07
description: 'generated: graph chain, 8 robots, 7 parts, 8 obstacles, 1 moving'
goal:
  position: [57.66, 44.67]
  radius: 7.56
obstacles:
- id: b0
  shape: rect
  min: [22.42, 88.37]
  max: [33.13, 93.2]
- id: b2
  shape: rect
  min: [78.96, 17.8]
  max: [80.98, 29.74]
- id: b3
  shape: rect
  min: [84.43, 80.72]
  max: [94.07, 91.95]
- id: c4
  shape: circle
  position: [28.76, 68.88]
  radius: 4.61
- id: b5
  shape: rect
  min: [2.87, 82.32]
  max: [15.45, 86.77]
- id: c6
  shape: circle
  position: [8.65, 61.77]
  radius: 3.07
- id: b7
  shape: rect
  min: [40.31, 86.73]
  max: [50.19, 95.09]
- id: c8
  shape: circle
  position: [73.73, 61.57]
  radius: 5.35
dynamic_obstacles:
- id: d0
  position: [16.5, 14.91]
  radius: 1.9
  speed: 0.42
  heading: -0.66
  motion: random_walk
robots:
- id: allround-0
  position: [86.01, 12.9]
  heading: 0.89
  speed: 1.09
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 2.41
  operating_cost: 2.77
  detection_range: 11.15
- id: pusher-1
  position: [46.45, 62.24]
  heading: 0.84
  speed: 1.08
  turn_rate: 0.47
  capabilities: [push]
  capacity: 3.88
  operating_cost: 1.16
  detection_range: 12.24
- id: allround-2
  position: [3.66, 46.54]
  heading: -2.53
  speed: 0.83
  turn_rate: 0.76
  capabilities: [push, grip, lift]
  capacity: 2.83
  operating_cost: 2.97
  detection_range: 12.87
- id: lifter-3
  position: [89.21, 27.99]
  heading: -2.71
  speed: 0.72
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 5.13
  operating_cost: 1.71
  detection_range: 7.09
- id: pusher-4
  position: [54.59, 9.25]
  heading: 2.48
  speed: 1.24
  turn_rate: 0.39
  capabilities: [push]
  capacity: 2.44
  operating_cost: 1.11
  detection_range: 7.76
- id: gripper-5
  position: [20.67, 96.85]
  heading: -2.27
  speed: 1.02
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.14
  detection_range: 6.67
- id: lifter-6
  position: [53.44, 28.5]
  heading: -1.88
  speed: 0.79
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 5.5
  operating_cost: 1.81
  detection_range: 6.28
- id: pusher-7
  position: [18.5, 24.34]
  heading: 1.15
  speed: 1.13
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.24
  operating_cost: 1.16
  detection_range: 9.36
parts:
- id: p0
  position: [75.3, 38.08]
  radius: 0.55
  weight: 2.16
  effort: 1.32
  capability: push
- id: p1
  position: [6.45, 4.17]
  radius: 0.88
  weight: 4.41
  effort: 0.73
  capability: lift
- id: p2
  position: [90.69, 40.47]
  radius: 0.94
  weight: 3.59
  effort: 1.59
  capability: grip
- id: p3
  position: [71.2, 16.23]
  radius: 0.92
  weight: 0.66
  effort: 1.28
  capability: push
- id: p4
  position: [46.92, 70.28]
  radius: 0.54
  weight: 1.15
  effort: 1.73
  capability: push
- id: p5
  position: [56.88, 18.65]
  radius: 0.98
  weight: 7.87
  effort: 0.63
  capability: lift
- id: p6
  position: [15.24, 11.09]
  radius: 1.23
  weight: 3.69
  effort: 1.92
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
