name: test50d-09
description: 'generated: graph star, 5 robots, 4 parts, 5 obstacles, 3 moving'
goal:
  position: [64.86, 67.14]
  radius: 5.37
obstacles:
- id: c0
  shape: circle
  position: [38.33, 58.32]
  radius: 4.1
- id: c1
  shape: circle
  position: [90.32, 51.32]
  radius: 3.24
- id: c2
  shape: circle
  position: [62.38, 45.43]
  radius: 3.63
- id: b3
  shape: rect
  min: [46.86, 74.36]
  max: [50.23, 79.37]
- id: c4
  shape: circle
  position: [51.72, 23.58]
  radius: 3.49
dynamic_obstacles:
- id: d0
  position: [77.69, 46.38]
  radius: 1.77
  speed: 0.21
  heading: 2.9
- id: d1
  position: [21.3, 78.49]
  radius: 1.56
  speed: 0.33
  heading: -2.66
  motion: random_walk
- id: d2
  position: [77.38, 89.23]
  radius: 1.29
  speed: 0.49
  heading: 1.42
robots:
- id: gripper-0
  position: [76.83, 23.97]
  heading: 2.67
  speed: 1.58
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.42
  operating_cost: 0.99
  detection_range: 13.37
- id: lifter-1
  position: [34.43, 13.19]
  heading: -0.48
  speed: 0.61
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 4.69
  operating_cost: 2.27
  detection_range: 7.38
- id: pusher-2
  position: [10.01, 73.42]
  heading: 1.71
  speed: 0.82
  turn_rate: 0.33
  capabilities: [push]
  capacity: 2.24
  operating_cost: 1.07
  detection_range: 13.24
- id: lifter-3
  position: [63.3, 67.98]
  heading: -1.04
  speed: 0.75
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 4.72
  operating_cost: 1.91
  detection_range: 12.89
- id: allround-4
  position: [46.82, 94.89]
  heading: -2.23
  speed: 0.86
  turn_rate: 0.8
  capabilities: [push, grip, lift]
  capacity: 2.49
  operating_cost: 3.42
  detection_range: 7.64
parts:
- id: p0
  position: [69.81, 43.43]
  radius: 1.79
  weight: 1.09
  effort: 1.68
  capability: lift
- id: p1
  position: [70.61, 54.03]
  radius: 1.85
  weight: 2.13
  effort: 0.79
  capability: grip
- id: p2
  position: [4.99, 21.41]
  radius: 1.52
  weight: 3.57
  effort: 1.58
  capability: push
- id: p3
  position: [48.4, 32.67]
  radius: 0.62
  weight: 2.09
  effort: 1.43
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
