name: paper50-44
description: 'generated: graph tree, 5 robots, 9 parts, 6 obstacles, 3 moving'
goal:
  position: [66.75, 69.81]
  radius: 6.23
obstacles:
- id: c0
  shape: circle
  position: [6.88, 10.45]
  radius: 5.13
- id: c1
  shape: circle
  position: [82.52, 34.52]
  radius: 4.7
- id: c2
  shape: circle
  position: [64.59, 29.34]
  radius: 3.89
- id: c3
  shape: circle
  position: [49.26, 38.94]
  radius: 2.77
- id: c4
  shape: circle
  position: [64.15, 41.67]
  radius: 2.59
- id: c5
  shape: circle
  position: [57.49, 39.45]
  radius: 5.88
dynamic_obstacles:
- id: d0
  position: [72.33, 55.98]
  radius: 1.78
  speed: 0.37
  heading: 1.69
- id: d1
  position: [54.66, 52.72]
  radius: 2.13
  speed: 0.69
  heading: -1.61
  motion: random_walk
- id: d2
  position: [22.2, 68.38]
  radius: 2.36
  speed: 0.26
  heading: 0.35
  motion: random_walk
robots:
- id: allround-0
  position: [39.22, 40.1]
  heading: 1.38
  speed: 1.18
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 3.47
  operating_cost: 2.57
  detection_range: 12.23
- id: lifter-1
  position: [66.07, 49.12]
  heading: -2.58
  speed: 0.88
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.62
  operating_cost: 2.13
  detection_range: 11.01
- id: allround-2
  position: [13.11, 71.91]
  heading: 0.23
  speed: 0.88
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 2.94
  detection_range: 12.34
- id: pusher-3
  position: [32.33, 49.53]
  heading: 1.42
  speed: 0.94
  turn_rate: 0.78
  capabilities: [push]
  capacity: 3.66
  operating_cost: 0.91
  detection_range: 7.61
- id: gripper-4
  position: [4.78, 66.5]
  heading: 2.12
  speed: 1.25
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.4
  operating_cost: 1.09
  detection_range: 7.1
parts:
- id: p0
  position: [44.96, 17.75]
  radius: 1.17
  weight: 1.01
  effort: 0.54
  capability: push
- id: p1
  position: [82.15, 16.54]
  radius: 1.26
  weight: 0.94
  effort: 1.86
  capability: push
- id: p2
  position: [28.98, 56.43]
  radius: 0.77
  weight: 1.09
  effort: 0.85
  capability: lift
- id: p3
  position: [88.01, 79.43]
  radius: 0.6
  weight: 3.06
  effort: 1.15
  capability: grip
- id: p4
  position: [61.93, 96.14]
  radius: 1.64
  weight: 1.31
  effort: 0.59
  capability: grip
- id: p5
  position: [24.39, 77.39]
  radius: 1.74
  weight: 0.69
  effort: 1.03
  capability: lift
- id: p6
  position: [58.11, 90.57]
  radius: 0.59
  weight: 3.16
  effort: 1.11
  capability: push
- id: p7
  position: [36.9, 37.41]
  radius: 1.83
  weight: 1.59
  effort: 1.79
  capability: lift
- id: p8
  position: [9.86, 34.68]
  radius: 1.97
  weight: 2.17
  effort: 1.14
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p3, p4]
- [p3, p5]
- [p1, p6]
- [p3, p7]
- [p4, p8]
