name: paper50-19
description: 'generated: graph chain, 10 robots, 11 parts, 1 obstacles, 0 moving'
goal:
  position: [65.43, 64.29]
  radius: 6.25
obstacles:
- id: b0
  shape: rect
  min: [55.13, 87.47]
  max: [69.1, 97.05]
robots:
- id: allround-0
  position: [63.82, 1.56]
  heading: -2.98
  speed: 1.12
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.1
  operating_cost: 3.42
  detection_range: 10.88
- id: allround-1
  position: [50.03, 95.85]
  heading: 2.12
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.92
  operating_cost: 3.04
  detection_range: 8.93
- id: pusher-2
  position: [22.01, 10.09]
  heading: -1.77
  speed: 1.28
  turn_rate: 0.3
  capabilities: [push]
  capacity: 3.4
  operating_cost: 1.08
  detection_range: 7.1
- id: gripper-3
  position: [87.12, 29.01]
  heading: 1.86
  speed: 1.44
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.31
  operating_cost: 1.14
  detection_range: 12.37
- id: allround-4
  position: [15.17, 69.93]
  heading: -1.77
  speed: 0.84
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.31
  operating_cost: 2.98
  detection_range: 10.4
- id: allround-5
  position: [27.34, 61.74]
  heading: -1.34
  speed: 0.96
  turn_rate: 0.78
  capabilities: [push, grip, lift]
  capacity: 3.06
  operating_cost: 2.66
  detection_range: 13.05
- id: allround-6
  position: [52.06, 76.09]
  heading: 3.13
  speed: 1.15
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 3.37
  operating_cost: 3.08
  detection_range: 7.84
- id: pusher-7
  position: [8.36, 63.87]
  heading: -1.17
  speed: 1.22
  turn_rate: 0.54
  capabilities: [push]
  capacity: 2.53
  operating_cost: 0.95
  detection_range: 6.43
- id: lifter-8
  position: [8.02, 55.9]
  heading: 0.09
  speed: 0.72
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 5.36
  operating_cost: 2.15
  detection_range: 10.31
- id: gripper-9
  position: [71.03, 32.37]
  heading: -1.79
  speed: 1.14
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.0
  detection_range: 13.87
parts:
- id: p0
  position: [79.64, 56.37]
  radius: 1.77
  weight: 3.42
  effort: 1.79
  capability: lift
- id: p1
  position: [9.57, 21.35]
  radius: 1.48
  weight: 2.56
  effort: 1.45
  capability: push
- id: p2
  position: [68.98, 4.48]
  radius: 1.47
  weight: 1.64
  effort: 1.49
  capability: grip
- id: p3
  position: [16.76, 65.87]
  radius: 1.06
  weight: 3.99
  effort: 1.79
  capability: grip
- id: p4
  position: [26.97, 78.26]
  radius: 0.98
  weight: 0.59
  effort: 0.96
  capability: push
- id: p5
  position: [5.39, 81.48]
  radius: 0.63
  weight: 6.55
  effort: 0.83
  capability: lift
- id: p6
  position: [7.48, 11.57]
  radius: 0.61
  weight: 1.93
  effort: 0.82
  capability: grip
- id: p7
  position: [88.92, 58.63]
  radius: 1.75
  weight: 2.85
  effort: 1.05
  capability: lift
- id: p8
  position: [34.8, 59.59]
  radius: 0.85
  weight: 4.97
  effort: 1.43
  capability: lift
- id: p9
  position: [45.61, 9.96]
  radius: 1.58
  weight: 5.05
  effort: 0.58
  capability: lift
- id: p10
  position: [2.98, 79.63]
  radius: 0.89
  weight: 5.26
  effort: 1.34
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
- [p9, p10]
