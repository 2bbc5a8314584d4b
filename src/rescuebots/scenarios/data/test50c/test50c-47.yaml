name: test50c-47
description: 'generated: graph none, 7 robots, 11 parts, 3 obstacles, 1 moving'
goal:
  position: [62.6, 51.49]
  radius: 5.17
obstacles:
- id: c0
  shape: circle
  position: [22.02, 76.94]
  radius: 3.65
- id: b1
  shape: rect
  min: [25.5, 61.87]
  max: [36.04, 65.87]
- id: c2
  shape: circle
  position: [33.11, 41.16]
  radius: 5.11
dynamic_obstacles:
- id: d0
  position: [78.26, 7.6]
  radius: 1.57
  speed: 0.29
  heading: -1.59
  motion: random_walk
robots:
- id: gripper-0
  position: [40.42, 87.55]
  heading: -2.73
  speed: 1.55
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.14
  operating_cost: 0.89
  detection_range: 9.05
- id: lifter-1
  position: [78.48, 24.96]
  heading: 2.91
  speed: 0.83
  turn_rate: 0.48
  capabilities: [lift, push]
  capacity: 5.97
  operating_cost: 1.77
  detection_range: 11.96
- id: pusher-2
  position: [10.25, 59.89]
  heading: 2.7
  speed: 1.01
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.16
  operating_cost: 1.18
  detection_range: 8.91
- id: gripper-3
  position: [92.39, 11.43]
  heading: -0.2
  speed: 1.41
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.11
  detection_range: 10.58
- id: allround-4
  position: [27.66, 4.2]
  heading: 0.86
  speed: 0.84
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 2.86
  operating_cost: 3.54
  detection_range: 7.14
- id: gripper-5
  position: [41.51, 44.42]
  heading: -3.13
  speed: 1.46
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.69
  operating_cost: 1.11
  detection_range: 8.98
- id: allround-6
  position: [34.48, 74.39]
  heading: 2.13
  speed: 1.14
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 2.72
  operating_cost: 3.17
  detection_range: 7.68
parts:
- id: p0
  position: [79.2, 29.55]
  radius: 0.6
  weight: 4.92
  effort: 1.43
  capability: grip
- id: p1
  position: [37.29, 94.54]
  radius: 1.4
  weight: 7.81
  effort: 0.84
  capability: push
- id: p2
  position: [90.98, 25.7]
  radius: 0.62
  weight: 7.94
  effort: 0.61
  capability: lift
- id: p3
  position: [92.33, 7.58]
  radius: 1.25
  weight: 5.25
  effort: 1.34
  capability: grip
- id: p4
  position: [58.0, 69.07]
  radius: 0.96
  weight: 0.44
  effort: 1.76
  capability: push
- id: p5
  position: [60.76, 70.17]
  radius: 1.13
  weight: 1.06
  effort: 7.01
  capability: lift
- id: p6
  position: [49.33, 78.09]
  radius: 1.65
  weight: 0.44
  effort: 1.12
  capability: grip
- id: p7
  position: [83.01, 27.96]
  radius: 0.94
  weight: 5.33
  effort: 1.58
  capability: push
- id: p8
  position: [25.16, 68.08]
  radius: 0.61
  weight: 2.96
  effort: 1.63
  capability: lift
- id: p9
  position: [46.56, 15.23]
  radius: 1.27
  weight: 3.24
  effort: 1.44
  capability: push
- id: p10
  position: [60.64, 30.95]
  radius: 1.18
  weight: 2.45
  effort: 0.95
  capability: lift
