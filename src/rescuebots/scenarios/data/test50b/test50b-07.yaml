name: test50b-07
description: 'generated: graph chain, 5 robots, 10 parts, 7 obstacles, 2 moving'
goal:
  position: [59.64, 33.11]
  radius: 7.69
obstacles:
- id: b1
  shape: rect
  min: [54.41, 5.2]
  max: [65.95, 9.84]
- id: c2
  shape: circle
  position: [84.02, 3.25]
  radius: 2.53
- id: b3
  shape: rect
  min: [9.04, 9.74]
  max: [12.15, 18.86]
- id: b4
  shape: rect
  min: [81.37, 64.59]
  max: [90.61, 70.85]
- id: c6
  shape: circle
  position: [92.29, 51.29]
  radius: 5.44
- id: b7
  shape: rect
  min: [57.55, 52.1]
  max: [61.6, 61.88]
- id: c9
  shape: circle
  position: [23.63, 26.51]
  radius: 3.05
dynamic_obstacles:
- id: d0
  position: [71.23, 14.84]
  radius: 1.87
  speed: 0.51
  heading: -0.29
  motion: random_walk
- id: d1
  position: [33.42, 41.6]
  radius: 1.49
  speed: 0.28
  heading: 0.25
  motion: random_walk
robots:
- id: pusher-0
  position: [77.87, 85.39]
  heading: 1.72
  speed: 0.96
  capabilities: [push]
  capacity: 2.21
  operating_cost: 0.97
  detection_range: 11.76
- id: allround-1
  position: [29.19, 30.96]
  heading: 1.15
  speed: 0.94
  turn_rate: 0.8
  capabilities: [push, grip, lift]
  capacity: 2.58
  operating_cost: 3.3
  detection_range: 9.29
- id: lifter-2
  position: [83.07, 16.41]
  heading: 2.2
  speed: 0.75
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 4.84
  operating_cost: 1.81
  detection_range: 12.82
- id: pusher-3
  position: [91.55, 39.37]
  heading: 2.61
  speed: 0.97
  turn_rate: 0.42
  capabilities: [push]
  capacity: 3.89
  operating_cost: 1.18
  detection_range: 12.61
- id: gripper-4
  position: [55.09, 71.98]
  heading: 1.81
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.3
  operating_cost: 1.01
  detection_range: 6.33
parts:
- id: p0
  position: [45.29, 53.29]
  radius: 0.91
  weight: 4.0
  effort: 1.14
  capability: lift
- id: p1
  position: [73.58, 81.5]
  radius: 1.61
  weight: 1.61
  effort: 1.26
  capability: push
- id: p2
  position: [32.83, 24.46]
  radius: 1.18
  weight: 2.11
  effort: 1.61
  capability: grip
- id: p3
  position: [89.64, 19.46]
  radius: 0.58
  weight: 6.81
  effort: 1.58
  capability: lift
- id: p4
  position: [11.88, 4.53]
  radius: 0.75
  weight: 4.76
  effort: 0.83
  capability: lift
- id: p5
  position: [23.37, 75.08]
  radius: 0.83
  weight: 6.07
  effort: 1.51
  capability: push
- id: p6
  position: [30.41, 82.71]
  radius: 0.98
  weight: 3.08
  effort: 0.73
  capability: grip
- id: p7
  position: [77.29, 75.29]
  radius: 0.65
  weight: 2.56
  effort: 2.19
  capability: grip
- id: p8
  position: [69.68, 52.22]
  radius: 1.96
  weight: 8.56
  effort: 1.78
  capability: push
- id: p9
  position: [82.57, 21.75]
  radius: 1.73
  weight: 1.72
  effort: 6.79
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
