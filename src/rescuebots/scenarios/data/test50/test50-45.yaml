name: test50-45
description: 'generated: graph star, 5 robots, 5 parts, 6 obstacles, 2 moving'
goal:
  position: [54.62, 34.69]
  radius: 5.3
obstacles:
- id: b0
  shape: rect
  min: [22.26, 78.83]
  max: [29.25, 91.38]
- id: b1
  shape: rect
  min: [74.69, 33.14]
  max: [80.32, 44.78]
- id: b3
  shape: rect
  min: [79.65, 29.45]
  max: [85.34, 37.62]
- id: b4
  shape: rect
  min: [34.7, 69.61]
  max: [40.83, 82.75]
- id: b5
  shape: rect
  min: [7.81, 0.26]
  max: [12.65, 3.12]
- id: c6
  shape: circle
  position: [25.51, 67.05]
  radius: 4.32
dynamic_obstacles:
- id: d0
  position: [77.43, 9.65]
  radius: 2.08
  speed: 0.76
  heading: -1.97
  motion: random_walk
- id: d1
  position: [13.46, 92.13]
  radius: 1.49
  speed: 0.59
  heading: 1.16
  motion: random_walk
robots:
- id: lifter-0
  position: [56.99, 13.14]
  heading: -2.14
  speed: 0.86
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 3.76
  operating_cost: 1.66
  detection_range: 9.85
- id: pusher-1
  position: [92.41, 6.22]
  heading: 1.6
  speed: 1.21
  turn_rate: 0.44
  capabilities: [push]
  capacity: 2.93
  operating_cost: 1.08
  detection_range: 10.6
- id: gripper-2
  position: [92.57, 43.28]
  heading: -0.6
  speed: 1.57
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 0.84
  detection_range: 10.41
- id: lifter-3
  position: [76.31, 55.58]
  heading: 2.37
  speed: 0.85
  turn_rate: 0.44
  capabilities: [lift, push]
  capacity: 5.34
  operating_cost: 1.9
  detection_range: 9.44
- id: allround-4
  position: [91.33, 62.61]
  heading: -1.84
  speed: 0.85
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.82
  operating_cost: 3.33
  detection_range: 6.42
parts:
- id: p0
  position: [63.63, 3.02]
  radius: 1.28
  weight: 2.91
  effort: 1.59
  capability: push
- id: p1
  position: [87.59, 80.8]
  radius: 1.37
  weight: 1.53
  effort: 0.77
  capability: grip
- id: p2
  position: [6.58, 93.0]
  radius: 1.39
  weight: 4.49
  effort: 1.72
  capability: lift
- id: p3
  position: [16.8, 79.41]
  radius: 1.28
  weight: 2.24
  effort: 0.54
  capability: push
- id: p4
  position: [71.58, 84.87]
  radius: 1.24
  weight: 5.58
  effort: 1.08
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
