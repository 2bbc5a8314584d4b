name: test50c-05
description: 'generated: graph none, 6 robots, 3 parts, 9 obstacles, 1 moving'
goal:
  position: [49.93, 66.0]
  radius: 5.13
obstacles:
- id: b0
  shape: rect
  min: [31.8, 46.7]
  max: [36.41, 51.43]
- id: c1
  shape: circle
  position: [90.33, 30.07]
  radius: 4.77
- id: c2
  shape: circle
  position: [86.02, 35.03]
  radius: 3.97
- id: b3
  shape: rect
  min: [56.21, 78.6]
  max: [60.22, 81.18]
- id: b4
  shape: rect
  min: [58.37, 38.23]
  max: [68.73, 49.49]
- id: b5
  shape: rect
  min: [48.38, 19.78]
  max: [60.4, 31.61]
- id: b6
  shape: rect
  min: [21.68, 68.08]
  max: [32.13, 76.63]
- id: b7
  shape: rect
  min: [4.25, 1.8]
  max: [12.56, 14.61]
- id: b8
  shape: rect
  min: [75.5, 5.53]
  max: [81.58, 14.8]
dynamic_obstacles:
- id: d0
  position: [58.7, 65.26]
  radius: 1.38
  speed: 0.4
  heading: -1.63
  motion: random_walk
robots:
- id: gripper-0
  position: [54.55, 67.14]
  heading: 2.52
  speed: 1.49
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.6
  operating_cost: 1.06
  detection_range: 7.33
- id: lifter-1
  position: [24.37, 44.81]
  heading: -3.05
  speed: 0.79
  capabilities: [lift, push]
  capacity: 4.56
  operating_cost: 2.08
  detection_range: 6.58
- id: gripper-2
  position: [47.75, 91.01]
  heading: 0.54
  speed: 1.12
  turn_rate: 0.3
  capabilities: [grip]
  capacity: 1.73
  operating_cost: 1.02
  detection_range: 11.33
- id: allround-3
  position: [30.22, 82.77]
  heading: 2.72
  speed: 1.02
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.31
  operating_cost: 2.65
  detection_range: 6.08
- id: lifter-4
  position: [32.85, 78.44]
  heading: 1.78
  speed: 0.86
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 3.96
  operating_cost: 1.7
  detection_range: 12.27
- id: pusher-5
  position: [34.96, 30.13]
  heading: -1.44
  speed: 0.86
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.53
  operating_cost: 0.94
  detection_range: 12.59
parts:
- id: p0
  position: [68.14, 16.65]
  radius: 0.58
  weight: 1.3
  effort: 0.57
  capability: push
- id: p1
  position: [36.73, 32.88]
  radius: 0.54
  weight: 4.52
  effort: 1.91
  capability: push
- id: p2
  position: [14.54, 32.59]
  radius: 0.98
  weight: 4.32
  effort: 3.01
  capability: push
