name: test50-32
description: 'generated: graph tree, 9 robots, 4 parts, 0 obstacles, 3 moving'
goal:
  position: [43.87, 60.48]
  radius: 5.57
dynamic_obstacles:
- id: d0
  position: [18.01, 27.7]
  radius: 2.15
  speed: 0.78
  heading: -2.01
  motion: random_walk
- id: d1
  position: [72.75, 28.31]
  radius: 1.78
  speed: 0.59
  heading: 3.12
- id: d2
  position: [46.22, 75.87]
  radius: 1.38
  speed: 0.32
  heading: 2.48
robots:
- id: pusher-0
  position: [25.3, 36.84]
  heading: -0.43
  speed: 1.07
  turn_rate: 0.52
  capabilities: [push]
  capacity: 2.22
  operating_cost: 0.91
  detection_range: 7.19
- id: lifter-1
  position: [62.36, 25.98]
  heading: -3.02
  speed: 0.8
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 4.84
  operating_cost: 2.14
  detection_range: 11.19
- id: lifter-2
  position: [83.65, 75.61]
  heading: -2.99
  speed: 0.68
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 4.61
  operating_cost: 2.39
  detection_range: 10.58
- id: gripper-3
  position: [40.69, 75.88]
  heading: -1.14
  speed: 1.22
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 1.04
  detection_range: 7.69
- id: gripper-4
  position: [3.68, 1.55]
  heading: -1.35
  speed: 1.43
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.75
  operating_cost: 0.87
  detection_range: 11.68
- id: pusher-5
  position: [53.82, 39.38]
  heading: -3.04
  speed: 0.92
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.01
  operating_cost: 1.05
  detection_range: 7.1
- id: allround-6
  position: [6.07, 12.75]
  heading: -1.62
  speed: 0.96
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 3.06
  operating_cost: 2.89
  detection_range: 13.61
- id: lifter-7
  position: [67.08, 63.39]
  heading: 1.35
  speed: 0.65
  capabilities: [lift, push]
  capacity: 3.48
  operating_cost: 2.23
  detection_range: 13.15
- id: lifter-8
  position: [93.45, 74.42]
  heading: -1.79
  speed: 0.74
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 4.3
  operating_cost: 1.9
  detection_range: 6.8
parts:
- id: p0
  position: [47.82, 10.56]
  radius: 0.51
  weight: 2.98
  effort: 1.55
  capability: grip
- id: p1
  position: [93.25, 24.85]
  radius: 0.66
  weight: 9.14
  effort: 1.46
  capability: push
- id: p2
  position: [68.32, 42.94]
  radius: 1.82
  weight: 3.17
  effort: 1.65
  capability: grip
- id: p3
  position: [40.73, 95.95]
  radius: 1.3
  weight: 6.82
  effort: 1.62
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
