name: test50-25
description: 'generated: graph chain, 4 robots, 11 parts, 4 obstacles, 0 moving'
goal:
  position: [67.82, 52.2]
  radius: 7.22
obstacles:
- id: c0
  shape: circle
  position: [40.96, 19.64]
  radius: 5.9
- id: b1
  shape: rect
  min: [15.72, 45.15]
  max: [24.84, 58.93]
- id: b2
  shape: rect
  min: [66.45, 80.05]
  max: [72.87, 88.67]
- id: c3
  shape: circle
  position: [54.57, 78.92]
  radius: 4.05
robots:
- id: lifter-0
  position: [83.71, 38.52]
  heading: -1.5
  speed: 0.8
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 3.59
  operating_cost: 2.08
  detection_range: 13.51
- id: allround-1
  position: [45.89, 35.04]
  heading: -0.49
  speed: 1.19
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 3.35
  operating_cost: 3.0
  detection_range: 12.85
- id: pusher-2
  position: [54.26, 47.06]
  heading: 1.5
  speed: 1.3
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.93
  operating_cost: 0.99
  detection_range: 6.29
- id: gripper-3
  position: [93.66, 94.46]
  heading: -1.52
  speed: 1.06
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.92
  operating_cost: 1.09
  detection_range: 7.2
parts:
- id: p0
  position: [24.91, 80.86]
  radius: 1.24
  weight: 6.39
  effort: 1.78
  capability: push
- id: p1
  position: [59.4, 28.52]
  radius: 1.41
  weight: 3.55
  effort: 1.44
  capability: lift
- id: p2
  position: [22.37, 26.62]
  radius: 0.74
  weight: 3.44
  effort: 3.04
  capability: push
- id: p3
  position: [35.21, 11.49]
  radius: 1.76
  weight: 3.43
  effort: 1.54
  capability: push
- id: p4
  position: [57.8, 10.14]
  radius: 1.48
  weight: 2.6
  effort: 2.97
  capability: grip
- id: p5
  position: [85.16, 84.32]
  radius: 0.98
  weight: 4.35
  effort: 1.34
  capability: grip
- id: p6
  position: [52.18, 10.97]
  radius: 1.04
  weight: 2.94
  effort: 1.9
  capability: lift
- id: p7
  position: [57.08, 94.96]
  radius: 0.59
  weight: 3.42
  effort: 2.84
  capability: lift
- id: p8
  position: [80.45, 38.94]
  radius: 1.19
  weight: 3.04
  effort: 0.67
  capability: lift
- id: p9
  position: [49.36, 92.58]
  radius: 1.17
  weight: 6.08
  effort: 0.96
  capability: push
- id: p10
  position: [11.07, 81.29]
  radius: 0.97
  weight: 1.07
  effort: 1.31
  capability: grip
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
