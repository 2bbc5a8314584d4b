name: test50c-07
description: 'generated: graph chain, 4 robots, 4 parts, 7 obstacles, 2 moving'
goal:
  position: [58.2, 64.55]
  radius: 7.86
obstacles:
- id: c0
  shape: circle
  position: [82.46, 47.81]
  radius: 4.61
- id: b1
  shape: rect
  min: [77.62, 29.58]
  max: [91.18, 43.35]
- id: c2
  shape: circle
  position: [27.72, 32.38]
  radius: 2.23
- id: b3
  shape: rect
  min: [32.46, 81.7]
  max: [40.79, 84.89]
- id: c4
  shape: circle
  position: [44.61, 33.05]
  radius: 5.39
- id: b5
  shape: rect
  min: [71.32, 88.18]
  max: [79.54, 92.91]
- id: b7
  shape: rect
  min: [46.23, 29.56]
  max: [57.78, 33.47]
dynamic_obstacles:
- id: d0
  position: [56.5, 56.06]
  radius: 2.01
  speed: 0.73
  heading: 1.31
  motion: random_walk
- id: d1
  position: [64.37, 20.5]
  radius: 1.55
  speed: 0.7
  heading: -2.48
  motion: random_walk
robots:
- id: gripper-0
  position: [37.27, 8.92]
  heading: -2.73
  speed: 1.2
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 0.87
  detection_range: 11.28
- id: lifter-1
  position: [34.4, 90.63]
  heading: 2.41
  speed: 0.84
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 3.67
  operating_cost: 1.92
  detection_range: 11.25
- id: pusher-2
  position: [64.19, 14.59]
  heading: 3.04
  speed: 1.14
  turn_rate: 0.76
  capabilities: [push]
  capacity: 2.96
  operating_cost: 1.05
  detection_range: 13.78
- id: allround-3
  position: [2.0, 80.76]
  heading: 1.15
  speed: 1.06
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 3.29
  operating_cost: 2.85
  detection_range: 7.06
parts:
- id: p0
  position: [40.35, 11.85]
  radius: 1.55
  weight: 3.12
  effort: 1.49
  capability: lift
- id: p1
  position: [29.25, 63.99]
  radius: 1.39
  weight: 2.58
  effort: 0.92
  capability: grip
- id: p2
  position: [4.37, 7.97]
  radius: 1.45
  weight: 2.39
  effort: 1.5
  capability: push
- id: p3
  position: [23.71, 96.65]
  radius: 1.3
  weight: 0.78
  effort: 1.79
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
