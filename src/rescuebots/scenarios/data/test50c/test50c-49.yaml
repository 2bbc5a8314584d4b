name: test50c-49
description: 'generated: graph chain, 5 robots, 5 parts, 8 obstacles, 3 moving'
goal:
  position: [52.54, 30.73]
  radius: 5.61
obstacles:
- id: c0
  shape: circle
  position: [76.0, 20.46]
  radius: 5.52
- id: c1
  shape: circle
  position: [95.35, 69.21]
  radius: 3.18
- id: c2
  shape: circle
  position: [86.24, 76.01]
  radius: 5.07
- id: c3
  shape: circle
  position: [5.05, 54.75]
  radius: 2.01
- id: b4
  shape: rect
  min: [90.37, 86.71]
  max: [96.2, 96.75]
- id: b5
  shape: rect
  min: [64.29, 90.43]
  max: [70.62, 98.49]
- id: c6
  shape: circle
  position: [94.11, 18.7]
  radius: 5.36
- id: b8
  shape: rect
  min: [8.64, 11.29]
  max: [21.95, 24.43]
dynamic_obstacles:
- id: d0
  position: [33.07, 25.0]
  radius: 2.16
  speed: 0.22
  heading: 2.16
  motion: random_walk
- id: d1
  position: [36.59, 30.0]
  radius: 2.41
  speed: 0.7
  heading: -1.78
  motion: random_walk
- id: d2
  position: [7.64, 48.07]
  radius: 1.4
  speed: 0.21
  heading: 2.5
  motion: random_walk
robots:
- id: gripper-0
  position: [23.99, 92.99]
  heading: -2.66
  speed: 1.42
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 1.07
  detection_range: 12.97
- id: lifter-1
  position: [10.65, 68.1]
  heading: -2.68
  speed: 0.82
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.5
  operating_cost: 2.04
  detection_range: 7.59
- id: allround-2
  position: [24.83, 44.76]
  heading: -2.39
  speed: 0.87
  turn_rate: 0.39
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 3.17
  detection_range: 11.06
- id: pusher-3
  position: [57.85, 10.17]
  heading: 1.47
  speed: 0.87
  turn_rate: 0.57
  capabilities: [push]
  capacity: 2.26
  operating_cost: 1.01
  detection_range: 7.91
- id: lifter-4
  position: [66.17, 53.72]
  heading: -0.21
  speed: 0.87
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 4.88
  operating_cost: 2.16
  detection_range: 11.21
parts:
- id: p0
  position: [69.91, 54.17]
  radius: 1.6
  weight: 4.43
  effort: 1.24
  capability: push
- id: p1
  position: [73.68, 86.08]
  radius: 1.9
  weight: 4.11
  effort: 1.64
  capability: grip
- id: p2
  position: [59.13, 84.89]
  radius: 1.15
  weight: 0.72
  effort: 0.5
  capability: grip
- id: p3
  position: [23.24, 30.72]
  radius: 1.06
  weight: 3.66
  effort: 0.64
  capability: grip
- id: p4
  position: [16.57, 33.51]
  radius: 1.13
  weight: 1.9
  effort: 3.77
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
