name: test50d-28
description: 'generated: graph random, 10 robots, 12 parts, 4 obstacles, 2 moving'
goal:
  position: [42.19, 42.97]
  radius: 5.15
obstacles:
- id: c0
  shape: circle
  position: [85.47, 46.04]
  radius: 3.45
- id: b1
  shape: rect
  min: [24.73, 72.98]
  max: [33.38, 85.59]
- id: c2
  shape: circle
  position: [40.04, 95.24]
  radius: 3.48
- id: c3
  shape: circle
  position: [53.2, 68.8]
  radius: 3.24
dynamic_obstacles:
- id: d0
  position: [12.29, 49.29]
  radius: 2.3
  speed: 0.61
  heading: 2.87
- id: d1
  position: [66.41, 90.47]
  radius: 1.14
  speed: 0.54
  heading: 0.7
robots:
- id: allround-0
  position: [65.93, 28.31]
  heading: -1.25
  speed: 0.81
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.82
  operating_cost: 3.44
  detection_range: 10.95
- id: gripper-1
  position: [68.12, 19.26]
  heading: 2.94
  speed: 1.49
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.14
  detection_range: 13.22
- id: gripper-2
  position: [14.53, 6.95]
  heading: 0.73
  speed: 1.24
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.75
  operating_cost: 0.84
  detection_range: 8.02
- id: pusher-3
  position: [14.18, 71.01]
  heading: -1.47
  speed: 0.95
  turn_rate: 0.57
  capabilities: [push]
  capacity: 3.34
  operating_cost: 0.93
  detection_range: 12.51
- id: allround-4
  position: [13.92, 25.31]
  heading: 0.34
  speed: 0.99
  turn_rate: 0.6
  capabilities: [push, grip, lift]
  capacity: 3.09
  operating_cost: 2.45
  detection_range: 10.47
- id: allround-5
  position: [3.03, 57.46]
  heading: -3.05
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.5
  operating_cost: 2.96
  detection_range: 6.23
- id: pusher-6
  position: [61.98, 65.87]
  heading: 1.72
  speed: 0.86
  turn_rate: 0.52
  capabilities: [push]
  capacity: 2.59
  operating_cost: 1.06
  detection_range: 8.94
- id: lifter-7
  position: [68.48, 42.49]
  heading: 1.47
  speed: 0.75
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.73
  operating_cost: 2.07
  detection_range: 9.5
- id: lifter-8
  position: [52.04, 48.85]
  heading: -1.32
  speed: 0.97
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 3.64
  operating_cost: 2.36
  detection_range: 11.59
- id: gripper-9
  position: [3.75, 38.63]
  heading: 2.58
  speed: 1.1
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.0
  operating_cost: 0.81
  detection_range: 13.43
parts:
- id: p0
  position: [5.81, 68.46]
  radius: 1.02
  weight: 0.37
  effort: 0.76
  capability: lift
- id: p1
  position: [74.11, 82.07]
  weight: 5.86
  effort: 1.58
  capability: grip
- id: p2
  position: [14.6, 21.18]
  radius: 0.51
  weight: 1.16
  effort: 0.97
  capability: lift
- id: p3
  position: [93.6, 54.28]
  radius: 1.45
  weight: 0.69
  effort: 8.65
  capability: grip
- id: p4
  position: [55.48, 94.16]
  radius: 0.5
  weight: 2.17
  effort: 0.74
  capability: push
- id: p5
  position: [10.13, 71.28]
  radius: 0.6
  weight: 6.57
  effort: 0.73
  capability: push
- id: p6
  position: [84.66, 11.26]
  radius: 1.75
  weight: 3.38
  effort: 0.86
  capability: lift
- id: p7
  position: [57.3, 59.43]
  radius: 1.74
  weight: 3.32
  effort: 0.71
  capability: lift
- id: p8
  position: [33.88, 4.0]
  radius: 1.77
  weight: 2.11
  effort: 1.17
  capability: lift
- id: p9
  position: [90.53, 39.04]
  radius: 1.18
  weight: 1.07
  effort: 6.6
  capability: grip
- id: p10
  position: [89.79, 91.85]
  radius: 1.33
  weight: 0.59
  effort: 12.94
  capability: grip
- id: p11
  position: [7.25, 53.11]
  radius: 1.55
  weight: 2.06
  effort: 1.02
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p2, p4]
- [p4, p5]
- [p4, p6]
- [p5, p7]
- [p2, p8]
- [p6, p9]
- [p1, p10]
- [p7, p11]
- [p1, p4]
- [p7, p9]
- [p3, p4]
- [p3, p10]
- [p5, p6]
