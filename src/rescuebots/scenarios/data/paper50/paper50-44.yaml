name: paper50-44
description: 'generated: graph tree, 5 robots, 9 parts, 6 obstacles, 1 moving'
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
  position: [81.54, 88.55]
  radius: 1.36
  speed: 0.32
  heading: 1.24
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
  position: [24.3, 77.49]
  radius: 1.58
  weight: 1.01
  effort: 0.54
  capability: push
- id: p1
  position: [57.89, 89.44]
  radius: 1.94
  weight: 6.96
  effort: 1.26
  capability: push
- id: p2
  position: [36.71, 37.23]
  radius: 1.15
  weight: 4.32
  effort: 1.07
  capability: lift
- id: p3
  position: [8.68, 34.23]
  radius: 0.59
  weight: 7.06
  effort: 1.75
  capability: push
- id: p4
  position: [78.91, 23.82]
  radius: 1.63
  weight: 0.69
  effort: 1.03
  capability: lift
- id: p5
  position: [54.08, 92.64]
  radius: 1.09
  weight: 3.13
  effort: 3.69
  capability: lift
- id: p6
  position: [52.23, 72.63]
  radius: 1.14
  weight: 0.79
  effort: 1.25
  capability: lift
- id: p7
  position: [56.11, 28.62]
  radius: 0.72
  weight: 1.78
  effort: 0.74
  capability: lift
- id: p8
  position: [75.27, 14.22]
  radius: 1.98
  weight: 3.13
  effort: 1.71
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p3, p4]
- [p2, p5]
- [p3, p6]
- [p3, p7]
- [p4, p8]
