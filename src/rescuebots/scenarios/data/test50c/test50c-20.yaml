name: test50c-20
description: 'generated: graph tree, 4 robots, 12 parts, 10 obstacles, 1 moving'
goal:
  position: [30.23, 66.59]
  radius: 5.5
obstacles:
- id: c0
  shape: circle
  position: [8.15, 37.6]
  radius: 3.4
- id: b1
  shape: rect
  min: [90.47, 44.83]
  max: [93.58, 53.41]
- id: b2
  shape: rect
  min: [41.13, 0.23]
  max: [54.79, 13.39]
- id: c3
  shape: circle
  position: [18.97, 33.72]
  radius: 2.99
- id: b5
  shape: rect
  min: [37.25, 36.44]
  max: [49.89, 44.59]
- id: c6
  shape: circle
  position: [48.3, 44.24]
  radius: 2.62
- id: c7
  shape: circle
  position: [81.04, 68.74]
  radius: 3.93
- id: c8
  shape: circle
  position: [95.42, 76.24]
  radius: 2.11
- id: c9
  shape: circle
  position: [74.44, 73.15]
  radius: 4.55
- id: b10
  shape: rect
  min: [19.59, 13.96]
  max: [29.02, 24.66]
dynamic_obstacles:
- id: d0
  position: [89.73, 88.21]
  radius: 1.54
  speed: 0.43
  heading: -1.48
robots:
- id: allround-0
  position: [43.83, 74.97]
  heading: -0.89
  speed: 0.94
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 2.36
  operating_cost: 2.75
  detection_range: 11.79
- id: gripper-1
  position: [52.13, 63.99]
  heading: -0.11
  speed: 1.47
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.15
  detection_range: 7.62
- id: lifter-2
  position: [13.98, 4.45]
  heading: 3.08
  speed: 0.72
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 4.89
  operating_cost: 2.09
  detection_range: 9.14
- id: pusher-3
  position: [79.44, 24.9]
  heading: 1.1
  speed: 1.03
  turn_rate: 0.48
  capabilities: [push]
  capacity: 2.91
  operating_cost: 1.19
  detection_range: 11.32
parts:
- id: p0
  position: [57.67, 59.12]
  radius: 1.97
  weight: 0.49
  effort: 1.47
  capability: grip
- id: p1
  position: [29.44, 37.78]
  radius: 1.72
  weight: 3.11
  effort: 0.69
  capability: push
- id: p2
  position: [79.04, 31.42]
  radius: 1.02
  weight: 1.99
  effort: 0.51
  capability: grip
- id: p3
  position: [81.46, 55.44]
  radius: 0.62
  weight: 1.04
  effort: 0.64
  capability: grip
- id: p4
  position: [19.34, 88.21]
  radius: 1.11
  weight: 5.31
  effort: 2.16
  capability: lift
- id: p5
  position: [88.56, 66.2]
  radius: 0.99
  weight: 2.05
  effort: 4.48
  capability: push
- id: p6
  position: [37.8, 16.87]
  radius: 1.39
  weight: 2.16
  effort: 1.7
  capability: grip
- id: p7
  position: [75.76, 23.81]
  radius: 0.85
  weight: 2.02
  effort: 1.15
  capability: lift
- id: p8
  position: [55.79, 85.06]
  radius: 1.76
  weight: 1.61
  effort: 1.35
  capability: push
- id: p9
  position: [91.05, 21.07]
  radius: 0.97
  weight: 2.17
  effort: 0.5
  capability: lift
- id: p10
  position: [14.21, 12.63]
  radius: 1.61
  weight: 0.63
  effort: 0.75
  capability: push
- id: p11
  position: [61.28, 53.56]
  radius: 1.54
  weight: 4.19
  effort: 0.65
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
- [p2, p5]
- [p3, p6]
- [p3, p7]
- [p2, p8]
- [p2, p9]
- [p4, p10]
- [p8, p11]
