name: test50-08
description: 'generated: graph tree, 7 robots, 3 parts, 9 obstacles, 2 moving'
goal:
  position: [57.33, 63.12]
  radius: 6.78
obstacles:
- id: b0
  shape: rect
  min: [67.81, 76.2]
  max: [79.67, 80.96]
- id: b1
  shape: rect
  min: [47.76, 25.53]
  max: [55.91, 35.93]
- id: b3
  shape: rect
  min: [77.72, 39.26]
  max: [79.74, 47.73]
- id: c4
  shape: circle
  position: [25.93, 55.62]
  radius: 2.02
- id: c5
  shape: circle
  position: [62.37, 44.7]
  radius: 2.39
- id: c6
  shape: circle
  position: [50.95, 43.74]
  radius: 3.77
- id: b7
  shape: rect
  min: [15.41, 25.01]
  max: [18.66, 38.63]
- id: b8
  shape: rect
  min: [2.6, 43.02]
  max: [14.4, 50.34]
- id: b9
  shape: rect
  min: [49.79, 24.46]
  max: [58.98, 36.21]
dynamic_obstacles:
- id: d0
  position: [31.7, 87.0]
  radius: 1.82
  speed: 0.31
  heading: 1.32
  motion: random_walk
- id: d1
  position: [83.85, 58.29]
  radius: 1.02
  speed: 0.58
  heading: 2.98
robots:
- id: pusher-0
  position: [72.62, 51.08]
  heading: 2.11
  speed: 1.2
  turn_rate: 0.71
  capabilities: [push]
  capacity: 3.11
  operating_cost: 1.0
  detection_range: 11.02
- id: pusher-1
  position: [88.18, 62.21]
  heading: -2.04
  speed: 1.03
  turn_rate: 0.4
  capabilities: [push]
  capacity: 2.84
  operating_cost: 1.15
  detection_range: 9.02
- id: pusher-2
  position: [97.46, 38.18]
  heading: -0.57
  speed: 1.29
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.94
  operating_cost: 0.84
  detection_range: 8.11
- id: gripper-3
  position: [95.66, 17.08]
  heading: -0.28
  speed: 1.49
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.16
  detection_range: 6.02
- id: lifter-4
  position: [65.07, 14.38]
  heading: 0.95
  speed: 0.9
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 4.62
  operating_cost: 2.07
  detection_range: 9.29
- id: allround-5
  position: [63.16, 17.45]
  heading: -0.29
  speed: 0.96
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 3.34
  detection_range: 7.61
- id: gripper-6
  position: [90.76, 53.15]
  heading: -0.6
  speed: 1.34
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.83
  operating_cost: 0.93
  detection_range: 9.85
parts:
- id: p0
  position: [39.36, 62.37]
  radius: 2.0
  weight: 4.44
  effort: 1.52
  capability: lift
- id: p1
  position: [6.78, 69.22]
  radius: 0.74
  weight: 1.53
  effort: 0.86
  capability: grip
- id: p2
  position: [73.98, 95.9]
  radius: 0.98
  weight: 2.1
  effort: 1.64
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
