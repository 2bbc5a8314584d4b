name: paper50-20
description: 'generated: graph tree, 5 robots, 4 parts, 7 obstacles, 2 moving'
goal:
  position: [67.63, 38.65]
  radius: 7.67
obstacles:
- id: c0
  shape: circle
  position: [36.06, 23.71]
  radius: 3.05
- id: c1
  shape: circle
  position: [39.21, 70.22]
  radius: 4.52
- id: c2
  shape: circle
  position: [72.15, 78.9]
  radius: 4.4
- id: c3
  shape: circle
  position: [43.73, 14.79]
  radius: 5.59
- id: c5
  shape: circle
  position: [90.23, 61.67]
  radius: 3.18
- id: b6
  shape: rect
  min: [20.77, 24.79]
  max: [27.37, 28.83]
- id: c7
  shape: circle
  position: [3.98, 52.72]
  radius: 3.78
dynamic_obstacles:
- id: d0
  position: [55.96, 52.43]
  radius: 1.53
  speed: 0.39
  heading: 1.53
- id: d1
  position: [47.11, 65.7]
  radius: 1.16
  speed: 0.74
  heading: 2.27
  motion: random_walk
robots:
- id: pusher-0
  position: [71.0, 97.7]
  heading: -2.45
  speed: 1.05
  turn_rate: 0.39
  capabilities: [push]
  capacity: 2.87
  operating_cost: 1.12
  detection_range: 12.88
- id: lifter-1
  position: [39.69, 48.84]
  heading: -0.54
  speed: 0.94
  turn_rate: 0.44
  capabilities: [lift, push]
  capacity: 5.04
  operating_cost: 1.62
  detection_range: 13.62
- id: gripper-2
  position: [82.39, 20.87]
  heading: 2.89
  speed: 1.42
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.84
  operating_cost: 0.95
  detection_range: 13.28
- id: gripper-3
  position: [59.71, 48.39]
  heading: 2.24
  speed: 1.37
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.22
  operating_cost: 1.05
  detection_range: 13.5
- id: allround-4
  position: [30.06, 32.29]
  heading: 1.74
  speed: 0.95
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 2.57
  operating_cost: 3.24
  detection_range: 10.39
parts:
- id: p0
  position: [50.03, 22.69]
  radius: 1.17
  weight: 4.67
  effort: 1.11
  capability: push
- id: p1
  position: [68.65, 67.25]
  radius: 1.92
  effort: 1.75
  capability: grip
- id: p2
  position: [33.87, 32.68]
  radius: 0.77
  weight: 2.8
  effort: 0.8
  capability: push
- id: p3
  position: [87.97, 88.4]
  radius: 0.93
  weight: 5.4
  effort: 1.03
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
