name: test50e-04
description: 'generated: graph random, 5 robots, 7 parts, 8 obstacles, 3 moving'
goal:
  position: [66.75, 66.03]
  radius: 6.93
obstacles:
- id: b0
  shape: rect
  min: [2.41, 36.77]
  max: [12.91, 46.19]
- id: c1
  shape: circle
  position: [6.67, 75.42]
  radius: 2.4
- id: b2
  shape: rect
  min: [49.27, 89.35]
  max: [54.12, 98.49]
- id: c3
  shape: circle
  position: [20.92, 37.24]
  radius: 4.98
- id: c4
  shape: circle
  position: [34.79, 61.33]
  radius: 2.16
- id: c5
  shape: circle
  position: [37.84, 24.41]
  radius: 2.43
- id: c6
  shape: circle
  position: [31.18, 10.9]
  radius: 5.58
- id: b7
  shape: rect
  min: [25.78, 30.66]
  max: [38.0, 33.41]
dynamic_obstacles:
- id: d0
  position: [60.19, 77.64]
  radius: 2.29
  speed: 0.77
  heading: 2.03
  motion: random_walk
- id: d1
  position: [14.19, 24.64]
  radius: 2.23
  speed: 0.43
  heading: 3.06
- id: d2
  position: [30.44, 82.66]
  radius: 1.83
  speed: 0.78
  heading: -1.39
robots:
- id: pusher-0
  position: [4.53, 92.39]
  heading: 0.1
  speed: 1.26
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.67
  operating_cost: 1.06
  detection_range: 10.67
- id: pusher-1
  position: [63.18, 89.95]
  heading: 2.9
  speed: 1.27
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.32
  operating_cost: 0.88
  detection_range: 9.91
- id: allround-2
  position: [89.39, 96.95]
  heading: 0.83
  speed: 1.17
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.15
  operating_cost: 2.42
  detection_range: 6.4
- id: lifter-3
  position: [76.03, 58.37]
  heading: -0.44
  speed: 0.6
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 4.33
  operating_cost: 1.98
  detection_range: 7.7
- id: gripper-4
  position: [12.42, 79.46]
  heading: 1.76
  speed: 1.25
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.97
  detection_range: 13.61
parts:
- id: p0
  position: [88.77, 43.66]
  radius: 0.98
  weight: 3.8
  effort: 3.41
  capability: lift
- id: p1
  position: [86.08, 63.11]
  radius: 0.83
  weight: 2.82
  effort: 1.81
  capability: grip
- id: p2
  position: [85.0, 93.77]
  radius: 1.38
  weight: 4.11
  effort: 1.43
  capability: lift
- id: p3
  position: [17.52, 88.83]
  radius: 1.21
  weight: 1.29
  effort: 0.59
  capability: push
- id: p4
  position: [79.75, 52.92]
  radius: 0.81
  weight: 6.92
  effort: 1.98
  capability: lift
- id: p5
  position: [66.12, 29.04]
  radius: 0.99
  weight: 4.26
  effort: 0.94
  capability: lift
- id: p6
  position: [6.12, 97.49]
  radius: 0.9
  weight: 3.3
  effort: 0.96
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p1, p4]
- [p1, p5]
- [p5, p6]
- [p4, p0]
- [p0, p5]
