name: paper50-43
description: 'generated: graph chain, 5 robots, 12 parts, 9 obstacles, 2 moving'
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
dynamic_obstacles:
- id: d0
  position: [55.48, 9.65]
  radius: 2.07
  speed: 0.48
  heading: 2.7
  motion: random_walk
- id: d1
  position: [21.43, 55.6]
  radius: 2.37
  speed: 0.7
  heading: 3.14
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
  position: [41.23, 50.44]
  radius: 1.06
  weight: 1.43
  effort: 0.87
  capability: lift
- id: p1
  position: [53.55, 22.95]
  radius: 1.23
  weight: 1.16
  effort: 0.78
  capability: lift
- id: p2
  position: [80.66, 95.12]
  radius: 0.63
  weight: 1.2
  effort: 1.28
  capability: lift
- id: p3
  position: [17.11, 15.29]
  radius: 0.98
  weight: 0.58
  effort: 0.79
  capability: push
- id: p4
  position: [28.86, 10.84]
  radius: 1.06
  weight: 0.75
  effort: 1.48
  capability: grip
- id: p5
  position: [50.95, 69.31]
  radius: 1.75
  weight: 1.48
  effort: 0.85
  capability: grip
- id: p6
  position: [91.16, 52.18]
  radius: 1.16
  weight: 2.52
  effort: 0.8
  capability: push
- id: p7
  position: [91.6, 41.42]
  radius: 0.51
  weight: 2.8
  effort: 1.53
  capability: grip
- id: p8
  position: [57.95, 12.79]
  radius: 0.89
  weight: 3.2
  effort: 1.28
  capability: lift
- id: p9
  position: [25.06, 11.42]
  weight: 1.58
  effort: 1.5
  capability: lift
- id: p10
  position: [59.1, 49.95]
  radius: 1.7
  weight: 1.44
  effort: 1.79
  capability: lift
- id: p11
  position: [44.18, 82.59]
  radius: 0.65
  weight: 3.1
  effort: 1.12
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
