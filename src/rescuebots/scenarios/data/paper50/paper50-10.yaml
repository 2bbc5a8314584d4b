name: paper50-10
description: 'generated: graph random, 8 robots, 11 parts, 6 obstacles, 3 moving'
goal:
  position: [37.93, 64.99]
  radius: 5.88
obstacles:
- id: c0
  shape: circle
  position: [37.28, 50.71]
  radius: 3.5
- id: c1
  shape: circle
  position: [13.72, 83.25]
  radius: 5.82
- id: b2
  shape: rect
  min: [34.52, 7.5]
  max: [40.71, 18.13]
- id: b3
  shape: rect
  min: [2.13, 38.83]
  max: [7.55, 41.07]
- id: c4
  shape: circle
  position: [33.55, 4.33]
  radius: 3.81
- id: b5
  shape: rect
  min: [25.09, 21.8]
  max: [27.13, 25.86]
dynamic_obstacles:
- id: d0
  position: [30.69, 59.46]
  radius: 2.29
  speed: 0.77
  heading: -1.87
  motion: random_walk
- id: d1
  position: [12.05, 22.94]
  radius: 1.9
  speed: 0.59
  heading: 2.24
  motion: random_walk
- id: d2
  position: [21.56, 37.45]
  radius: 1.94
  speed: 0.3
  heading: 2.11
  motion: random_walk
robots:
- id: pusher-0
  position: [55.91, 96.77]
  heading: 2.03
  speed: 0.95
  turn_rate: 0.78
  capabilities: [push]
  capacity: 2.18
  operating_cost: 1.14
  detection_range: 6.01
- id: allround-1
  position: [60.14, 15.17]
  heading: 1.97
  speed: 0.88
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.09
  operating_cost: 3.17
  detection_range: 6.78
- id: gripper-2
  position: [78.67, 47.43]
  heading: -1.03
  speed: 1.03
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 1.19
  detection_range: 12.79
- id: lifter-3
  position: [57.12, 72.89]
  heading: -0.87
  speed: 0.78
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 4.98
  operating_cost: 1.87
  detection_range: 11.5
- id: allround-4
  position: [28.77, 52.26]
  heading: -2.29
  speed: 1.07
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.65
  operating_cost: 3.4
  detection_range: 11.37
- id: lifter-5
  position: [98.05, 17.67]
  heading: 1.9
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 5.2
  operating_cost: 1.89
  detection_range: 13.62
- id: lifter-6
  position: [49.27, 15.7]
  heading: -0.21
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 3.64
  operating_cost: 1.74
  detection_range: 7.5
- id: gripper-7
  position: [28.33, 15.76]
  heading: 0.04
  speed: 1.56
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 0.85
  detection_range: 6.12
parts:
- id: p0
  position: [25.79, 37.9]
  radius: 0.82
  weight: 4.78
  effort: 1.67
  capability: lift
- id: p1
  position: [55.05, 26.13]
  radius: 1.46
  weight: 3.3
  effort: 1.67
  capability: lift
- id: p2
  position: [87.38, 38.46]
  radius: 0.51
  weight: 2.63
  effort: 5.4
  capability: lift
- id: p3
  position: [47.48, 49.47]
  radius: 0.67
  weight: 3.89
  effort: 1.3
  capability: grip
- id: p4
  position: [56.23, 45.14]
  radius: 0.79
  weight: 6.81
  effort: 1.88
  capability: push
- id: p5
  position: [68.05, 87.83]
  radius: 1.18
  weight: 1.26
  effort: 0.94
  capability: grip
- id: p6
  position: [77.99, 51.29]
  radius: 1.77
  weight: 1.42
  effort: 0.94
  capability: grip
- id: p7
  position: [87.14, 86.3]
  radius: 1.31
  weight: 3.7
  effort: 1.04
  capability: lift
- id: p8
  position: [15.52, 62.59]
  radius: 1.08
  weight: 3.45
  effort: 0.99
  capability: push
- id: p9
  position: [45.64, 15.15]
  radius: 0.73
  weight: 5.66
  effort: 0.92
  capability: push
- id: p10
  position: [68.34, 21.89]
  radius: 1.63
  weight: 8.69
  effort: 1.22
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
- [p4, p5]
- [p4, p6]
- [p0, p7]
- [p3, p8]
- [p8, p9]
- [p0, p10]
- [p5, p8]
- [p7, p1]
- [p7, p4]
- [p7, p6]
