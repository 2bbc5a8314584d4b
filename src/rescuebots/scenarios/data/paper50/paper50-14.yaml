name: paper50-14
description: 'generated: graph tree, 7 robots, 7 parts, 2 obstacles, 0 moving'
goal:
  position: [38.73, 64.68]
  radius: 6.97
obstacles:
- id: b0
  shape: rect
  min: [85.85, 30.9]
  max: [94.15, 40.41]
- id: b1
  shape: rect
  min: [82.75, 15.25]
  max: [85.04, 17.37]
robots:
- id: allround-0
  position: [29.36, 47.71]
  heading: 0.6
  speed: 1.18
  turn_rate: 0.76
  capabilities: [push, grip, lift]
  capacity: 3.47
  operating_cost: 2.77
  detection_range: 8.4
- id: gripper-1
  position: [13.15, 91.79]
  heading: 2.27
  speed: 1.04
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.01
  operating_cost: 0.88
  detection_range: 13.95
- id: allround-2
  position: [47.15, 41.17]
  heading: 1.75
  speed: 1.16
  turn_rate: 0.79
  capabilities: [push, grip, lift]
  capacity: 2.19
  operating_cost: 3.56
  detection_range: 12.2
- id: pusher-3
  position: [23.12, 86.86]
  heading: 2.52
  speed: 1.15
  turn_rate: 0.63
  capabilities: [push]
  capacity: 3.72
  operating_cost: 0.82
  detection_range: 12.71
- id: lifter-4
  position: [7.08, 11.11]
  heading: -1.62
  speed: 0.61
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 4.31
  operating_cost: 1.7
  detection_range: 9.46
- id: pusher-5
  position: [57.46, 2.42]
  heading: -0.71
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.05
  operating_cost: 1.0
  detection_range: 12.3
- id: pusher-6
  position: [42.6, 49.65]
  heading: -2.01
  speed: 1.27
  turn_rate: 0.33
  capabilities: [push]
  capacity: 3.43
  operating_cost: 1.09
  detection_range: 11.37
parts:
- id: p0
  position: [44.44, 43.54]
  radius: 1.25
  weight: 0.93
  effort: 13.36
  capability: lift
- id: p1
  position: [90.64, 24.42]
  radius: 1.32
  weight: 2.03
  effort: 1.67
  capability: lift
- id: p2
  position: [46.42, 81.07]
  radius: 1.38
  weight: 2.08
  effort: 1.42
  capability: lift
- id: p3
  position: [85.4, 10.43]
  radius: 1.88
  weight: 3.61
  effort: 1.69
  capability: push
- id: p4
  position: [75.66, 37.09]
  radius: 0.97
  weight: 3.22
  effort: 0.7
  capability: push
- id: p5
  position: [11.82, 76.72]
  radius: 0.5
  weight: 2.96
  effort: 1.98
  capability: lift
- id: p6
  position: [53.69, 51.16]
  radius: 1.23
  weight: 3.24
  effort: 0.56
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p1, p4]
- [p0, p5]
- [p3, p6]
