name: paper50-19
description: 'generated: graph chain, 10 robots, 11 parts, 1 obstacles, 1 moving'
goal:
  position: [65.43, 64.29]
  radius: 6.25
obstacles:
- id: b0
  shape: rect
  min: [55.13, 87.47]
  max: [69.1, 97.05]
dynamic_obstacles:
- id: d0
  position: [95.5, 95.34]
  radius: 1.9
  speed: 0.66
  heading: 0.68
  motion: random_walk
robots:
- id: allround-0
  position: [63.82, 1.56]
  heading: -2.98
  speed: 1.12
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.1
  operating_cost: 3.42
  detection_range: 10.88
- id: allround-1
  position: [50.03, 95.85]
  heading: 2.12
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.92
  operating_cost: 3.04
  detection_range: 8.93
- id: pusher-2
  position: [22.01, 10.09]
  heading: -1.77
  speed: 1.28
  turn_rate: 0.3
  capabilities: [push]
  capacity: 3.4
  operating_cost: 1.08
  detection_range: 7.1
- id: gripper-3
  position: [87.12, 29.01]
  heading: 1.86
  speed: 1.44
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.31
  operating_cost: 1.14
  detection_range: 12.37
- id: allround-4
  position: [15.17, 69.93]
  heading: -1.77
  speed: 0.84
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.31
  operating_cost: 2.98
  detection_range: 10.4
- id: allround-5
  position: [27.34, 61.74]
  heading: -1.34
  speed: 0.96
  turn_rate: 0.78
  capabilities: [push, grip, lift]
  capacity: 3.06
  operating_cost: 2.66
  detection_range: 13.05
- id: allround-6
  position: [52.06, 76.09]
  heading: 3.13
  speed: 1.15
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 3.37
  operating_cost: 3.08
  detection_range: 7.84
- id: pusher-7
  position: [8.36, 63.87]
  heading: -1.17
  speed: 1.22
  turn_rate: 0.54
  capabilities: [push]
  capacity: 2.53
  operating_cost: 0.95
  detection_range: 6.43
- id: lifter-8
  position: [8.02, 55.9]
  heading: 0.09
  speed: 0.72
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 5.36
  operating_cost: 2.15
  detection_range: 10.31
- id: gripper-9
  position: [71.03, 32.37]
  heading: -1.79
  speed: 1.14
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.0
  detection_range: 13.87
parts:
- id: p0
  position: [58.71, 34.94]
  radius: 1.3
  weight: 3.42
  effort: 1.79
  capability: lift
- id: p1
  position: [59.53, 45.57]
  radius: 1.15
  weight: 2.24
  effort: 1.48
  capability: grip
- id: p2
  position: [10.13, 3.86]
  radius: 1.79
  weight: 2.28
  effort: 2.8
  capability: grip
- id: p3
  position: [79.32, 26.47]
  radius: 1.38
  weight: 0.59
  effort: 0.96
  capability: push
- id: p4
  position: [60.09, 41.95]
  radius: 1.3
  weight: 4.46
  effort: 2.01
  capability: grip
- id: p5
  position: [62.95, 48.66]
  radius: 1.05
  weight: 5.79
  effort: 1.27
  capability: grip
- id: p6
  position: [16.97, 22.1]
  radius: 0.85
  weight: 2.83
  effort: 1.88
  capability: push
- id: p7
  position: [95.21, 46.47]
  radius: 1.58
  weight: 5.05
  effort: 0.58
  capability: lift
- id: p8
  position: [56.14, 50.66]
  radius: 1.35
  weight: 3.13
  effort: 0.89
  capability: lift
- id: p9
  position: [77.63, 17.39]
  radius: 0.89
  weight: 7.75
  effort: 1.35
  capability: lift
- id: p10
  position: [65.39, 26.99]
  radius: 1.87
  weight: 0.5
  effort: 15.87
  capability: push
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
