name: test50e-43
description: 'generated: graph chain, 3 robots, 3 parts, 10 obstacles, 0 moving'
goal:
  position: [56.28, 32.32]
  radius: 6.4
obstacles:
- id: c0
  shape: circle
  position: [35.97, 3.54]
  radius: 2.27
- id: c2
  shape: circle
  position: [6.13, 27.53]
  radius: 4.54
- id: c3
  shape: circle
  position: [14.56, 44.41]
  radius: 5.84
- id: c4
  shape: circle
  position: [39.55, 46.63]
  radius: 5.69
- id: b5
  shape: rect
  min: [75.43, 13.02]
  max: [81.14, 19.88]
- id: c6
  shape: circle
  position: [39.14, 45.3]
  radius: 2.33
- id: b7
  shape: rect
  min: [56.26, 44.88]
  max: [63.1, 52.49]
- id: c8
  shape: circle
  position: [44.78, 57.98]
  radius: 4.45
- id: b9
  shape: rect
  min: [18.6, 31.96]
  max: [32.09, 37.47]
- id: c10
  shape: circle
  position: [78.68, 58.63]
  radius: 5.52
robots:
- id: pusher-0
  position: [31.79, 74.49]
  heading: 2.37
  speed: 0.94
  turn_rate: 0.74
  capabilities: [push]
  capacity: 3.61
  operating_cost: 1.03
  detection_range: 11.88
- id: lifter-1
  position: [47.78, 78.97]
  heading: -2.7
  speed: 0.88
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 5.8
  operating_cost: 1.61
  detection_range: 12.78
- id: gripper-2
  position: [55.7, 94.79]
  heading: 2.97
  speed: 1.58
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.05
  operating_cost: 0.9
  detection_range: 8.33
parts:
- id: p0
  position: [62.17, 56.8]
  radius: 1.59
  weight: 2.72
  effort: 5.24
  capability: push
- id: p1
  position: [82.46, 82.89]
  radius: 1.02
  weight: 2.27
  effort: 6.91
  capability: lift
- id: p2
  position: [96.02, 45.01]
  radius: 1.54
  weight: 3.0
  effort: 4.86
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
