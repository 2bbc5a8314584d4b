name: test50-44
description: 'generated: graph tree, 7 robots, 12 parts, 7 obstacles, 3 moving'
goal:
  position: [32.54, 33.79]
  radius: 5.15
obstacles:
- id: b0
  shape: rect
  min: [79.43, 39.6]
  max: [82.23, 45.01]
- id: b1
  shape: rect
  min: [87.69, 58.44]
  max: [98.8, 64.13]
- id: b2
  shape: rect
  min: [86.58, 27.04]
  max: [95.01, 38.94]
- id: b3
  shape: rect
  min: [2.83, 54.24]
  max: [15.04, 64.29]
- id: c4
  shape: circle
  position: [72.74, 50.85]
  radius: 2.3
- id: b5
  shape: rect
  min: [62.48, 12.7]
  max: [71.17, 20.1]
- id: c6
  shape: circle
  position: [82.86, 30.75]
  radius: 4.89
dynamic_obstacles:
- id: d0
  position: [60.41, 75.88]
  radius: 1.43
  speed: 0.51
  heading: -1.58
- id: d1
  position: [6.27, 50.08]
  radius: 1.55
  speed: 0.28
  heading: 1.26
- id: d2
  position: [68.45, 45.86]
  radius: 1.67
  speed: 0.59
  heading: 1.88
robots:
- id: pusher-0
  position: [87.39, 91.21]
  heading: -1.74
  speed: 0.99
  turn_rate: 0.7
  capabilities: [push]
  capacity: 2.42
  operating_cost: 1.0
  detection_range: 6.37
- id: gripper-1
  position: [33.13, 63.67]
  heading: 2.12
  speed: 1.54
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.38
  operating_cost: 1.09
  detection_range: 10.88
- id: gripper-2
  position: [66.92, 9.99]
  heading: 2.66
  speed: 1.45
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.25
  operating_cost: 0.92
  detection_range: 8.14
- id: lifter-3
  position: [35.2, 67.02]
  heading: 0.83
  speed: 0.9
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 3.44
  operating_cost: 1.8
  detection_range: 10.72
- id: pusher-4
  position: [66.38, 38.91]
  heading: -0.13
  speed: 1.21
  turn_rate: 0.6
  capabilities: [push]
  capacity: 3.56
  operating_cost: 0.84
  detection_range: 7.84
- id: allround-5
  position: [4.34, 71.87]
  heading: 0.4
  speed: 0.97
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 3.53
  detection_range: 9.13
- id: gripper-6
  position: [6.34, 97.92]
  heading: -2.71
  speed: 1.08
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.95
  operating_cost: 0.89
  detection_range: 12.9
parts:
- id: p0
  position: [20.3, 55.55]
  radius: 1.67
  weight: 1.98
  effort: 0.56
  capability: push
- id: p1
  position: [97.07, 23.12]
  radius: 1.27
  weight: 6.77
  effort: 1.57
  capability: push
- id: p2
  position: [67.97, 83.89]
  radius: 1.16
  weight: 4.45
  effort: 1.57
  capability: lift
- id: p3
  position: [53.57, 75.82]
  radius: 1.64
  weight: 3.18
  effort: 1.94
  capability: grip
- id: p4
  position: [73.7, 3.8]
  radius: 0.78
  weight: 3.6
  effort: 1.83
  capability: grip
- id: p5
  position: [51.54, 45.22]
  radius: 1.5
  weight: 1.35
  effort: 0.95
  capability: grip
- id: p6
  position: [31.5, 3.26]
  radius: 0.82
  weight: 3.39
  effort: 1.28
  capability: lift
- id: p7
  position: [42.67, 4.07]
  radius: 1.35
  weight: 1.28
  effort: 0.97
  capability: lift
- id: p8
  position: [91.3, 95.1]
  radius: 1.07
  weight: 2.03
  effort: 1.21
  capability: grip
- id: p9
  position: [59.78, 48.88]
  radius: 1.34
  weight: 2.31
  effort: 1.95
  capability: push
- id: p10
  position: [83.74, 7.1]
  radius: 1.66
  weight: 0.5
  effort: 15.77
  capability: lift
- id: p11
  position: [54.49, 36.08]
  radius: 1.09
  weight: 1.21
  effort: 0.51
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p2, p4]
- [p3, p5]
- [p3, p6]
- [p3, p7]
- [p6, p8]
- [p3, p9]
- [p4, p10]
- [p0, p11]
