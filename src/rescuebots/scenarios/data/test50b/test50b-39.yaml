name: test50b-39
description: 'generated: graph star, 8 robots, 4 parts, 3 obstacles, 1 moving'
goal:
  position: [58.08, 36.91]
  radius: 7.61
obstacles:
- id: b0
  shape: rect
  min: [13.91, 0.49]
  max: [18.74, 5.9]
- id: c1
  shape: circle
  position: [28.31, 39.98]
  radius: 4.49
- id: b2
  shape: rect
  min: [39.49, 59.34]
  max: [52.93, 67.98]
dynamic_obstacles:
- id: d0
  position: [65.02, 22.72]
  radius: 1.62
  heading: 2.16
  motion: random_walk
robots:
- id: gripper-0
  position: [50.01, 9.01]
  heading: -0.52
  speed: 1.36
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.5
  operating_cost: 0.9
  detection_range: 12.88
- id: gripper-1
  position: [64.84, 2.45]
  heading: -0.59
  speed: 1.32
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.62
  operating_cost: 0.86
  detection_range: 8.61
- id: pusher-2
  position: [9.35, 42.12]
  heading: 0.85
  speed: 0.83
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.03
  operating_cost: 1.01
  detection_range: 11.63
- id: allround-3
  position: [64.76, 59.53]
  heading: -1.74
  speed: 1.04
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 2.99
  operating_cost: 3.23
  detection_range: 9.73
- id: lifter-4
  position: [91.43, 98.48]
  heading: 2.26
  speed: 0.95
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 3.29
  operating_cost: 1.72
  detection_range: 11.84
- id: allround-5
  position: [48.94, 74.94]
  heading: 2.74
  speed: 1.17
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.21
  operating_cost: 3.53
  detection_range: 8.58
- id: allround-6
  position: [81.28, 96.13]
  heading: -0.64
  speed: 1.17
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.77
  operating_cost: 2.65
  detection_range: 9.52
- id: lifter-7
  position: [97.82, 46.08]
  heading: 0.88
  speed: 0.75
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.93
  operating_cost: 2.15
  detection_range: 10.74
parts:
- id: p0
  position: [55.32, 11.71]
  radius: 1.97
  weight: 1.78
  effort: 1.03
  capability: push
- id: p1
  position: [71.88, 83.77]
  radius: 0.73
  weight: 1.61
  effort: 0.94
  capability: grip
- id: p2
  position: [58.47, 97.89]
  radius: 0.77
  weight: 4.53
  effort: 2.44
  capability: lift
- id: p3
  position: [34.7, 18.14]
  radius: 1.62
  weight: 0.68
  effort: 14.25
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
