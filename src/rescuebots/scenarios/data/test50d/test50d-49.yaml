name: test50d-49
description: 'generated: graph chain, 7 robots, 8 parts, 5 obstacles, 3 moving'
goal:
  position: [60.87, 36.1]
  radius: 6.97
obstacles:
- id: b0
  shape: rect
  min: [21.55, 27.94]
  max: [34.48, 41.82]
- id: b1
  shape: rect
  min: [62.0, 88.77]
  max: [70.43, 99.94]
- id: b2
  shape: rect
  min: [19.81, 44.74]
  max: [27.35, 56.77]
- id: c3
  shape: circle
  position: [17.6, 31.98]
  radius: 2.39
- id: b4
  shape: rect
  min: [46.58, 49.81]
  max: [54.77, 52.25]
dynamic_obstacles:
- id: d0
  position: [15.2, 51.89]
  radius: 1.81
  speed: 0.69
  heading: -1.66
- id: d1
  position: [68.29, 11.23]
  radius: 2.14
  speed: 0.58
  heading: 0.49
  motion: random_walk
- id: d2
  position: [79.98, 81.64]
  radius: 2.5
  speed: 0.59
  heading: 1.25
  motion: random_walk
robots:
- id: gripper-0
  position: [77.5, 56.67]
  heading: -3.1
  speed: 1.19
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 1.05
  detection_range: 7.53
- id: lifter-1
  position: [76.34, 80.49]
  heading: 1.37
  speed: 0.83
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 3.7
  operating_cost: 2.04
  detection_range: 8.14
- id: pusher-2
  position: [70.94, 27.34]
  heading: 2.55
  speed: 1.08
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.24
  operating_cost: 0.93
  detection_range: 8.87
- id: gripper-3
  position: [65.38, 33.64]
  heading: -0.86
  speed: 1.27
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.8
  detection_range: 9.7
- id: pusher-4
  position: [20.29, 89.7]
  heading: 2.75
  speed: 1.2
  turn_rate: 0.63
  capabilities: [push]
  capacity: 3.38
  operating_cost: 0.88
  detection_range: 10.9
- id: allround-5
  position: [80.98, 68.56]
  heading: -1.88
  speed: 1.09
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 2.96
  detection_range: 10.72
- id: gripper-6
  position: [95.51, 34.2]
  heading: -0.8
  speed: 1.27
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.62
  operating_cost: 0.92
  detection_range: 11.56
parts:
- id: p0
  position: [20.2, 80.59]
  radius: 0.73
  weight: 1.34
  effort: 1.89
  capability: grip
- id: p1
  position: [76.24, 22.42]
  radius: 1.31
  weight: 1.23
  effort: 0.7
  capability: grip
- id: p2
  position: [41.42, 84.59]
  radius: 1.86
  weight: 0.99
  effort: 1.25
  capability: push
- id: p3
  position: [59.16, 49.64]
  radius: 1.88
  weight: 0.59
  effort: 0.57
  capability: push
- id: p4
  position: [69.03, 80.68]
  radius: 0.64
  weight: 3.06
  effort: 1.07
  capability: grip
- id: p5
  position: [19.15, 98.19]
  radius: 0.58
  weight: 0.49
  effort: 1.57
  capability: grip
- id: p6
  position: [16.54, 96.87]
  radius: 0.98
  weight: 5.46
  effort: 1.88
  capability: lift
- id: p7
  position: [21.5, 3.96]
  radius: 1.87
  weight: 3.23
  effort: 1.26
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
