name: test50c-16
description: 'generated: graph random, 6 robots, 12 parts, 1 obstacles, 0 moving'
goal:
  position: [63.05, 38.42]
  radius: 5.67
obstacles:
- id: c0
  shape: circle
  position: [75.03, 18.07]
  radius: 5.42
robots:
- id: gripper-0
  position: [37.48, 70.83]
  heading: 2.02
  speed: 1.23
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.53
  operating_cost: 1.16
  detection_range: 12.55
- id: lifter-1
  position: [16.09, 92.02]
  heading: -1.99
  speed: 0.99
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 3.13
  operating_cost: 2.13
  detection_range: 8.24
- id: allround-2
  position: [44.91, 44.23]
  heading: -2.76
  speed: 0.84
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 3.45
  operating_cost: 3.59
  detection_range: 12.17
- id: gripper-3
  position: [86.94, 3.73]
  heading: 0.83
  speed: 1.23
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 0.87
  detection_range: 8.15
- id: pusher-4
  position: [79.24, 70.47]
  heading: -1.32
  speed: 0.83
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.61
  operating_cost: 1.19
  detection_range: 12.99
- id: lifter-5
  position: [66.22, 47.83]
  heading: -2.48
  speed: 0.65
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 4.26
  operating_cost: 2.35
  detection_range: 12.07
parts:
- id: p0
  position: [76.19, 39.15]
  radius: 1.01
  weight: 6.64
  effort: 1.09
  capability: push
- id: p1
  position: [18.79, 25.57]
  radius: 1.27
  weight: 2.33
  effort: 0.68
  capability: lift
- id: p2
  position: [63.48, 85.49]
  radius: 1.52
  weight: 7.13
  effort: 1.59
  capability: lift
- id: p3
  position: [37.53, 34.81]
  radius: 1.6
  weight: 3.16
  effort: 3.78
  capability: lift
- id: p4
  position: [11.52, 43.95]
  radius: 0.51
  weight: 2.7
  effort: 0.54
  capability: lift
- id: p5
  position: [51.85, 71.14]
  radius: 1.7
  weight: 6.26
  effort: 1.73
  capability: push
- id: p6
  position: [27.41, 47.9]
  radius: 0.76
  weight: 0.97
  effort: 0.77
  capability: grip
- id: p7
  position: [81.47, 80.66]
  radius: 0.78
  weight: 2.51
  effort: 1.96
  capability: grip
- id: p8
  position: [35.63, 66.24]
  radius: 1.92
  weight: 2.45
  effort: 1.84
  capability: grip
- id: p9
  position: [10.08, 69.32]
  radius: 0.94
  weight: 4.38
  effort: 1.4
  capability: grip
- id: p10
  position: [6.81, 51.87]
  radius: 1.52
  weight: 5.44
  effort: 0.59
  capability: lift
- id: p11
  position: [3.71, 73.33]
  radius: 1.05
  weight: 6.56
  effort: 1.61
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p0, p5]
- [p1, p6]
- [p2, p7]
- [p6, p8]
- [p8, p9]
- [p7, p10]
- [p3, p11]
- [p9, p5]
- [p0, p4]
- [p1, p5]
- [p9, p10]
- [p7, p6]
