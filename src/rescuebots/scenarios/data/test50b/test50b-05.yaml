name: test50b-05
description: 'generated: graph none, 6 robots, 8 parts, 7 obstacles, 0 moving'
goal:
  position: [30.58, 43.1]
  radius: 6.88
obstacles:
- id: c0
  shape: circle
  position: [48.66, 92.77]
  radius: 5.09
- id: b1
  shape: rect
  min: [6.31, 11.5]
  max: [13.53, 25.26]
- id: c2
  shape: circle
  position: [77.21, 82.21]
  radius: 3.66
- id: b3
  shape: rect
  min: [38.3, 62.56]
  max: [45.88, 65.82]
- id: c4
  shape: circle
  position: [63.71, 83.71]
  radius: 3.74
- id: b5
  shape: rect
  min: [53.19, 91.1]
  max: [66.99, 94.94]
- id: c6
  shape: circle
  position: [66.9, 57.12]
  radius: 4.02
robots:
- id: allround-0
  position: [3.95, 24.85]
  heading: -2.89
  speed: 0.91
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 3.07
  operating_cost: 3.16
  detection_range: 7.96
- id: allround-1
  position: [83.75, 97.26]
  heading: 2.42
  speed: 0.93
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.98
  operating_cost: 2.85
  detection_range: 6.67
- id: pusher-2
  position: [41.83, 41.66]
  heading: -0.37
  speed: 0.87
  turn_rate: 0.47
  capabilities: [push]
  capacity: 4.0
  operating_cost: 0.86
  detection_range: 11.99
- id: pusher-3
  position: [15.45, 49.58]
  heading: 2.53
  speed: 0.85
  turn_rate: 0.49
  capabilities: [push]
  capacity: 2.04
  operating_cost: 0.81
  detection_range: 12.09
- id: gripper-4
  position: [73.42, 13.32]
  heading: 0.16
  speed: 1.15
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.68
  operating_cost: 1.02
  detection_range: 12.99
- id: lifter-5
  position: [63.83, 39.42]
  heading: 0.35
  speed: 0.71
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 4.31
  operating_cost: 2.39
  detection_range: 10.99
parts:
- id: p0
  position: [82.32, 25.91]
  radius: 0.76
  weight: 6.49
  effort: 0.66
  capability: push
- id: p1
  position: [86.2, 74.87]
  radius: 1.45
  weight: 0.97
  effort: 8.4
  capability: grip
- id: p2
  position: [79.45, 44.57]
  radius: 1.98
  weight: 0.58
  effort: 17.19
  capability: grip
- id: p3
  position: [32.12, 7.19]
  radius: 1.72
  weight: 1.77
  effort: 1.52
  capability: lift
- id: p4
  position: [25.2, 20.09]
  radius: 1.78
  weight: 5.16
  effort: 0.85
  capability: push
- id: p5
  position: [6.65, 97.4]
  radius: 0.9
  weight: 0.76
  effort: 14.72
  capability: lift
- id: p6
  position: [77.73, 28.47]
  radius: 0.53
  weight: 5.74
  effort: 1.24
  capability: push
- id: p7
  position: [42.75, 70.38]
  radius: 0.92
  weight: 8.17
  effort: 1.44
  capability: push
