name: paper50-27
description: 'generated: graph star, 6 robots, 12 parts, 3 obstacles, 1 moving'
goal:
  position: [40.83, 31.2]
  radius: 5.86
obstacles:
- id: c1
  shape: circle
  position: [24.98, 63.39]
  radius: 4.58
- id: c2
  shape: circle
  position: [18.95, 65.7]
  radius: 3.89
- id: c3
  shape: circle
  position: [85.9, 92.44]
  radius: 5.17
dynamic_obstacles:
- id: d0
  position: [35.53, 25.21]
  radius: 2.1
  speed: 0.42
  heading: 2.03
robots:
- id: lifter-0
  position: [62.41, 72.92]
  heading: -1.58
  speed: 0.98
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 3.56
  operating_cost: 2.18
  detection_range: 6.59
- id: allround-1
  position: [77.34, 91.55]
  heading: -0.84
  speed: 0.97
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 3.35
  operating_cost: 2.64
  detection_range: 11.33
- id: pusher-2
  position: [34.58, 49.18]
  heading: 3.05
  speed: 0.8
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.79
  operating_cost: 1.13
  detection_range: 13.74
- id: allround-3
  position: [6.01, 44.16]
  heading: -2.53
  speed: 1.13
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 2.94
  operating_cost: 3.4
  detection_range: 8.3
- id: gripper-4
  position: [5.45, 98.12]
  heading: -2.94
  speed: 1.28
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.03
  detection_range: 12.35
- id: gripper-5
  position: [68.47, 98.38]
  heading: 1.4
  speed: 1.05
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.11
  operating_cost: 1.09
  detection_range: 13.58
parts:
- id: p0
  position: [24.77, 32.9]
  radius: 1.91
  weight: 2.45
  effort: 1.88
  capability: grip
- id: p1
  position: [78.12, 23.27]
  radius: 1.09
  weight: 1.83
  effort: 1.33
  capability: lift
- id: p2
  position: [14.52, 58.83]
  radius: 1.76
  weight: 0.76
  effort: 1.99
  capability: push
- id: p3
  position: [47.49, 72.46]
  radius: 1.34
  weight: 5.54
  effort: 1.77
  capability: push
- id: p4
  position: [68.54, 6.46]
  radius: 0.72
  weight: 1.14
  effort: 0.78
  capability: grip
- id: p5
  position: [65.94, 69.79]
  radius: 1.3
  weight: 3.12
  effort: 0.66
  capability: grip
- id: p6
  position: [74.62, 15.85]
  radius: 0.85
  weight: 4.08
  effort: 1.31
  capability: grip
- id: p7
  position: [65.76, 93.9]
  radius: 1.95
  weight: 3.18
  effort: 0.51
  capability: grip
- id: p8
  position: [50.38, 96.94]
  radius: 0.86
  weight: 1.3
  effort: 1.79
  capability: push
- id: p9
  position: [4.51, 29.38]
  radius: 1.73
  weight: 1.03
  effort: 1.19
  capability: push
- id: p10
  position: [45.55, 5.51]
  radius: 1.48
  weight: 2.78
  effort: 0.96
  capability: grip
- id: p11
  position: [69.88, 13.75]
  radius: 0.66
  weight: 0.61
  effort: 1.65
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
- [p0, p11]
