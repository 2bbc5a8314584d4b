name: test50d-19
description: 'generated: graph chain, 10 robots, 7 parts, 5 obstacles, 1 moving'
goal:
  position: [48.73, 69.55]
  radius: 6.51
obstacles:
- id: c0
  shape: circle
  position: [21.37, 51.14]
  radius: 5.48
- id: c1
  shape: circle
  position: [69.61, 53.74]
  radius: 3.47
- id: c2
  shape: circle
  position: [7.13, 4.52]
  radius: 3.73
- id: b3
  shape: rect
  min: [46.02, 48.76]
  max: [51.09, 54.34]
- id: c4
  shape: circle
  position: [69.39, 17.92]
  radius: 5.19
dynamic_obstacles:
- id: d0
  position: [23.48, 76.55]
  radius: 2.33
  speed: 0.24
  heading: 1.58
  motion: random_walk
robots:
- id: allround-0
  position: [82.75, 16.8]
  heading: -2.23
  speed: 1.1
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 2.64
  operating_cost: 3.1
  detection_range: 6.69
- id: lifter-1
  position: [48.47, 6.19]
  heading: -1.59
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 1.9
  detection_range: 12.69
- id: pusher-2
  position: [8.53, 78.89]
  heading: -2.57
  speed: 1.28
  turn_rate: 0.61
  capabilities: [push]
  capacity: 3.37
  operating_cost: 1.13
  detection_range: 10.88
- id: gripper-3
  position: [54.32, 80.43]
  heading: 0.65
  speed: 1.1
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 0.96
  detection_range: 13.95
- id: lifter-4
  position: [93.52, 16.23]
  heading: 1.39
  speed: 0.64
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 5.38
  operating_cost: 1.61
  detection_range: 12.79
- id: lifter-5
  position: [76.86, 60.96]
  heading: 0.16
  speed: 0.71
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 4.5
  operating_cost: 1.95
  detection_range: 13.31
- id: gripper-6
  position: [9.51, 55.04]
  heading: -2.73
  speed: 1.04
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.95
  operating_cost: 0.98
  detection_range: 13.35
- id: pusher-7
  position: [1.55, 27.73]
  heading: -2.84
  speed: 0.91
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.64
  operating_cost: 1.18
  detection_range: 9.47
- id: allround-8
  position: [85.35, 23.14]
  heading: 2.98
  speed: 1.18
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 3.24
  operating_cost: 2.99
  detection_range: 9.83
- id: gripper-9
  position: [82.24, 12.67]
  heading: 2.98
  speed: 1.04
  capabilities: [grip]
  capacity: 1.22
  operating_cost: 1.18
  detection_range: 11.92
parts:
- id: p0
  position: [97.3, 43.05]
  radius: 0.61
  weight: 2.97
  effort: 1.53
  capability: lift
- id: p1
  position: [48.43, 96.94]
  radius: 0.95
  weight: 4.0
  effort: 1.64
  capability: push
- id: p2
  position: [80.42, 74.22]
  radius: 0.81
  weight: 4.36
  effort: 2.62
  capability: lift
- id: p3
  position: [81.59, 87.37]
  radius: 1.87
  weight: 4.27
  effort: 1.17
  capability: push
- id: p4
  position: [49.51, 41.21]
  radius: 1.16
  weight: 4.95
  effort: 0.77
  capability: grip
- id: p5
  position: [94.76, 27.95]
  radius: 1.01
  weight: 3.92
  effort: 1.93
  capability: push
- id: p6
  position: [67.64, 78.65]
  radius: 1.78
  weight: 6.72
  effort: 1.64
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
