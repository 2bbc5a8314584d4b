name: small-13
description: 'generated: graph tree, 2 robots, 2 parts, 3 obstacles, 1 moving'
goal:
  position: [48.58, 61.06]
  radius: 7.41
obstacles:
- id: c0
  shape: circle
  position: [16.71, 27.5]
  radius: 5.59
- id: c1
  shape: circle
  position: [29.43, 84.98]
  radius: 2.89
- id: c2
  shape: circle
  position: [79.75, 72.66]
  radius: 4.06
dynamic_obstacles:
- id: d0
  position: [81.46, 15.35]
  radius: 1.79
  speed: 0.49
  heading: -2.9
  motion: random_walk
robots:
- id: pusher-0
  position: [88.93, 62.94]
  heading: -1.16
  speed: 1.19
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.5
  operating_cost: 0.88
  detection_range: 13.43
- id: gripper-1
  position: [54.8, 44.27]
  heading: -2.79
  speed: 1.23
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.84
  operating_cost: 1.02
  detection_range: 7.54
parts:
- id: p0
  position: [9.63, 86.28]
  radius: 1.59
  weight: 0.57
  effort: 11.68
  capability: push
- id: p1
  position: [74.88, 45.01]
  radius: 1.81
  weight: 1.78
  effort: 1.71
  capability: push
edges:
- [p0, p1]
