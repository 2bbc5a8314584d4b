name: test50b-43
description: 'generated: graph chain, 5 robots, 6 parts, 8 obstacles, 0 moving'
goal:
  position: [69.73, 47.38]
  radius: 7.6
obstacles:
- id: b1
  shape: rect
  min: [15.73, 92.85]
  max: [22.84, 98.52]
- id: b2
  shape: rect
  min: [48.86, 66.02]
  max: [52.54, 73.83]
- id: c3
  shape: circle
  position: [75.58, 82.08]
  radius: 2.65
- id: c4
  shape: circle
  position: [4.36, 39.83]
  radius: 3.01
- id: b5
  shape: rect
  min: [3.11, 43.97]
  max: [15.22, 48.08]
- id: b6
  shape: rect
  min: [7.7, 88.0]
  max: [12.42, 97.31]
- id: b7
  shape: rect
  min: [75.17, 60.01]
  max: [88.34, 67.07]
- id: b8
  shape: rect
  min: [0.3, 65.46]
  max: [13.98, 69.86]
robots:
- id: pusher-0
  position: [36.56, 55.83]
  heading: -1.52
  speed: 0.97
  turn_rate: 0.69
  capabilities: [push]
  capacity: 3.53
  operating_cost: 1.05
  detection_range: 13.11
- id: lifter-1
  position: [45.35, 35.64]
  heading: 0.38
  speed: 0.78
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 5.28
  operating_cost: 1.94
  detection_range: 7.09
- id: allround-2
  position: [67.73, 27.98]
  heading: 2.59
  speed: 1.12
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.16
  operating_cost: 3.56
  detection_range: 8.29
- id: pusher-3
  position: [43.4, 26.91]
  heading: 0.3
  speed: 0.8
  turn_rate: 0.62
  capabilities: [push]
  capacity: 2.62
  operating_cost: 1.1
  detection_range: 13.51
- id: gripper-4
  position: [53.08, 82.73]
  heading: 1.28
  speed: 1.41
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.38
  operating_cost: 1.08
  detection_range: 13.22
parts:
- id: p0
  position: [7.21, 27.52]
  radius: 0.88
  weight: 1.01
  effort: 0.51
  capability: lift
- id: p1
  position: [83.44, 84.05]
  radius: 0.96
  weight: 2.7
  effort: 4.54
  capability: lift
- id: p2
  position: [87.24, 23.3]
  radius: 0.94
  weight: 7.2
  effort: 1.85
  capability: lift
- id: p3
  position: [35.33, 59.33]
  radius: 0.53
  weight: 2.92
  effort: 1.84
  capability: grip
- id: p4
  position: [86.36, 93.53]
  radius: 1.71
  weight: 0.74
  effort: 0.78
  capability: grip
- id: p5
  position: [40.7, 56.59]
  radius: 1.26
  weight: 2.13
  effort: 0.52
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
