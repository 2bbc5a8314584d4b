name: paper50-34
description: 'generated: graph random, 8 robots, 5 parts, 4 obstacles, 2 moving'
goal:
  position: [35.06, 45.28]
  radius: 6.5
obstacles:
- id: u-base
  shape: rect
  min: [51.28, 37.3]
  max: [75.32, 38.8]
- id: u-left
  shape: rect
  min: [49.78, 13.26]
  max: [51.28, 38.8]
- id: u-right
  shape: rect
  min: [75.32, 13.26]
  max: [76.82, 38.8]
- id: c0
  shape: circle
  position: [70.77, 74.43]
  radius: 3.88
dynamic_obstacles:
- id: d0
  position: [97.18, 22.68]
  radius: 1.72
  speed: 0.45
  heading: 2.13
  motion: random_walk
- id: d1
  position: [86.06, 90.57]
  radius: 1.44
  speed: 0.23
  heading: 0.17
  motion: random_walk
robots:
- id: lifter-0
  position: [96.5, 30.62]
  heading: 2.68
  speed: 0.83
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 3.21
  operating_cost: 2.24
  detection_range: 12.86
- id: pusher-1
  position: [80.97, 64.02]
  heading: 2.85
  speed: 0.86
  turn_rate: 0.79
  capabilities: [push]
  capacity: 2.46
  operating_cost: 1.04
  detection_range: 6.44
- id: allround-2
  position: [74.48, 4.45]
  heading: -0.7
  speed: 1.05
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 2.57
  operating_cost: 2.79
  detection_range: 13.97
- id: lifter-3
  position: [22.56, 13.85]
  heading: -2.85
  speed: 0.78
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 3.12
  operating_cost: 2.37
  detection_range: 13.05
- id: allround-4
  position: [90.86, 19.86]
  heading: 0.67
  speed: 0.99
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 3.33
  operating_cost: 3.41
  detection_range: 7.38
- id: pusher-5
  position: [49.45, 59.94]
  heading: -1.3
  speed: 1.23
  turn_rate: 0.63
  capabilities: [push]
  capacity: 3.5
  operating_cost: 0.85
  detection_range: 7.79
- id: lifter-6
  position: [88.92, 47.74]
  heading: -0.38
  speed: 0.61
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 4.23
  operating_cost: 2.14
  detection_range: 8.89
- id: gripper-7
  position: [29.67, 35.12]
  heading: 0.86
  speed: 1.24
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.68
  operating_cost: 1.18
  detection_range: 9.47
parts:
- id: p0
  position: [16.98, 17.29]
  radius: 1.22
  weight: 5.76
  effort: 0.64
  capability: grip
- id: p1
  position: [91.89, 22.75]
  radius: 1.7
  weight: 2.51
  effort: 4.42
  capability: push
- id: p2
  position: [26.11, 25.12]
  radius: 0.87
  weight: 2.91
  effort: 1.49
  capability: grip
- id: p3
  position: [5.62, 9.15]
  radius: 0.6
  weight: 2.94
  effort: 1.56
  capability: push
- id: p4
  position: [82.92, 86.31]
  radius: 1.92
  weight: 2.81
  effort: 0.74
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p3, p4]
- [p2, p0]
