name: paper50-15
description: 'generated: graph star, 7 robots, 11 parts, 0 obstacles, 3 moving'
goal:
  position: [31.23, 37.11]
  radius: 5.72
dynamic_obstacles:
- id: d0
  position: [95.78, 92.49]
  radius: 1.12
  speed: 0.78
  heading: 0.74
  motion: random_walk
- id: d1
  position: [51.28, 88.46]
  radius: 2.45
  speed: 0.52
  heading: 1.11
- id: d2
  position: [30.87, 23.28]
  radius: 1.94
  speed: 0.33
  heading: -1.82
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
  position: [65.5, 38.64]
  radius: 1.05
  weight: 0.98
  effort: 4.85
  capability: grip
- id: p1
  position: [49.44, 72.39]
  radius: 1.7
  weight: 1.51
  effort: 0.89
  capability: push
- id: p2
  position: [6.66, 64.42]
  radius: 1.77
  weight: 2.61
  effort: 1.14
  capability: grip
- id: p3
  position: [56.89, 25.53]
  radius: 1.02
  weight: 4.36
  effort: 1.67
  capability: grip
- id: p4
  position: [63.64, 24.53]
  radius: 1.47
  weight: 2.66
  effort: 1.75
  capability: lift
- id: p5
  position: [77.31, 38.21]
  radius: 1.91
  weight: 1.37
  effort: 0.83
  capability: grip
- id: p6
  position: [95.86, 73.98]
  radius: 1.66
  weight: 4.6
  effort: 1.98
  capability: grip
- id: p7
  position: [37.64, 72.17]
  radius: 1.56
  weight: 2.55
  effort: 0.64
  capability: grip
- id: p8
  position: [21.68, 28.17]
  radius: 1.16
  weight: 4.15
  effort: 1.75
  capability: grip
- id: p9
  position: [4.63, 54.42]
  radius: 1.24
  weight: 0.4
  effort: 0.65
  capability: lift
- id: p10
  position: [91.27, 3.73]
  radius: 1.95
  weight: 1.46
  effort: 0.98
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
