name: test50e-21
description: 'generated: graph star, 5 robots, 11 parts, 3 obstacles, 1 moving'
goal:
  position: [46.02, 30.37]
  radius: 7.2
obstacles:
- id: u-base
  shape: rect
  min: [10.44, 39.35]
  max: [28.44, 40.85]
- id: u-left
  shape: rect
  min: [8.94, 40.85]
  max: [10.44, 60.35]
- id: u-right
  shape: rect
  min: [28.44, 40.85]
  max: [29.94, 60.35]
dynamic_obstacles:
- id: d0
  position: [75.13, 51.17]
  radius: 2.25
  speed: 0.28
  heading: -1.47
  motion: random_walk
robots:
- id: lifter-0
  position: [64.08, 33.28]
  heading: -0.02
  speed: 0.86
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.03
  operating_cost: 1.84
  detection_range: 12.06
- id: gripper-1
  position: [44.13, 67.44]
  heading: 1.39
  speed: 1.38
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 0.87
  detection_range: 11.03
- id: allround-2
  position: [94.44, 8.22]
  heading: 0.17
  speed: 0.95
  capabilities: [push, grip, lift]
  capacity: 3.16
  operating_cost: 2.8
  detection_range: 11.72
- id: pusher-3
  position: [76.38, 95.69]
  heading: 1.65
  speed: 1.13
  turn_rate: 0.31
  capabilities: [push]
  capacity: 2.92
  operating_cost: 0.93
  detection_range: 7.58
- id: lifter-4
  position: [57.81, 30.04]
  heading: -2.12
  speed: 0.81
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 4.87
  operating_cost: 2.31
  detection_range: 9.49
parts:
- id: p0
  position: [74.1, 73.0]
  radius: 0.71
  weight: 3.84
  effort: 1.33
  capability: lift
- id: p1
  position: [19.53, 3.61]
  radius: 1.56
  weight: 9.08
  effort: 1.74
  capability: push
- id: p2
  position: [45.17, 44.21]
  radius: 0.71
  weight: 4.48
  effort: 3.4
  capability: push
- id: p3
  position: [54.54, 46.84]
  radius: 1.68
  weight: 2.98
  effort: 1.97
  capability: push
- id: p4
  position: [34.12, 19.3]
  radius: 1.51
  weight: 1.71
  effort: 0.53
  capability: grip
- id: p5
  position: [1.78, 57.9]
  radius: 0.56
  weight: 4.26
  effort: 1.94
  capability: lift
- id: p6
  position: [91.7, 26.9]
  radius: 1.31
  weight: 6.43
  effort: 2.0
  capability: push
- id: p7
  position: [11.19, 91.25]
  radius: 0.87
  weight: 6.96
  effort: 2.64
  capability: lift
- id: p8
  position: [65.91, 12.3]
  radius: 1.47
  weight: 6.35
  effort: 1.71
  capability: push
- id: p9
  position: [81.73, 72.58]
  radius: 1.63
  weight: 3.12
  effort: 0.64
  capability: lift
- id: p10
  position: [36.01, 56.59]
  radius: 1.29
  weight: 4.76
  effort: 1.76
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
