name: paper50-25
description: 'generated: graph chain, 8 robots, 8 parts, 10 obstacles, 2 moving'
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
dynamic_obstacles:
- id: d0
  position: [48.28, 79.64]
  radius: 1.34
  speed: 0.73
  heading: -1.38
- id: d1
  position: [65.33, 9.03]
  radius: 1.05
  speed: 0.69
  heading: 0.94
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
  position: [16.71, 89.72]
  radius: 1.06
  weight: 3.68
  effort: 1.47
  capability: lift
- id: p1
  position: [83.47, 87.76]
  radius: 1.75
  weight: 8.24
  effort: 1.46
  capability: push
- id: p2
  position: [57.27, 51.33]
  radius: 1.52
  weight: 7.19
  effort: 1.34
  capability: push
- id: p3
  position: [42.61, 58.21]
  radius: 0.73
  weight: 4.07
  effort: 1.76
  capability: lift
- id: p4
  position: [89.38, 95.85]
  radius: 1.04
  weight: 3.02
  effort: 1.93
  capability: grip
- id: p5
  position: [93.45, 36.69]
  radius: 1.73
  weight: 8.25
  effort: 1.01
  capability: lift
- id: p6
  position: [98.0, 71.78]
  radius: 0.91
  weight: 1.5
  effort: 1.97
  capability: grip
- id: p7
  position: [87.11, 90.07]
  radius: 1.14
  weight: 1.36
  effort: 1.77
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
