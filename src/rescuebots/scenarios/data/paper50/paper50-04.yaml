name: paper50-04
description: 'generated: graph random, 8 robots, 6 parts, 6 obstacles, 1 moving'
goal:
  position: [54.34, 67.0]
  radius: 5.67
obstacles:
- id: c0
  shape: circle
  position: [12.6, 82.17]
  radius: 3.26
- id: c1
  shape: circle
  position: [15.35, 88.86]
  radius: 5.92
- id: c2
  shape: circle
  position: [78.15, 63.8]
  radius: 5.42
- id: c4
  shape: circle
  position: [66.24, 88.8]
  radius: 2.12
- id: c5
  shape: circle
  position: [23.93, 21.89]
  radius: 3.04
- id: b6
  shape: rect
  min: [85.25, 15.18]
  max: [88.02, 18.2]
dynamic_obstacles:
- id: d0
  position: [61.52, 75.17]
  radius: 1.34
  speed: 0.46
  heading: 1.96
  motion: random_walk
robots:
- id: pusher-0
  position: [65.33, 8.77]
  heading: -3.07
  speed: 1.15
  turn_rate: 0.57
  capabilities: [push]
  capacity: 3.29
  operating_cost: 0.98
  detection_range: 6.16
- id: pusher-1
  position: [22.06, 70.01]
  heading: -1.35
  speed: 1.17
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.22
  operating_cost: 1.07
  detection_range: 7.91
- id: gripper-2
  position: [89.25, 59.05]
  heading: 1.28
  speed: 1.5
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 1.14
  detection_range: 13.4
- id: allround-3
  position: [36.0, 88.95]
  heading: -0.75
  speed: 1.1
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.75
  detection_range: 6.34
- id: pusher-4
  position: [81.07, 74.98]
  heading: 0.82
  speed: 0.88
  turn_rate: 0.32
  capabilities: [push]
  capacity: 2.9
  operating_cost: 1.0
  detection_range: 12.51
- id: allround-5
  position: [23.74, 58.09]
  heading: 0.14
  speed: 0.83
  turn_rate: 0.38
  capabilities: [push, grip, lift]
  capacity: 2.82
  operating_cost: 3.13
  detection_range: 10.71
- id: lifter-6
  position: [34.7, 29.41]
  heading: 3.06
  speed: 0.76
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 5.62
  operating_cost: 2.29
  detection_range: 8.3
- id: allround-7
  position: [93.59, 82.34]
  heading: 2.33
  speed: 1.02
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.21
  operating_cost: 3.42
  detection_range: 11.65
parts:
- id: p0
  position: [5.94, 85.36]
  radius: 1.29
  weight: 8.34
  effort: 1.78
  capability: push
- id: p1
  position: [84.5, 34.22]
  radius: 1.69
  weight: 3.42
  effort: 0.89
  capability: push
- id: p2
  position: [16.99, 25.2]
  radius: 0.78
  weight: 1.63
  effort: 1.88
  capability: grip
- id: p3
  position: [74.62, 94.84]
  radius: 1.7
  weight: 6.09
  effort: 0.89
  capability: push
- id: p4
  position: [42.43, 94.09]
  radius: 0.6
  weight: 5.24
  effort: 1.98
  capability: push
- id: p5
  position: [81.41, 15.11]
  radius: 1.39
  weight: 0.35
  effort: 20.22
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p1, p4]
- [p0, p5]
- [p5, p3]
- [p5, p2]
- [p4, p0]
