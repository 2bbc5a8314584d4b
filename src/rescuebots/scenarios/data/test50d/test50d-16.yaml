name: test50d-16
description: 'generated: graph random, 4 robots, 9 parts, 2 obstacles, 1 moving'
goal:
  position: [36.57, 38.53]
  radius: 7.34
obstacles:
- id: b0
  shape: rect
  min: [51.55, 11.33]
  max: [58.39, 14.92]
- id: b1
  shape: rect
  min: [7.95, 55.1]
  max: [16.81, 58.67]
dynamic_obstacles:
- id: d0
  position: [4.14, 17.92]
  radius: 2.16
  speed: 0.23
  heading: 0.92
  motion: random_walk
robots:
- id: allround-0
  position: [3.15, 49.7]
  heading: -2.51
  speed: 0.98
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 3.11
  operating_cost: 2.67
  detection_range: 13.48
- id: gripper-1
  position: [48.3, 35.25]
  heading: -1.13
  speed: 1.28
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.51
  operating_cost: 1.1
  detection_range: 9.16
- id: lifter-2
  position: [64.78, 57.54]
  heading: -1.33
  speed: 0.68
  turn_rate: 0.39
  capabilities: [lift, push]
  capacity: 4.02
  operating_cost: 2.34
  detection_range: 12.81
- id: pusher-3
  position: [59.54, 54.74]
  heading: -2.13
  speed: 0.81
  turn_rate: 0.31
  capabilities: [push]
  capacity: 2.96
  operating_cost: 1.03
  detection_range: 8.26
parts:
- id: p0
  position: [7.33, 8.86]
  radius: 1.56
  weight: 4.68
  effort: 1.29
  capability: lift
- id: p1
  position: [13.16, 23.26]
  radius: 0.84
  weight: 3.26
  effort: 1.76
  capability: lift
- id: p2
  position: [8.94, 5.1]
  radius: 0.84
  weight: 2.61
  effort: 5.18
  capability: lift
- id: p3
  position: [57.86, 27.86]
  radius: 1.29
  weight: 3.01
  effort: 1.93
  capability: lift
- id: p4
  position: [41.35, 58.54]
  radius: 1.54
  weight: 2.26
  effort: 0.96
  capability: push
- id: p5
  position: [88.34, 66.15]
  radius: 1.89
  weight: 2.97
  effort: 1.76
  capability: push
- id: p6
  position: [38.64, 64.76]
  radius: 0.93
  weight: 1.45
  effort: 0.82
  capability: grip
- id: p7
  position: [88.17, 25.59]
  radius: 0.65
  weight: 0.52
  effort: 16.24
  capability: push
- id: p8
  position: [81.42, 37.75]
  radius: 1.5
  weight: 3.81
  effort: 1.94
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p2, p4]
- [p3, p5]
- [p2, p6]
- [p3, p7]
- [p3, p8]
- [p6, p3]
- [p0, p5]
- [p1, p4]
- [p8, p2]
