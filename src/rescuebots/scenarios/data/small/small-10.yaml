name: small-10
description: 'generated: graph star, 3 robots, 4 parts, 2 obstacles, 1 moving'
goal:
  position: [46.75, 56.06]
  radius: 5.74
obstacles:
- id: b0
  shape: rect
  min: [69.15, 79.68]
  max: [73.58, 93.65]
- id: b1
  shape: rect
  min: [81.0, 7.19]
  max: [87.07, 19.09]
dynamic_obstacles:
- id: d0
  position: [4.71, 79.93]
  radius: 1.57
  speed: 0.41
  heading: -0.96
  motion: random_walk
robots:
- id: lifter-0
  position: [88.19, 80.01]
  heading: 0.29
  speed: 0.77
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.04
  operating_cost: 1.68
  detection_range: 11.12
- id: pusher-1
  position: [59.69, 77.6]
  heading: 3.14
  speed: 1.08
  turn_rate: 0.62
  capabilities: [push]
  capacity: 2.6
  operating_cost: 0.84
  detection_range: 11.7
- id: gripper-2
  position: [94.26, 45.23]
  heading: 2.75
  speed: 1.44
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.95
  operating_cost: 0.89
  detection_range: 10.72
parts:
- id: p0
  position: [24.25, 68.53]
  radius: 1.07
  weight: 3.03
  effort: 1.78
  capability: push
- id: p1
  position: [29.31, 54.57]
  radius: 0.84
  weight: 4.86
  effort: 1.86
  capability: lift
- id: p2
  position: [57.78, 63.69]
  radius: 1.17
  weight: 1.88
  effort: 1.67
  capability: push
- id: p3
  position: [43.8, 19.23]
  radius: 1.27
  weight: 0.52
  effort: 0.63
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
