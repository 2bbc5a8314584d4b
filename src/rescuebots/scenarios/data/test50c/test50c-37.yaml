name: test50c-37
description: 'generated: graph chain, 7 robots, 10 parts, 2 obstacles, 1 moving'
goal:
  position: [65.57, 63.77]
  radius: 6.75
obstacles:
- id: b0
  shape: rect
  min: [11.76, 31.55]
  max: [15.55, 43.33]
- id: c1
  shape: circle
  position: [23.35, 12.25]
  radius: 4.73
dynamic_obstacles:
- id: d0
  position: [76.41, 16.24]
  radius: 1.53
  speed: 0.8
  heading: -2.68
  motion: random_walk
robots:
- id: lifter-0
  position: [86.75, 37.07]
  heading: -3.0
  speed: 0.7
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 1.78
  detection_range: 13.32
- id: allround-1
  position: [81.23, 5.86]
  heading: -2.37
  speed: 1.13
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.78
  operating_cost: 2.99
  detection_range: 9.25
- id: pusher-2
  position: [10.25, 87.84]
  heading: -2.61
  speed: 1.27
  turn_rate: 0.58
  capabilities: [push]
  capacity: 3.99
  operating_cost: 0.89
  detection_range: 9.13
- id: allround-3
  position: [95.88, 21.67]
  heading: -2.71
  speed: 0.85
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.39
  operating_cost: 3.59
  detection_range: 12.82
- id: gripper-4
  position: [5.36, 66.09]
  heading: -0.17
  speed: 1.14
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.77
  operating_cost: 1.05
  detection_range: 6.81
- id: pusher-5
  position: [5.5, 8.08]
  heading: 2.21
  speed: 1.09
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.7
  operating_cost: 0.82
  detection_range: 8.88
- id: allround-6
  position: [97.96, 54.99]
  heading: 2.32
  speed: 0.82
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 2.85
  operating_cost: 2.44
  detection_range: 11.72
parts:
- id: p0
  position: [54.11, 41.4]
  radius: 1.58
  weight: 6.09
  effort: 0.96
  capability: push
- id: p1
  position: [45.23, 8.19]
  radius: 1.7
  weight: 0.92
  effort: 9.47
  capability: lift
- id: p2
  position: [44.71, 80.17]
  radius: 0.81
  weight: 0.92
  effort: 1.89
  capability: grip
- id: p3
  position: [59.46, 10.04]
  radius: 0.76
  weight: 1.1
  effort: 6.3
  capability: grip
- id: p4
  position: [45.56, 56.45]
  radius: 0.89
  weight: 4.28
  effort: 1.87
  capability: grip
- id: p5
  position: [82.27, 48.64]
  radius: 0.79
  weight: 3.41
  effort: 0.58
  capability: lift
- id: p6
  position: [96.81, 75.72]
  radius: 1.52
  weight: 0.7
  effort: 1.38
  capability: lift
- id: p7
  position: [42.11, 74.6]
  radius: 1.04
  weight: 5.9
  effort: 0.81
  capability: lift
- id: p8
  position: [32.58, 46.82]
  radius: 0.61
  weight: 1.75
  effort: 1.64
  capability: push
- id: p9
  position: [86.87, 40.59]
  radius: 1.83
  weight: 1.24
  effort: 6.69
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
- [p8, p9]
