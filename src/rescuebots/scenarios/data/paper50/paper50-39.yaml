name: paper50-39
description: 'generated: graph star, 8 robots, 11 parts, 5 obstacles, 1 moving'
goal:
  position: [65.74, 69.58]
  radius: 7.11
obstacles:
- id: b0
  shape: rect
  min: [48.33, 46.2]
  max: [61.83, 52.69]
- id: b1
  shape: rect
  min: [5.86, 51.5]
  max: [16.2, 60.45]
- id: c2
  shape: circle
  position: [61.92, 14.59]
  radius: 2.62
- id: b3
  shape: rect
  min: [16.35, 0.87]
  max: [30.34, 6.41]
- id: c4
  shape: circle
  position: [30.36, 83.69]
  radius: 3.8
dynamic_obstacles:
- id: d0
  position: [83.04, 78.07]
  radius: 2.03
  speed: 0.58
  heading: 0.2
  motion: random_walk
robots:
- id: lifter-0
  position: [54.84, 71.45]
  heading: 1.36
  speed: 0.93
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 3.21
  operating_cost: 2.29
  detection_range: 9.07
- id: pusher-1
  position: [92.01, 94.57]
  heading: -1.37
  speed: 0.97
  turn_rate: 0.62
  capabilities: [push]
  capacity: 2.33
  operating_cost: 1.16
  detection_range: 9.91
- id: gripper-2
  position: [36.03, 43.07]
  heading: -1.58
  speed: 1.55
  turn_rate: 0.76
  capabilities: [grip]
  capacity: 1.54
  operating_cost: 1.19
  detection_range: 11.08
- id: lifter-3
  position: [12.55, 29.92]
  heading: 0.57
  speed: 0.75
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 5.35
  operating_cost: 2.24
  detection_range: 10.23
- id: pusher-4
  position: [23.56, 88.49]
  heading: 2.7
  speed: 1.02
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.78
  operating_cost: 0.92
  detection_range: 8.97
- id: gripper-5
  position: [10.2, 88.5]
  heading: -1.54
  speed: 1.58
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.75
  operating_cost: 0.85
  detection_range: 6.1
- id: gripper-6
  position: [93.67, 35.68]
  heading: 1.61
  speed: 1.06
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 0.87
  detection_range: 10.29
- id: allround-7
  position: [93.12, 53.03]
  heading: -2.13
  speed: 1.2
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.28
  operating_cost: 3.56
  detection_range: 6.54
parts:
- id: p0
  position: [33.38, 42.45]
  radius: 1.2
  weight: 3.3
  effort: 1.78
  capability: lift
- id: p1
  position: [44.96, 81.57]
  radius: 1.41
  weight: 1.52
  effort: 1.57
  capability: grip
- id: p2
  position: [35.54, 62.9]
  radius: 1.02
  weight: 4.05
  effort: 1.12
  capability: push
- id: p3
  position: [93.65, 96.96]
  radius: 1.26
  weight: 2.93
  effort: 1.89
  capability: lift
- id: p4
  position: [76.94, 60.83]
  radius: 1.97
  weight: 1.31
  effort: 1.59
  capability: lift
- id: p5
  position: [38.95, 22.29]
  radius: 1.45
  weight: 4.75
  effort: 1.26
  capability: push
- id: p6
  position: [32.61, 22.83]
  radius: 0.9
  weight: 3.52
  effort: 1.01
  capability: lift
- id: p7
  position: [46.79, 36.26]
  radius: 1.47
  weight: 3.66
  effort: 0.58
  capability: lift
- id: p8
  position: [85.0, 54.03]
  radius: 0.83
  weight: 4.5
  effort: 1.17
  capability: push
- id: p9
  position: [68.93, 43.69]
  radius: 1.19
  weight: 1.57
  effort: 0.72
  capability: push
- id: p10
  position: [11.55, 26.71]
  radius: 0.9
  weight: 3.23
  effort: 1.89
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
