name: test50c-26
description: 'generated: graph tree, 4 robots, 7 parts, 6 obstacles, 0 moving'
goal:
  position: [62.97, 64.7]
  radius: 6.2
obstacles:
- id: b0
  shape: rect
  min: [19.95, 30.35]
  max: [33.15, 41.58]
- id: c1
  shape: circle
  position: [20.98, 55.98]
  radius: 3.89
- id: b2
  shape: rect
  min: [69.96, 34.07]
  max: [81.1, 36.66]
- id: c3
  shape: circle
  position: [94.24, 60.35]
  radius: 4.24
- id: c4
  shape: circle
  position: [90.77, 69.0]
  radius: 4.55
- id: b5
  shape: rect
  min: [39.07, 84.43]
  max: [45.95, 92.38]
robots:
- id: lifter-0
  position: [10.44, 12.56]
  heading: -1.65
  speed: 0.96
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 5.81
  operating_cost: 2.33
  detection_range: 13.18
- id: pusher-1
  position: [18.23, 87.7]
  heading: 2.41
  speed: 0.81
  turn_rate: 0.74
  capabilities: [push]
  capacity: 3.29
  operating_cost: 1.05
  detection_range: 6.06
- id: gripper-2
  position: [91.46, 12.69]
  heading: -2.86
  speed: 1.17
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 0.9
  detection_range: 7.9
- id: allround-3
  position: [32.67, 25.31]
  heading: -2.64
  speed: 0.94
  turn_rate: 0.38
  capabilities: [push, grip, lift]
  capacity: 3.4
  operating_cost: 3.11
  detection_range: 6.22
parts:
- id: p0
  position: [82.22, 6.78]
  radius: 1.17
  weight: 2.64
  effort: 1.43
  capability: grip
- id: p1
  position: [94.98, 83.11]
  radius: 1.85
  weight: 4.72
  effort: 3.71
  capability: lift
- id: p2
  position: [96.06, 97.52]
  radius: 0.96
  weight: 3.64
  effort: 1.24
  capability: grip
- id: p3
  position: [28.72, 92.16]
  radius: 1.99
  weight: 4.51
  effort: 1.16
  capability: grip
- id: p4
  position: [11.3, 73.71]
  radius: 1.94
  weight: 1.37
  effort: 1.06
  capability: grip
- id: p5
  position: [79.11, 66.14]
  radius: 1.17
  weight: 3.86
  effort: 2.13
  capability: grip
- id: p6
  position: [65.47, 96.68]
  radius: 0.97
  weight: 5.73
  effort: 0.6
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p0, p4]
- [p4, p5]
- [p2, p6]
