name: paper50-27
description: 'generated: graph star, 6 robots, 12 parts, 3 obstacles, 2 moving'
goal:
  position: [40.83, 31.2]
  radius: 5.86
obstacles:
- id: c1
  shape: circle
  position: [24.98, 63.39]
  radius: 4.58
- id: c2
  shape: circle
  position: [18.95, 65.7]
  radius: 3.89
- id: c3
  shape: circle
  position: [85.9, 92.44]
  radius: 5.17
dynamic_obstacles:
- id: d0
  position: [85.98, 83.99]
  radius: 1.7
  speed: 0.68
  heading: -0.03
  motion: random_walk
- id: d1
  position: [56.81, 36.78]
  radius: 2.43
  speed: 0.56
  heading: -2.83
robots:
- id: lifter-0
  position: [62.41, 72.92]
  heading: -1.58
  speed: 0.98
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 3.56
  operating_cost: 2.18
  detection_range: 6.59
- id: allround-1
  position: [77.34, 91.55]
  heading: -0.84
  speed: 0.97
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 3.35
  operating_cost: 2.64
  detection_range: 11.33
- id: pusher-2
  position: [34.58, 49.18]
  heading: 3.05
  speed: 0.8
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.79
  operating_cost: 1.13
  detection_range: 13.74
- id: allround-3
  position: [6.01, 44.16]
  heading: -2.53
  speed: 1.13
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 2.94
  operating_cost: 3.4
  detection_range: 8.3
- id: gripper-4
  position: [5.45, 98.12]
  heading: -2.94
  speed: 1.28
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.03
  detection_range: 12.35
- id: gripper-5
  position: [68.47, 98.38]
  heading: 1.4
  speed: 1.05
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.11
  operating_cost: 1.09
  detection_range: 13.58
parts:
- id: p0
  position: [93.96, 50.37]
  radius: 1.89
  weight: 2.45
  effort: 1.88
  capability: grip
- id: p1
  position: [96.7, 3.91]
  radius: 1.11
  weight: 2.11
  effort: 1.09
  capability: lift
- id: p2
  position: [29.39, 45.58]
  radius: 1.77
  weight: 3.03
  effort: 0.74
  capability: lift
- id: p3
  position: [4.85, 69.83]
  radius: 0.78
  weight: 2.53
  effort: 0.99
  capability: push
- id: p4
  position: [14.05, 24.28]
  radius: 1.06
  weight: 3.53
  effort: 0.66
  capability: push
- id: p5
  position: [72.51, 35.24]
  radius: 1.17
  weight: 4.66
  effort: 1.31
  capability: push
- id: p6
  position: [24.59, 37.04]
  radius: 0.93
  weight: 7.23
  effort: 0.79
  capability: push
- id: p7
  position: [80.95, 18.87]
  radius: 1.19
  weight: 1.07
  effort: 1.05
  capability: lift
- id: p8
  position: [51.1, 63.2]
  radius: 1.48
  weight: 2.65
  effort: 1.72
  capability: push
- id: p9
  position: [88.7, 4.53]
  radius: 0.98
  weight: 0.59
  effort: 16.17
  capability: lift
- id: p10
  position: [90.03, 34.62]
  radius: 1.6
  weight: 3.8
  effort: 1.39
  capability: grip
- id: p11
  position: [94.36, 15.6]
  radius: 1.63
  weight: 0.46
  effort: 1.5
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
- [p0, p11]
