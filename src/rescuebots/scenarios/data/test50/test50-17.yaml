name: test50-17
description: 'generated: graph none, 8 robots, 11 parts, 11 obstacles, 2 moving'
goal:
  position: [63.07, 44.7]
  radius: 5.82
obstacles:
- id: b0
  shape: rect
  min: [94.24, 28.43]
  max: [99.2, 41.77]
- id: b1
  shape: rect
  min: [64.48, 77.25]
  max: [77.47, 84.75]
- id: c2
  shape: circle
  position: [19.02, 87.09]
  radius: 5.66
- id: b3
  shape: rect
  min: [64.65, 1.85]
  max: [78.12, 7.8]
- id: c4
  shape: circle
  position: [39.43, 83.26]
  radius: 3.05
- id: b5
  shape: rect
  min: [18.44, 44.04]
  max: [21.22, 55.39]
- id: b6
  shape: rect
  min: [12.65, 40.76]
  max: [15.29, 44.03]
- id: c7
  shape: circle
  position: [25.63, 83.16]
  radius: 3.95
- id: b8
  shape: rect
  min: [24.64, 24.72]
  max: [27.33, 28.8]
- id: c9
  shape: circle
  position: [59.11, 8.07]
  radius: 4.64
- id: c10
  shape: circle
  position: [78.41, 13.42]
  radius: 5.72
dynamic_obstacles:
- id: d0
  position: [46.39, 34.7]
  radius: 1.11
  speed: 0.68
  heading: 0.58
- id: d1
  position: [4.36, 83.09]
  radius: 2.43
  speed: 0.78
  heading: 1.44
robots:
- id: pusher-0
  position: [28.1, 36.74]
  heading: -0.53
  speed: 1.1
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.23
  operating_cost: 1.17
  detection_range: 7.84
- id: lifter-1
  position: [57.09, 67.64]
  heading: -2.16
  speed: 0.69
  turn_rate: 0.48
  capabilities: [lift, push]
  capacity: 5.29
  operating_cost: 1.93
  detection_range: 13.78
- id: pusher-2
  position: [61.32, 48.34]
  heading: 2.94
  speed: 0.95
  turn_rate: 0.38
  capabilities: [push]
  capacity: 3.0
  operating_cost: 0.98
  detection_range: 12.16
- id: gripper-3
  position: [21.33, 30.42]
  heading: 2.71
  speed: 1.4
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 1.08
  detection_range: 12.25
- id: gripper-4
  position: [34.92, 22.8]
  heading: -3.07
  speed: 1.23
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.7
  operating_cost: 0.82
  detection_range: 8.99
- id: allround-5
  position: [16.18, 32.52]
  heading: -0.92
  speed: 1.1
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 3.04
  operating_cost: 2.83
  detection_range: 12.34
- id: gripper-6
  position: [65.77, 14.8]
  heading: 1.56
  speed: 1.17
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.69
  operating_cost: 0.98
  detection_range: 11.89
- id: gripper-7
  position: [47.8, 72.75]
  heading: -3.02
  speed: 1.04
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.24
  operating_cost: 0.91
  detection_range: 7.89
parts:
- id: p0
  position: [96.36, 78.92]
  radius: 0.72
  weight: 6.87
  effort: 1.93
  capability: push
- id: p1
  position: [51.32, 22.31]
  radius: 0.85
  weight: 3.9
  effort: 1.69
  capability: grip
- id: p2
  position: [3.04, 56.6]
  radius: 1.99
  weight: 6.06
  capability: lift
- id: p3
  position: [70.14, 23.08]
  radius: 0.89
  weight: 2.99
  effort: 0.96
  capability: push
- id: p4
  position: [34.47, 8.58]
  radius: 0.82
  weight: 3.32
  effort: 1.38
  capability: grip
- id: p5
  position: [39.16, 61.73]
  radius: 0.72
  weight: 5.98
  effort: 2.77
  capability: lift
- id: p6
  position: [51.46, 56.05]
  radius: 0.76
  weight: 1.67
  effort: 1.03
  capability: grip
- id: p7
  position: [56.36, 93.84]
  radius: 1.62
  weight: 4.56
  effort: 0.57
  capability: lift
- id: p8
  position: [23.07, 35.83]
  radius: 0.77
  weight: 1.41
  effort: 0.82
  capability: lift
- id: p9
  position: [60.39, 67.07]
  weight: 4.33
  effort: 1.56
  capability: lift
- id: p10
  position: [75.08, 30.81]
  radius: 1.79
  weight: 0.98
  effort: 1.31
  capability: lift
