name: test50b-49
description: 'generated: graph chain, 8 robots, 5 parts, 8 obstacles, 0 moving'
goal:
  position: [62.9, 52.55]
  radius: 6.08
obstacles:
- id: c0
  shape: circle
  position: [79.63, 91.81]
  radius: 3.4
- id: c1
  shape: circle
  position: [28.0, 23.74]
  radius: 3.91
- id: c2
  shape: circle
  position: [80.5, 28.32]
  radius: 4.75
- id: c3
  shape: circle
  position: [78.49, 17.98]
  radius: 5.25
- id: b4
  shape: rect
  min: [70.32, 16.58]
  max: [82.75, 24.54]
- id: b5
  shape: rect
  min: [21.37, 29.69]
  max: [28.83, 36.93]
- id: c6
  shape: circle
  position: [31.14, 45.57]
  radius: 2.97
- id: c7
  shape: circle
  position: [97.13, 26.33]
  radius: 2.13
robots:
- id: gripper-0
  position: [71.46, 56.06]
  heading: 2.19
  speed: 1.14
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.51
  operating_cost: 1.01
  detection_range: 8.86
- id: gripper-1
  position: [30.28, 9.51]
  heading: 2.51
  speed: 1.14
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.57
  operating_cost: 0.96
  detection_range: 9.82
- id: pusher-2
  position: [34.68, 78.19]
  heading: 2.53
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.07
  operating_cost: 0.89
  detection_range: 13.35
- id: lifter-3
  position: [1.59, 85.55]
  heading: -1.02
  speed: 0.65
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 4.22
  operating_cost: 2.09
  detection_range: 12.76
- id: gripper-4
  position: [71.5, 86.01]
  heading: -2.67
  speed: 1.45
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 0.94
  detection_range: 8.16
- id: allround-5
  position: [8.43, 78.77]
  heading: -2.56
  speed: 1.07
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 2.72
  operating_cost: 2.82
  detection_range: 8.45
- id: pusher-6
  position: [66.14, 12.24]
  heading: -0.34
  speed: 1.23
  turn_rate: 0.34
  capabilities: [push]
  capacity: 3.49
  operating_cost: 0.83
  detection_range: 8.77
- id: gripper-7
  position: [10.67, 21.42]
  heading: -2.93
  speed: 1.36
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.53
  operating_cost: 1.15
  detection_range: 10.06
parts:
- id: p0
  position: [50.75, 30.9]
  radius: 0.69
  weight: 0.31
  effort: 0.8
  capability: lift
- id: p1
  position: [12.51, 9.8]
  radius: 1.13
  weight: 3.83
  effort: 1.69
  capability: push
- id: p2
  position: [60.87, 13.02]
  radius: 1.81
  weight: 2.32
  effort: 4.21
  capability: push
- id: p3
  position: [37.71, 44.73]
  radius: 0.54
  weight: 1.57
  effort: 6.56
  capability: push
- id: p4
  position: [96.82, 48.71]
  radius: 1.46
  weight: 1.21
  effort: 1.83
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
