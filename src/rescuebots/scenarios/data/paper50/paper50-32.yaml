name: paper50-32
description: 'generated: graph tree, 6 robots, 9 parts, 5 obstacles, 3 moving'
goal:
  position: [38.76, 60.21]
  radius: 7.81
obstacles:
- id: b0
  shape: rect
  min: [74.24, 35.29]
  max: [85.19, 43.83]
- id: b1
  shape: rect
  min: [4.75, 81.68]
  max: [14.57, 90.19]
- id: c3
  shape: circle
  position: [56.57, 77.57]
  radius: 3.02
- id: c4
  shape: circle
  position: [94.65, 37.43]
  radius: 3.81
- id: c5
  shape: circle
  position: [74.1, 9.85]
  radius: 2.51
dynamic_obstacles:
- id: d0
  position: [48.14, 72.44]
  radius: 2.32
  speed: 0.66
  heading: 1.61
- id: d1
  position: [94.07, 48.39]
  radius: 2.04
  speed: 0.27
  heading: 2.96
  motion: random_walk
- id: d2
  position: [69.3, 57.09]
  radius: 1.95
  speed: 0.61
  heading: 0.47
  motion: random_walk
robots:
- id: pusher-0
  position: [24.78, 16.67]
  heading: -0.12
  speed: 0.88
  turn_rate: 0.6
  capabilities: [push]
  capacity: 2.15
  operating_cost: 1.19
  detection_range: 13.07
- id: gripper-1
  position: [15.15, 67.73]
  heading: -0.21
  speed: 1.59
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.13
  operating_cost: 1.2
  detection_range: 11.84
- id: pusher-2
  position: [94.4, 5.71]
  heading: 2.91
  speed: 1.19
  turn_rate: 0.35
  capabilities: [push]
  capacity: 2.92
  operating_cost: 1.19
  detection_range: 10.07
- id: lifter-3
  position: [81.44, 61.82]
  heading: -1.12
  speed: 0.77
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 4.68
  operating_cost: 2.2
  detection_range: 6.48
- id: lifter-4
  position: [14.54, 55.51]
  heading: 0.26
  speed: 0.75
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 4.32
  operating_cost: 2.35
  detection_range: 10.8
- id: allround-5
  position: [45.27, 33.4]
  heading: 2.9
  speed: 1.07
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 2.6
  detection_range: 11.85
parts:
- id: p0
  position: [47.02, 47.18]
  radius: 1.7
  weight: 1.27
  effort: 1.82
  capability: grip
- id: p1
  position: [65.73, 30.88]
  radius: 1.62
  weight: 2.39
  effort: 5.76
  capability: lift
- id: p2
  position: [60.9, 5.42]
  radius: 1.17
  weight: 2.3
  effort: 1.89
  capability: lift
- id: p3
  position: [59.51, 23.81]
  radius: 0.55
  weight: 1.05
  capability: lift
- id: p4
  position: [19.57, 7.32]
  radius: 1.56
  weight: 5.91
  effort: 1.88
  capability: lift
- id: p5
  position: [39.07, 81.93]
  radius: 1.01
  weight: 7.26
  effort: 1.35
  capability: push
- id: p6
  position: [38.27, 13.31]
  radius: 1.3
  weight: 1.24
  effort: 9.85
  capability: lift
- id: p7
  position: [32.05, 84.26]
  radius: 1.86
  weight: 3.57
  effort: 1.34
  capability: lift
- id: p8
  position: [33.19, 22.59]
  radius: 0.8
  weight: 2.59
  effort: 6.44
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p1, p4]
- [p2, p5]
- [p5, p6]
- [p2, p7]
- [p7, p8]
