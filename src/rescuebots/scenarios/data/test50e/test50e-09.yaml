name: test50e-09
description: 'generated: graph star, 7 robots, 11 parts, 1 obstacles, 3 moving'
goal:
  position: [44.07, 60.81]
  radius: 7.99
obstacles:
- id: b0
  shape: rect
  min: [13.86, 26.04]
  max: [20.59, 34.86]
dynamic_obstacles:
- id: d0
  position: [7.01, 25.32]
  radius: 1.27
  speed: 0.66
  heading: 1.57
- id: d1
  position: [34.33, 52.03]
  radius: 1.17
  speed: 0.35
  heading: -3.04
  motion: random_walk
- id: d2
  position: [58.51, 40.34]
  radius: 1.87
  speed: 0.21
  heading: 0.52
  motion: random_walk
robots:
- id: allround-0
  position: [68.46, 74.26]
  heading: 2.84
  speed: 1.13
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 2.94
  detection_range: 9.07
- id: pusher-1
  position: [96.84, 66.68]
  heading: 1.14
  speed: 1.28
  turn_rate: 0.75
  capabilities: [push]
  capacity: 3.07
  operating_cost: 1.14
  detection_range: 10.41
- id: lifter-2
  position: [70.55, 77.22]
  heading: 1.07
  speed: 0.72
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.23
  operating_cost: 1.7
  detection_range: 11.39
- id: gripper-3
  position: [79.77, 46.79]
  heading: -1.65
  speed: 1.22
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.35
  operating_cost: 1.1
  detection_range: 10.04
- id: lifter-4
  position: [80.37, 95.27]
  heading: 2.59
  speed: 0.71
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 3.3
  operating_cost: 1.96
  detection_range: 11.5
- id: gripper-5
  position: [56.71, 72.26]
  heading: 0.37
  speed: 1.17
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.85
  operating_cost: 0.94
  detection_range: 9.44
- id: gripper-6
  position: [71.81, 14.56]
  heading: -0.09
  speed: 1.41
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 0.91
  detection_range: 9.42
parts:
- id: p0
  position: [94.75, 64.25]
  radius: 1.16
  weight: 3.64
  effort: 0.6
  capability: grip
- id: p1
  position: [58.54, 14.58]
  radius: 1.3
  weight: 2.42
  effort: 0.83
  capability: lift
- id: p2
  position: [74.0, 45.89]
  radius: 1.64
  weight: 2.33
  effort: 1.77
  capability: push
- id: p3
  position: [90.71, 87.19]
  radius: 1.44
  weight: 2.63
  effort: 1.88
  capability: lift
- id: p4
  position: [86.33, 63.61]
  radius: 1.38
  weight: 0.42
  effort: 0.52
  capability: grip
- id: p5
  position: [89.32, 66.51]
  radius: 1.68
  weight: 0.49
  effort: 1.25
  capability: lift
- id: p6
  position: [37.34, 39.87]
  radius: 1.34
  weight: 5.98
  effort: 2.06
  capability: push
- id: p7
  position: [74.5, 2.76]
  radius: 1.45
  weight: 5.57
  effort: 1.81
  capability: push
- id: p8
  position: [59.36, 32.59]
  radius: 0.93
  weight: 5.5
  effort: 1.78
  capability: lift
- id: p9
  position: [49.1, 85.63]
  radius: 1.82
  weight: 3.3
  effort: 1.31
  capability: grip
- id: p10
  position: [25.53, 67.28]
  radius: 1.5
  weight: 0.46
  effort: 0.87
  capability: push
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
