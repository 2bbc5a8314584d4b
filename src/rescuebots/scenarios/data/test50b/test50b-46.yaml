name: test50b-46
description: 'generated: graph random, 4 robots, 7 parts, 8 obstacles, 2 moving'
goal:
  position: [44.99, 58.83]
  radius: 6.25
obstacles:
- id: b1
  shape: rect
  min: [17.44, 64.64]
  max: [23.33, 75.78]
- id: b2
  shape: rect
  min: [23.87, 8.22]
  max: [36.55, 12.88]
- id: c4
  shape: circle
  position: [8.92, 28.09]
  radius: 4.17
- id: b5
  shape: rect
  min: [30.05, 62.57]
  max: [32.17, 69.81]
- id: b6
  shape: rect
  min: [58.45, 50.59]
  max: [66.91, 55.98]
- id: b7
  shape: rect
  min: [87.83, 10.3]
  max: [96.57, 22.4]
- id: b8
  shape: rect
  min: [55.64, 81.05]
  max: [67.5, 89.33]
- id: b9
  shape: rect
  min: [92.11, 7.81]
  max: [95.39, 9.87]
dynamic_obstacles:
- id: d0
  position: [8.7, 53.61]
  radius: 2.04
  speed: 0.34
  heading: -2.97
  motion: random_walk
- id: d1
  position: [84.1, 25.1]
  radius: 1.52
  speed: 0.28
  heading: 1.37
  motion: random_walk
robots:
- id: pusher-0
  position: [23.81, 82.45]
  heading: 1.57
  speed: 0.84
  turn_rate: 0.61
  capabilities: [push]
  capacity: 3.95
  operating_cost: 0.85
  detection_range: 13.51
- id: lifter-1
  position: [70.67, 76.69]
  heading: -2.14
  speed: 0.8
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 5.44
  operating_cost: 1.93
  detection_range: 10.08
- id: gripper-2
  position: [53.77, 50.18]
  heading: 2.61
  speed: 1.5
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 1.18
  detection_range: 12.4
- id: allround-3
  position: [32.11, 25.32]
  heading: 2.88
  speed: 0.93
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.73
  operating_cost: 2.51
  detection_range: 11.85
parts:
- id: p0
  position: [96.36, 60.9]
  radius: 1.23
  weight: 0.43
  effort: 14.0
  capability: grip
- id: p1
  position: [79.58, 78.95]
  radius: 0.9
  weight: 4.55
  effort: 1.71
  capability: lift
- id: p2
  position: [46.14, 42.89]
  radius: 0.92
  weight: 0.71
  effort: 1.01
  capability: grip
- id: p3
  position: [16.97, 36.76]
  radius: 0.76
  weight: 0.34
  effort: 1.33
  capability: grip
- id: p4
  position: [18.6, 59.03]
  radius: 1.41
  weight: 0.96
  effort: 0.55
  capability: push
- id: p5
  position: [16.88, 2.04]
  radius: 0.68
  weight: 0.45
  effort: 1.6
  capability: grip
- id: p6
  position: [76.38, 72.52]
  radius: 1.18
  weight: 2.38
  effort: 1.69
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p1, p4]
- [p3, p5]
- [p2, p6]
- [p6, p1]
- [p2, p5]
- [p5, p0]
