name: test50b-09
description: 'generated: graph star, 7 robots, 4 parts, 5 obstacles, 3 moving'
goal:
  position: [52.35, 54.79]
  radius: 6.02
obstacles:
- id: u-base
  shape: rect
  min: [31.75, 38.06]
  max: [56.87, 39.56]
- id: u-left
  shape: rect
  min: [30.25, 12.94]
  max: [31.75, 39.56]
- id: u-right
  shape: rect
  min: [56.87, 12.94]
  max: [58.37, 39.56]
- id: c0
  shape: circle
  position: [69.65, 38.83]
  radius: 3.9
- id: c1
  shape: circle
  position: [36.64, 74.44]
  radius: 2.51
dynamic_obstacles:
- id: d0
  position: [40.39, 13.69]
  radius: 1.55
  speed: 0.52
  heading: 2.27
- id: d1
  position: [75.92, 6.64]
  radius: 1.63
  speed: 0.74
  heading: -0.05
  motion: random_walk
- id: d2
  position: [91.29, 31.3]
  radius: 2.1
  speed: 0.25
  heading: 2.28
  motion: random_walk
robots:
- id: gripper-0
  position: [45.48, 24.15]
  heading: 1.87
  speed: 1.22
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.06
  operating_cost: 1.11
  detection_range: 9.22
- id: allround-1
  position: [67.14, 91.64]
  heading: 2.11
  speed: 1.08
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 3.01
  operating_cost: 3.36
  detection_range: 13.26
- id: allround-2
  position: [5.84, 10.22]
  heading: -1.1
  speed: 1.07
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.44
  operating_cost: 3.08
  detection_range: 6.21
- id: lifter-3
  position: [89.78, 54.91]
  heading: -1.59
  speed: 0.78
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 5.01
  operating_cost: 1.7
  detection_range: 12.28
- id: lifter-4
  position: [20.47, 22.56]
  heading: 2.72
  speed: 0.76
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 5.68
  operating_cost: 1.62
  detection_range: 12.67
- id: gripper-5
  position: [71.23, 25.95]
  heading: 1.11
  speed: 1.14
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 1.12
  detection_range: 13.04
- id: pusher-6
  position: [78.34, 68.25]
  heading: 1.97
  speed: 1.08
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.78
  operating_cost: 1.14
  detection_range: 10.62
parts:
- id: p0
  position: [87.45, 47.34]
  radius: 1.12
  weight: 6.57
  effort: 1.33
  capability: push
- id: p1
  position: [79.87, 61.12]
  radius: 1.04
  weight: 8.12
  effort: 1.31
  capability: push
- id: p2
  position: [87.49, 81.49]
  radius: 1.69
  weight: 2.02
  effort: 7.2
  capability: push
- id: p3
  position: [51.53, 25.65]
  radius: 0.85
  weight: 1.23
  effort: 1.74
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
