name: test50e-34
description: 'generated: graph random, 7 robots, 10 parts, 7 obstacles, 3 moving'
goal:
  position: [68.21, 63.95]
  radius: 5.98
obstacles:
- id: c0
  shape: circle
  position: [8.91, 73.53]
  radius: 3.58
- id: b1
  shape: rect
  min: [34.34, 86.23]
  max: [39.48, 96.03]
- id: c2
  shape: circle
  position: [83.31, 44.07]
  radius: 3.49
- id: c3
  shape: circle
  position: [93.1, 48.22]
  radius: 3.81
- id: b4
  shape: rect
  min: [24.55, 0.32]
  max: [33.97, 5.88]
- id: c5
  shape: circle
  position: [42.56, 15.1]
  radius: 2.66
- id: b6
  shape: rect
  min: [13.93, 76.12]
  max: [19.08, 88.9]
dynamic_obstacles:
- id: d0
  position: [6.96, 52.5]
  radius: 1.43
  speed: 0.39
  heading: -2.06
  motion: random_walk
- id: d1
  position: [85.37, 61.06]
  radius: 1.5
  speed: 0.58
  heading: -1.49
- id: d2
  position: [21.77, 10.75]
  radius: 1.49
  speed: 0.24
  heading: 1.85
robots:
- id: gripper-0
  position: [56.75, 78.37]
  heading: -0.69
  speed: 1.39
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 1.13
  detection_range: 6.55
- id: lifter-1
  position: [79.95, 60.32]
  heading: 1.8
  speed: 0.91
  turn_rate: 0.49
  capabilities: [lift, push]
  capacity: 3.11
  operating_cost: 1.83
  detection_range: 7.37
- id: pusher-2
  position: [84.3, 52.45]
  heading: 2.85
  speed: 1.02
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.39
  operating_cost: 1.01
  detection_range: 11.03
- id: pusher-3
  position: [52.62, 19.86]
  heading: 0.23
  speed: 1.13
  turn_rate: 0.61
  capabilities: [push]
  capacity: 2.7
  operating_cost: 0.92
  detection_range: 12.68
- id: gripper-4
  position: [25.77, 13.84]
  heading: -2.07
  speed: 1.44
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 0.92
  detection_range: 9.12
- id: allround-5
  position: [62.95, 71.72]
  heading: 0.68
  speed: 0.81
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 2.2
  operating_cost: 2.77
  detection_range: 12.89
- id: pusher-6
  position: [37.17, 79.35]
  heading: -1.5
  speed: 1.14
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.73
  operating_cost: 0.98
  detection_range: 8.48
parts:
- id: p0
  position: [95.14, 33.71]
  radius: 0.78
  weight: 3.05
  effort: 1.31
  capability: grip
- id: p1
  position: [66.61, 91.48]
  radius: 0.68
  weight: 2.05
  effort: 0.97
  capability: lift
- id: p2
  position: [17.52, 70.1]
  radius: 1.12
  weight: 1.37
  effort: 1.3
  capability: push
- id: p3
  position: [15.46, 97.84]
  radius: 1.1
  weight: 0.46
  effort: 24.63
  capability: push
- id: p4
  position: [39.98, 50.59]
  radius: 0.55
  weight: 2.13
  effort: 1.44
  capability: push
- id: p5
  position: [1.81, 89.66]
  radius: 0.57
  weight: 7.1
  effort: 1.93
  capability: push
- id: p6
  position: [83.1, 34.1]
  radius: 0.55
  weight: 2.3
  effort: 3.27
  capability: lift
- id: p7
  position: [11.52, 34.8]
  radius: 1.26
  weight: 1.95
  effort: 1.11
  capability: push
- id: p8
  position: [61.49, 95.49]
  radius: 1.24
  weight: 6.04
  effort: 1.65
  capability: push
- id: p9
  position: [88.03, 58.03]
  radius: 1.17
  weight: 1.95
  effort: 1.95
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p3, p4]
- [p0, p5]
- [p2, p6]
- [p4, p7]
- [p7, p8]
- [p8, p9]
- [p1, p3]
- [p8, p0]
- [p8, p2]
- [p6, p4]
- [p8, p3]
