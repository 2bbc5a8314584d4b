name: paper50-09
description: 'generated: graph star, 6 robots, 5 parts, 5 obstacles, 2 moving'
goal:
  position: [44.44, 65.53]
  radius: 6.34
obstacles:
- id: c0
  shape: circle
  position: [19.89, 25.03]
  radius: 3.84
- id: c1
  shape: circle
  position: [8.39, 47.41]
  radius: 3.2
- id: c2
  shape: circle
  position: [3.12, 37.98]
  radius: 2.72
- id: b3
  shape: rect
  min: [22.05, 65.61]
  max: [24.23, 77.07]
- id: b5
  shape: rect
  min: [50.98, 39.8]
  max: [60.63, 46.63]
dynamic_obstacles:
- id: d0
  position: [34.96, 56.17]
  radius: 1.56
  speed: 0.71
  heading: 2.14
- id: d1
  position: [32.96, 90.42]
  radius: 1.42
  speed: 0.59
  heading: -1.46
  motion: random_walk
robots:
- id: pusher-0
  position: [96.51, 89.14]
  heading: -0.08
  speed: 1.12
  turn_rate: 0.4
  capabilities: [push]
  capacity: 2.73
  operating_cost: 0.96
  detection_range: 11.56
- id: gripper-1
  position: [63.54, 17.5]
  heading: 0.01
  speed: 1.39
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.53
  operating_cost: 0.92
  detection_range: 9.54
- id: gripper-2
  position: [84.77, 64.2]
  heading: 1.12
  speed: 1.02
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.22
  operating_cost: 1.19
  detection_range: 7.13
- id: lifter-3
  position: [29.45, 80.67]
  heading: -0.31
  speed: 0.97
  turn_rate: 0.67
  capabilities: [lift, push]
  capacity: 3.74
  operating_cost: 2.07
  detection_range: 6.01
- id: allround-4
  position: [46.92, 79.8]
  heading: -2.75
  speed: 1.05
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 3.29
  operating_cost: 2.58
  detection_range: 6.7
- id: allround-5
  position: [31.84, 82.52]
  heading: -0.09
  speed: 0.99
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 3.05
  operating_cost: 3.27
  detection_range: 13.12
parts:
- id: p0
  position: [81.48, 4.76]
  radius: 1.77
  weight: 0.85
  effort: 8.09
  capability: grip
- id: p1
  position: [59.62, 55.38]
  radius: 1.93
  weight: 0.51
  effort: 1.63
  capability: grip
- id: p2
  position: [33.65, 73.91]
  radius: 1.81
  weight: 3.25
  effort: 1.55
  capability: grip
- id: p3
  position: [3.67, 3.61]
  radius: 1.11
  weight: 0.82
  effort: 1.28
  capability: grip
- id: p4
  position: [37.17, 50.99]
  radius: 1.7
  weight: 1.23
  effort: 1.92
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
