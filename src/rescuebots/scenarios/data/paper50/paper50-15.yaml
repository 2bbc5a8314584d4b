name: paper50-15
description: 'generated: graph star, 7 robots, 11 parts, 0 obstacles, 2 moving'
goal:
  position: [31.23, 37.11]
  radius: 5.72
dynamic_obstacles:
- id: d0
  position: [24.8, 34.86]
  radius: 1.97
  speed: 0.47
  heading: 1.82
- id: d1
  position: [73.57, 37.88]
  radius: 2.48
  speed: 0.64
  heading: -1.86
robots:
- id: pusher-0
  position: [30.46, 92.7]
  heading: -0.71
  speed: 1.22
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.92
  operating_cost: 0.88
  detection_range: 11.65
- id: lifter-1
  position: [23.24, 58.78]
  heading: 1.37
  speed: 0.6
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 4.84
  operating_cost: 1.98
  detection_range: 9.62
- id: gripper-2
  position: [59.94, 26.35]
  heading: -1.0
  speed: 1.28
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 1.07
  detection_range: 9.14
- id: gripper-3
  position: [66.88, 92.62]
  heading: 1.8
  speed: 1.41
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.54
  operating_cost: 0.8
  detection_range: 7.5
- id: allround-4
  position: [91.86, 62.82]
  heading: 1.45
  speed: 1.02
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.81
  operating_cost: 3.46
  detection_range: 13.85
- id: gripper-5
  position: [57.36, 64.52]
  heading: -0.19
  speed: 1.16
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.8
  operating_cost: 1.19
  detection_range: 8.89
- id: lifter-6
  position: [54.27, 32.93]
  heading: -1.02
  speed: 0.67
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 3.27
  operating_cost: 2.01
  detection_range: 7.31
parts:
- id: p0
  position: [11.49, 38.23]
  radius: 0.65
  weight: 0.98
  effort: 0.89
  capability: grip
- id: p1
  position: [44.04, 39.31]
  radius: 0.9
  weight: 6.35
  effort: 0.9
  capability: push
- id: p2
  position: [4.3, 11.94]
  radius: 1.12
  weight: 3.94
  effort: 1.11
  capability: lift
- id: p3
  position: [39.21, 49.48]
  radius: 1.77
  weight: 2.24
  effort: 1.4
  capability: push
- id: p4
  position: [94.04, 89.53]
  radius: 1.02
  weight: 3.83
  effort: 1.55
  capability: lift
- id: p5
  position: [46.34, 32.96]
  radius: 1.75
  weight: 3.8
  effort: 1.28
  capability: push
- id: p6
  position: [56.25, 94.64]
  radius: 0.83
  weight: 2.23
  effort: 1.14
  capability: push
- id: p7
  position: [65.56, 38.59]
  radius: 0.86
  weight: 4.55
  effort: 1.18
  capability: lift
- id: p8
  position: [49.44, 72.41]
  radius: 1.66
  weight: 0.73
  effort: 1.85
  capability: grip
- id: p9
  position: [6.52, 64.47]
  radius: 1.62
  weight: 4.37
  effort: 0.64
  capability: lift
- id: p10
  position: [56.78, 25.9]
  radius: 1.75
  weight: 1.15
  effort: 1.6
  capability: lift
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
