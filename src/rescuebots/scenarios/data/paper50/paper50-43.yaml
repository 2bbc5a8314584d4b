name: paper50-43
description: 'generated: graph chain, 5 robots, 12 parts, 9 obstacles, 0 moving'
goal:
  position: [68.55, 36.09]
  radius: 6.87
obstacles:
- id: u-base
  shape: rect
  min: [57.41, 55.69]
  max: [79.09, 57.19]
- id: u-left
  shape: rect
  min: [55.91, 57.19]
  max: [57.41, 80.37]
- id: u-right
  shape: rect
  min: [79.09, 57.19]
  max: [80.59, 80.37]
- id: c1
  shape: circle
  position: [44.49, 67.14]
  radius: 3.36
- id: c2
  shape: circle
  position: [27.38, 64.19]
  radius: 5.5
- id: b3
  shape: rect
  min: [92.41, 74.72]
  max: [98.79, 83.96]
- id: b4
  shape: rect
  min: [32.1, 3.53]
  max: [43.88, 14.84]
- id: b5
  shape: rect
  min: [43.77, 54.14]
  max: [47.13, 65.21]
- id: b6
  shape: rect
  min: [92.39, 4.44]
  max: [97.46, 6.65]
robots:
- id: gripper-0
  position: [75.88, 63.72]
  heading: -0.55
  speed: 1.44
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 0.85
  detection_range: 9.0
- id: pusher-1
  position: [65.09, 39.88]
  heading: -2.54
  speed: 1.25
  turn_rate: 0.61
  capabilities: [push]
  capacity: 3.32
  operating_cost: 0.82
  detection_range: 8.47
- id: gripper-2
  position: [66.63, 79.31]
  heading: -1.95
  speed: 1.25
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.24
  operating_cost: 0.85
  detection_range: 12.66
- id: allround-3
  position: [8.19, 10.75]
  heading: -2.67
  speed: 1.12
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 2.08
  operating_cost: 3.03
  detection_range: 6.04
- id: lifter-4
  position: [90.8, 25.63]
  heading: -0.41
  speed: 0.76
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 3.41
  operating_cost: 1.91
  detection_range: 13.45
parts:
- id: p0
  position: [34.18, 46.1]
  radius: 1.51
  weight: 1.43
  effort: 0.87
  capability: lift
- id: p1
  position: [27.25, 37.21]
  radius: 0.78
  weight: 2.41
  effort: 0.92
  capability: lift
- id: p2
  position: [84.48, 53.59]
  radius: 0.93
  weight: 1.17
  effort: 1.66
  capability: lift
- id: p3
  position: [78.26, 6.01]
  radius: 1.62
  weight: 1.28
  effort: 0.63
  capability: lift
- id: p4
  position: [83.34, 11.87]
  radius: 1.21
  weight: 4.69
  effort: 0.98
  capability: push
- id: p5
  position: [41.32, 50.44]
  radius: 1.57
  weight: 1.09
  effort: 1.48
  capability: push
- id: p6
  position: [53.52, 23.21]
  radius: 1.68
  weight: 2.36
  effort: 0.85
  capability: lift
- id: p7
  position: [80.06, 94.24]
  radius: 1.57
  weight: 1.01
  effort: 1.23
  capability: grip
- id: p8
  position: [17.34, 15.53]
  radius: 1.32
  weight: 1.66
  effort: 0.73
  capability: lift
- id: p9
  position: [29.06, 11.22]
  radius: 1.53
  weight: 2.32
  effort: 0.51
  capability: push
- id: p10
  position: [50.97, 69.66]
  radius: 0.89
  weight: 1.23
  effort: 0.9
  capability: grip
- id: p11
  position: [91.45, 52.2]
  radius: 0.82
  weight: 1.03
  effort: 1.5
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
- [p10, p11]
