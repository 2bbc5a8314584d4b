name: test50-43
description: 'generated: graph chain, 4 robots, 10 parts, 3 obstacles, 1 moving'
goal:
  position: [48.45, 53.72]
  radius: 5.11
obstacles:
- id: u-base
  shape: rect
  min: [59.45, 62.7]
  max: [82.61, 64.2]
- id: u-left
  shape: rect
  min: [57.95, 64.2]
  max: [59.45, 88.86]
- id: u-right
  shape: rect
  min: [82.61, 64.2]
  max: [84.11, 88.86]
dynamic_obstacles:
- id: d0
  position: [88.08, 51.86]
  radius: 2.19
  speed: 0.76
  heading: 0.49
  motion: random_walk
robots:
- id: allround-0
  position: [19.67, 25.74]
  heading: 2.22
  speed: 1.12
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 3.19
  operating_cost: 2.93
  detection_range: 13.27
- id: gripper-1
  position: [34.14, 79.05]
  heading: 0.01
  speed: 1.28
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.07
  operating_cost: 1.14
  detection_range: 10.75
- id: pusher-2
  position: [12.71, 39.99]
  heading: -1.54
  speed: 0.91
  turn_rate: 0.64
  capabilities: [push]
  capacity: 2.54
  operating_cost: 1.18
  detection_range: 6.59
- id: lifter-3
  position: [8.91, 36.13]
  heading: -0.35
  speed: 0.76
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 3.1
  operating_cost: 2.13
  detection_range: 10.59
parts:
- id: p0
  position: [2.45, 92.59]
  radius: 1.36
  weight: 1.05
  effort: 0.77
  capability: lift
- id: p1
  position: [24.96, 29.35]
  radius: 1.45
  weight: 1.43
  effort: 1.32
  capability: lift
- id: p2
  position: [5.23, 83.52]
  radius: 1.82
  weight: 1.62
  effort: 0.82
  capability: lift
- id: p3
  position: [92.37, 4.1]
  radius: 1.14
  weight: 1.99
  effort: 1.4
  capability: lift
- id: p4
  position: [2.67, 35.1]
  radius: 1.08
  weight: 1.58
  effort: 1.19
  capability: grip
- id: p5
  position: [26.76, 33.51]
  radius: 1.07
  weight: 3.49
  effort: 1.62
  capability: push
- id: p6
  position: [56.32, 22.45]
  radius: 1.02
  weight: 1.56
  effort: 1.72
  capability: grip
- id: p7
  position: [74.17, 79.51]
  radius: 0.59
  weight: 0.44
  effort: 14.84
  capability: grip
- id: p8
  position: [39.14, 77.47]
  radius: 1.41
  weight: 1.61
  effort: 1.34
  capability: grip
- id: p9
  position: [22.88, 44.71]
  radius: 1.32
  weight: 1.15
  effort: 0.54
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
