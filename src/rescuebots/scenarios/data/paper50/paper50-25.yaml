name: paper50-25
description: 'generated: graph chain, 8 robots, 8 parts, 10 obstacles, 0 moving'
goal:
  position: [41.91, 45.08]
  radius: 7.06
obstacles:
- id: b0
  shape: rect
  min: [12.33, 69.19]
  max: [14.47, 71.8]
- id: b1
  shape: rect
  min: [79.48, 11.23]
  max: [92.45, 18.74]
- id: c2
  shape: circle
  position: [27.95, 24.14]
  radius: 2.41
- id: b3
  shape: rect
  min: [4.53, 2.59]
  max: [8.28, 14.16]
- id: b4
  shape: rect
  min: [80.48, 71.3]
  max: [86.81, 75.73]
- id: c5
  shape: circle
  position: [5.08, 55.5]
  radius: 2.13
- id: c6
  shape: circle
  position: [55.08, 66.82]
  radius: 3.2
- id: b7
  shape: rect
  min: [23.96, 69.07]
  max: [33.23, 81.65]
- id: c8
  shape: circle
  position: [56.09, 39.0]
  radius: 4.32
- id: c9
  shape: circle
  position: [20.02, 50.04]
  radius: 4.8
robots:
- id: lifter-0
  position: [45.07, 71.63]
  heading: 2.6
  speed: 0.63
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 3.63
  operating_cost: 2.19
  detection_range: 9.24
- id: pusher-1
  position: [88.84, 35.81]
  heading: -1.33
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.62
  operating_cost: 1.19
  detection_range: 10.23
- id: lifter-2
  position: [60.59, 9.4]
  heading: -2.95
  speed: 0.94
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 5.87
  operating_cost: 1.6
  detection_range: 9.05
- id: gripper-3
  position: [41.21, 17.45]
  heading: 1.08
  speed: 1.31
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 0.86
  detection_range: 6.77
- id: allround-4
  position: [43.6, 11.47]
  heading: 1.92
  speed: 1.1
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.49
  operating_cost: 2.97
  detection_range: 8.38
- id: allround-5
  position: [45.5, 52.61]
  heading: -0.84
  speed: 0.92
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 2.48
  operating_cost: 3.59
  detection_range: 13.57
- id: pusher-6
  position: [19.35, 80.88]
  heading: -0.42
  speed: 1.02
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.36
  operating_cost: 1.15
  detection_range: 7.3
- id: gripper-7
  position: [21.17, 26.09]
  heading: 1.85
  speed: 1.41
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 0.83
  detection_range: 11.46
parts:
- id: p0
  position: [57.39, 51.35]
  radius: 0.75
  weight: 3.68
  effort: 1.47
  capability: lift
- id: p1
  position: [42.63, 58.19]
  radius: 0.87
  weight: 3.87
  effort: 1.75
  capability: push
- id: p2
  position: [88.79, 95.16]
  radius: 1.76
  weight: 4.07
  effort: 1.32
  capability: lift
- id: p3
  position: [93.26, 36.74]
  radius: 1.93
  weight: 5.24
  effort: 1.71
  capability: grip
- id: p4
  position: [97.63, 71.61]
  radius: 1.28
  weight: 8.25
  effort: 1.01
  capability: lift
- id: p5
  position: [86.48, 89.39]
  radius: 1.96
  weight: 1.5
  effort: 1.97
  capability: grip
- id: p6
  position: [48.29, 79.4]
  radius: 1.72
  weight: 1.65
  effort: 0.73
  capability: grip
- id: p7
  position: [86.74, 29.22]
  radius: 1.85
  weight: 7.1
  effort: 1.07
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
