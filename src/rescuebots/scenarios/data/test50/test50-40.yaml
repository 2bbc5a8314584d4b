name: test50-40
description: 'generated: graph random, 4 robots, 6 parts, 8 obstacles, 2 moving'
goal:
  position: [31.06, 65.99]
  radius: 6.73
obstacles:
- id: c0
  shape: circle
  position: [28.89, 29.33]
  radius: 5.71
- id: b1
  shape: rect
  min: [30.65, 18.08]
  max: [42.79, 31.52]
- id: b2
  shape: rect
  min: [48.0, 42.93]
  max: [54.4, 49.63]
- id: c3
  shape: circle
  position: [41.4, 93.41]
  radius: 5.84
- id: b4
  shape: rect
  min: [92.38, 39.21]
  max: [98.86, 48.89]
- id: b6
  shape: rect
  min: [24.89, 1.12]
  max: [35.43, 5.36]
- id: c7
  shape: circle
  position: [82.17, 78.96]
  radius: 2.82
- id: b8
  shape: rect
  min: [36.95, 39.29]
  max: [45.15, 51.14]
dynamic_obstacles:
- id: d0
  position: [49.91, 86.89]
  radius: 1.11
  speed: 0.37
  heading: -1.51
- id: d1
  position: [45.39, 75.78]
  radius: 1.38
  speed: 0.36
  heading: -2.13
  motion: random_walk
robots:
- id: lifter-0
  position: [6.33, 13.53]
  heading: 2.72
  speed: 0.95
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 5.85
  operating_cost: 2.0
  detection_range: 11.52
- id: allround-1
  position: [58.09, 85.73]
  heading: 2.4
  speed: 1.07
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 2.37
  operating_cost: 3.44
  detection_range: 6.42
- id: pusher-2
  position: [68.57, 74.29]
  heading: -2.58
  speed: 0.88
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.17
  operating_cost: 0.96
  detection_range: 12.71
- id: gripper-3
  position: [85.43, 40.43]
  heading: 2.49
  speed: 1.16
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 1.2
  detection_range: 9.07
parts:
- id: p0
  position: [53.93, 86.25]
  radius: 1.13
  weight: 1.74
  effort: 3.85
  capability: grip
- id: p1
  position: [78.41, 73.69]
  radius: 0.99
  weight: 1.24
  effort: 1.65
  capability: push
- id: p2
  position: [80.9, 22.61]
  radius: 1.74
  weight: 3.93
  effort: 0.96
  capability: lift
- id: p3
  position: [11.14, 40.57]
  radius: 1.31
  weight: 4.03
  effort: 0.68
  capability: lift
- id: p4
  position: [84.25, 54.3]
  radius: 1.1
  weight: 1.28
  effort: 1.99
  capability: lift
- id: p5
  position: [85.73, 18.91]
  radius: 1.24
  weight: 4.01
  effort: 1.66
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p1, p4]
- [p1, p5]
- [p2, p5]
- [p3, p5]
- [p2, p3]
