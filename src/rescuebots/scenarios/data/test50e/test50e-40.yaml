name: test50e-40
description: 'generated: graph random, 7 robots, 12 parts, 12 obstacles, 2 moving'
goal:
  position: [48.16, 60.7]
  radius: 7.38
obstacles:
- id: u-base
  shape: rect
  min: [60.97, 62.99]
  max: [88.67, 64.49]
- id: u-left
  shape: rect
  min: [59.47, 35.29]
  max: [60.97, 64.49]
- id: u-right
  shape: rect
  min: [88.67, 35.29]
  max: [90.17, 64.49]
- id: b0
  shape: rect
  min: [11.63, 3.14]
  max: [20.41, 6.11]
- id: c1
  shape: circle
  position: [22.63, 53.64]
  radius: 5.15
- id: b2
  shape: rect
  min: [93.24, 23.44]
  max: [97.24, 31.75]
- id: c3
  shape: circle
  position: [40.85, 28.73]
  radius: 5.75
- id: c4
  shape: circle
  position: [7.94, 24.82]
  radius: 3.95
- id: b5
  shape: rect
  min: [77.95, 22.63]
  max: [83.04, 36.08]
- id: c6
  shape: circle
  position: [9.37, 62.4]
  radius: 4.36
- id: b7
  shape: rect
  min: [90.46, 83.68]
  max: [97.54, 95.34]
- id: b8
  shape: rect
  min: [11.17, 58.4]
  max: [14.98, 65.56]
dynamic_obstacles:
- id: d0
  position: [38.95, 85.26]
  radius: 1.13
  speed: 0.74
  heading: 2.12
  motion: random_walk
- id: d1
  position: [49.33, 90.88]
  radius: 1.69
  speed: 0.57
  heading: -3.06
robots:
- id: allround-0
  position: [29.98, 63.73]
  heading: -2.63
  speed: 1.07
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.89
  operating_cost: 3.26
  detection_range: 12.2
- id: lifter-1
  position: [52.6, 13.51]
  heading: 0.44
  speed: 0.62
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 4.5
  operating_cost: 1.61
  detection_range: 7.33
- id: lifter-2
  position: [19.71, 28.3]
  heading: 2.94
  speed: 0.8
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 5.23
  operating_cost: 2.39
  detection_range: 10.96
- id: gripper-3
  position: [7.58, 70.39]
  heading: 2.99
  speed: 1.15
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.97
  operating_cost: 1.11
  detection_range: 8.84
- id: pusher-4
  position: [75.98, 34.93]
  heading: -1.78
  speed: 0.93
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.6
  operating_cost: 1.05
  detection_range: 6.99
- id: allround-5
  position: [2.61, 55.25]
  heading: -0.05
  speed: 0.88
  turn_rate: 0.78
  capabilities: [push, grip, lift]
  capacity: 3.31
  operating_cost: 3.16
  detection_range: 9.21
- id: allround-6
  position: [17.17, 76.44]
  heading: 2.16
  speed: 0.94
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 2.87
  operating_cost: 3.02
  detection_range: 7.4
parts:
- id: p0
  position: [81.94, 15.26]
  radius: 0.51
  weight: 3.82
  effort: 1.71
  capability: grip
- id: p1
  position: [71.64, 42.42]
  radius: 1.4
  weight: 1.75
  effort: 0.62
  capability: grip
- id: p2
  position: [53.27, 42.03]
  radius: 1.33
  weight: 4.91
  effort: 1.55
  capability: push
- id: p3
  position: [67.94, 78.55]
  radius: 1.03
  weight: 2.08
  effort: 0.78
  capability: grip
- id: p4
  position: [78.73, 39.83]
  radius: 1.7
  weight: 1.89
  effort: 1.75
  capability: grip
- id: p5
  position: [58.83, 15.16]
  radius: 1.27
  weight: 2.93
  effort: 0.82
  capability: grip
- id: p6
  position: [28.17, 22.96]
  radius: 1.78
  weight: 6.76
  effort: 2.0
  capability: push
- id: p7
  position: [19.58, 65.05]
  radius: 1.41
  weight: 4.75
  effort: 2.47
  capability: lift
- id: p8
  position: [37.01, 92.18]
  radius: 1.24
  weight: 4.41
  effort: 3.05
  capability: push
- id: p9
  position: [94.9, 45.79]
  radius: 0.95
  weight: 2.01
  effort: 0.96
  capability: grip
- id: p10
  position: [20.65, 69.96]
  radius: 0.91
  weight: 0.82
  effort: 1.16
  capability: grip
- id: p11
  position: [59.54, 84.44]
  radius: 0.97
  weight: 7.13
  effort: 0.79
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p1, p4]
- [p1, p5]
- [p2, p6]
- [p1, p7]
- [p3, p8]
- [p3, p9]
- [p8, p10]
- [p7, p11]
- [p2, p8]
- [p1, p11]
- [p6, p1]
- [p5, p9]
- [p0, p9]
