name: paper50-01
description: 'generated: graph chain, 4 robots, 4 parts, 6 obstacles, 2 moving'
goal:
  position: [69.09, 68.07]
  radius: 6.22
obstacles:
- id: b0
  shape: rect
  min: [45.47, 49.43]
  max: [58.89, 54.28]
- id: b1
  shape: rect
  min: [52.09, 60.76]
  max: [57.39, 64.05]
- id: b2
  shape: rect
  min: [7.79, 79.5]
  max: [18.22, 88.54]
- id: b3
  shape: rect
  min: [40.23, 27.97]
  max: [48.38, 40.1]
- id: b4
  shape: rect
  min: [33.38, 49.39]
  max: [37.38, 62.17]
- id: b5
  shape: rect
  min: [41.27, 13.5]
  max: [52.56, 23.18]
dynamic_obstacles:
- id: d0
  position: [74.28, 58.15]
  radius: 1.8
  heading: -1.36
- id: d1
  position: [82.5, 56.09]
  radius: 1.04
  speed: 0.47
  heading: 2.52
  motion: random_walk
robots:
- id: gripper-0
  position: [37.36, 79.46]
  heading: -2.98
  speed: 1.45
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.1
  operating_cost: 1.18
  detection_range: 8.99
- id: pusher-1
  position: [34.0, 36.77]
  heading: -2.22
  speed: 0.97
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.12
  operating_cost: 1.02
  detection_range: 8.87
- id: allround-2
  position: [63.44, 33.61]
  heading: -0.95
  speed: 1.09
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 2.02
  operating_cost: 3.4
  detection_range: 10.68
- id: lifter-3
  position: [25.66, 81.05]
  heading: -2.9
  speed: 0.82
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 5.05
  operating_cost: 2.18
  detection_range: 9.69
parts:
- id: p0
  position: [75.26, 29.82]
  radius: 0.56
  weight: 2.63
  effort: 1.82
  capability: grip
- id: p1
  position: [11.28, 73.77]
  radius: 1.42
  weight: 3.23
  effort: 1.57
  capability: push
- id: p2
  position: [76.79, 40.65]
  radius: 0.66
  weight: 1.19
  effort: 1.01
  capability: grip
- id: p3
  position: [64.0, 43.01]
  radius: 0.84
  weight: 3.99
  effort: 1.45
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
