name: test50d-04
description: 'generated: graph random, 3 robots, 3 parts, 9 obstacles, 3 moving'
goal:
  position: [52.3, 56.72]
  radius: 5.35
obstacles:
- id: b1
  shape: rect
  min: [91.52, 46.55]
  max: [98.63, 50.92]
- id: c2
  shape: circle
  position: [26.49, 78.5]
  radius: 5.64
- id: c3
  shape: circle
  position: [19.89, 75.49]
  radius: 4.7
- id: b4
  shape: rect
  min: [55.64, 0.13]
  max: [65.7, 12.06]
- id: c5
  shape: circle
  position: [14.62, 9.16]
  radius: 2.55
- id: b6
  shape: rect
  min: [59.51, 68.79]
  max: [70.81, 76.28]
- id: c7
  shape: circle
  position: [73.16, 3.03]
  radius: 2.02
- id: b8
  shape: rect
  min: [28.24, 65.99]
  max: [31.38, 79.8]
- id: c9
  shape: circle
  position: [26.98, 72.97]
  radius: 3.91
dynamic_obstacles:
- id: d0
  position: [47.28, 67.72]
  radius: 1.71
  speed: 0.48
  heading: -2.23
  motion: random_walk
- id: d1
  position: [59.13, 95.26]
  radius: 1.59
  speed: 0.2
  heading: 2.9
  motion: random_walk
- id: d2
  position: [80.65, 62.94]
  radius: 2.24
  speed: 0.75
  heading: -2.64
  motion: random_walk
robots:
- id: gripper-0
  position: [42.63, 78.77]
  heading: 3.11
  speed: 1.07
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 1.02
  detection_range: 9.05
- id: pusher-1
  position: [29.94, 94.64]
  heading: 1.4
  speed: 1.01
  turn_rate: 0.76
  capabilities: [push]
  capacity: 3.39
  operating_cost: 1.04
  detection_range: 13.79
- id: lifter-2
  position: [38.62, 41.6]
  heading: 1.84
  speed: 0.89
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 4.14
  operating_cost: 2.24
  detection_range: 8.51
parts:
- id: p0
  position: [77.35, 74.58]
  radius: 1.37
  weight: 0.86
  effort: 1.03
  capability: grip
- id: p1
  position: [69.4, 19.89]
  radius: 1.74
  weight: 1.05
  effort: 1.12
  capability: lift
- id: p2
  position: [12.83, 51.79]
  radius: 1.76
  weight: 2.93
  effort: 1.77
  capability: push
edges:
- [p0, p1]
- [p0, p2]
