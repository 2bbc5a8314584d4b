name: test50b-16
description: 'generated: graph random, 7 robots, 8 parts, 11 obstacles, 2 moving'
goal:
  position: [37.56, 56.0]
  radius: 6.82
obstacles:
- id: c0
  shape: circle
  position: [17.2, 48.69]
  radius: 4.79
- id: c1
  shape: circle
  position: [35.1, 39.47]
  radius: 3.77
- id: c2
  shape: circle
  position: [76.32, 36.82]
  radius: 4.34
- id: b3
  shape: rect
  min: [47.01, 25.47]
  max: [52.29, 31.12]
- id: c4
  shape: circle
  position: [11.41, 19.01]
  radius: 2.16
- id: b5
  shape: rect
  min: [42.33, 29.07]
  max: [44.38, 33.6]
- id: b6
  shape: rect
  min: [53.49, 55.37]
  max: [61.15, 61.88]
- id: b7
  shape: rect
  min: [92.34, 51.83]
  max: [99.82, 65.04]
- id: c8
  shape: circle
  position: [88.61, 23.62]
  radius: 4.41
- id: c10
  shape: circle
  position: [20.53, 89.52]
  radius: 2.6
- id: b11
  shape: rect
  min: [33.51, 10.69]
  max: [35.8, 19.6]
dynamic_obstacles:
- id: d0
  position: [29.77, 96.78]
  radius: 1.14
  speed: 0.32
  heading: 3.02
- id: d1
  position: [25.21, 75.62]
  radius: 1.72
  speed: 0.66
  heading: -2.17
  motion: random_walk
robots:
- id: gripper-0
  position: [42.91, 77.51]
  heading: 1.33
  speed: 1.54
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.04
  detection_range: 11.38
- id: gripper-1
  position: [95.0, 2.33]
  heading: 1.84
  speed: 1.05
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 0.92
  detection_range: 13.19
- id: gripper-2
  position: [50.81, 53.32]
  heading: 0.13
  speed: 1.26
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.58
  operating_cost: 0.91
  detection_range: 7.12
- id: pusher-3
  position: [18.83, 21.1]
  heading: -1.72
  speed: 1.26
  turn_rate: 0.42
  capabilities: [push]
  capacity: 2.97
  operating_cost: 0.99
  detection_range: 10.12
- id: lifter-4
  position: [36.61, 82.04]
  heading: -2.89
  speed: 0.61
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 5.91
  operating_cost: 2.33
  detection_range: 11.26
- id: allround-5
  position: [37.73, 58.07]
  heading: 0.24
  speed: 0.96
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.19
  operating_cost: 3.41
  detection_range: 7.47
- id: allround-6
  position: [33.54, 27.5]
  heading: 3.0
  speed: 0.85
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 3.26
  operating_cost: 3.28
  detection_range: 9.0
parts:
- id: p0
  position: [75.16, 28.23]
  radius: 0.69
  weight: 1.67
  effort: 1.12
  capability: grip
- id: p1
  position: [41.56, 87.5]
  radius: 1.65
  weight: 3.41
  effort: 1.24
  capability: grip
- id: p2
  position: [86.12, 84.43]
  radius: 0.71
  weight: 0.87
  effort: 1.33
  capability: grip
- id: p3
  position: [83.02, 31.01]
  radius: 1.1
  weight: 5.43
  effort: 1.37
  capability: lift
- id: p4
  position: [13.31, 77.16]
  radius: 1.77
  weight: 0.37
  effort: 1.52
  capability: grip
- id: p5
  position: [46.93, 6.34]
  radius: 1.89
  weight: 0.7
  effort: 12.76
  capability: lift
- id: p6
  position: [65.22, 96.7]
  radius: 1.71
  weight: 2.2
  effort: 0.76
  capability: grip
- id: p7
  position: [57.27, 43.97]
  radius: 0.7
  weight: 6.35
  effort: 0.85
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p0, p4]
- [p4, p5]
- [p3, p6]
- [p6, p7]
- [p5, p7]
- [p2, p6]
- [p0, p2]
