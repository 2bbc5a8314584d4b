name: paper50-28
description: 'generated: graph random, 6 robots, 9 parts, 4 obstacles, 3 moving'
goal:
  position: [36.14, 42.18]
  radius: 7.47
obstacles:
- id: b0
  shape: rect
  min: [51.75, 77.26]
  max: [57.03, 79.84]
- id: c1
  shape: circle
  position: [42.83, 80.36]
  radius: 5.85
- id: c3
  shape: circle
  position: [69.42, 72.81]
  radius: 3.56
- id: b4
  shape: rect
  min: [11.71, 37.04]
  max: [22.48, 48.37]
dynamic_obstacles:
- id: d0
  position: [77.05, 49.46]
  radius: 1.21
  speed: 0.62
  heading: 0.42
  motion: random_walk
- id: d1
  position: [92.77, 3.25]
  radius: 1.57
  speed: 0.77
  heading: 1.14
- id: d2
  position: [95.61, 79.32]
  radius: 2.09
  speed: 0.43
  heading: 0.81
robots:
- id: lifter-0
  position: [26.82, 69.33]
  heading: -2.47
  speed: 0.75
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 4.45
  operating_cost: 2.08
  detection_range: 6.99
- id: allround-1
  position: [30.98, 26.3]
  heading: -1.33
  speed: 0.82
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 2.13
  operating_cost: 3.27
  detection_range: 13.8
- id: pusher-2
  position: [11.05, 29.46]
  heading: -0.43
  speed: 0.97
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.46
  operating_cost: 1.08
  detection_range: 7.76
- id: gripper-3
  position: [42.91, 92.09]
  heading: -2.88
  speed: 1.48
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.88
  detection_range: 6.24
- id: allround-4
  position: [48.97, 41.76]
  heading: 1.0
  speed: 1.1
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.22
  operating_cost: 3.16
  detection_range: 11.93
- id: lifter-5
  position: [93.76, 13.22]
  heading: -1.97
  speed: 0.9
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 5.31
  operating_cost: 1.92
  detection_range: 6.74
parts:
- id: p0
  position: [37.84, 92.5]
  radius: 0.91
  weight: 3.99
  effort: 1.91
  capability: lift
- id: p1
  position: [28.37, 29.18]
  radius: 1.41
  weight: 1.42
  effort: 0.59
  capability: push
- id: p2
  position: [92.92, 22.82]
  radius: 1.34
  weight: 3.93
  effort: 0.53
  capability: lift
- id: p3
  position: [81.73, 94.34]
  radius: 1.01
  weight: 9.29
  effort: 1.06
  capability: lift
- id: p4
  position: [61.08, 86.46]
  radius: 1.89
  weight: 1.8
  effort: 0.7
  capability: grip
- id: p5
  position: [41.39, 58.48]
  radius: 1.21
  weight: 1.16
  effort: 1.53
  capability: push
- id: p6
  position: [67.93, 9.23]
  radius: 1.93
  weight: 4.76
  effort: 0.61
  capability: grip
- id: p7
  position: [85.77, 66.54]
  radius: 0.71
  weight: 7.15
  effort: 1.2
  capability: push
- id: p8
  position: [92.57, 66.39]
  radius: 1.42
  weight: 1.76
  effort: 1.38
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p0, p4]
- [p1, p5]
- [p0, p6]
- [p0, p7]
- [p6, p8]
- [p8, p1]
- [p5, p6]
- [p7, p8]
