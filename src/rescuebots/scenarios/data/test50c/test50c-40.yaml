name: test50c-40
description: 'generated: graph random, 3 robots, 12 parts, 1 obstacles, 1 moving'
goal:
  position: [50.98, 67.18]
  radius: 5.05
obstacles:
- id: b0
  shape: rect
  min: [4.85, 54.81]
  max: [7.15, 65.95]
dynamic_obstacles:
- id: d0
  position: [69.31, 64.38]
  radius: 2.39
  speed: 0.63
  heading: 3.1
  motion: random_walk
robots:
- id: gripper-0
  position: [45.33, 91.6]
  heading: -2.77
  speed: 1.26
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.47
  operating_cost: 0.85
  detection_range: 6.52
- id: pusher-1
  position: [63.55, 2.44]
  heading: 1.42
  speed: 1.12
  turn_rate: 0.56
  capabilities: [push]
  capacity: 3.08
  operating_cost: 0.98
  detection_range: 13.26
- id: lifter-2
  position: [94.32, 70.3]
  heading: 0.98
  speed: 0.83
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 5.53
  operating_cost: 1.64
  detection_range: 12.8
parts:
- id: p0
  position: [68.74, 36.4]
  radius: 0.82
  weight: 1.16
  effort: 4.22
  capability: grip
- id: p1
  position: [27.46, 73.47]
  radius: 1.85
  weight: 3.34
  effort: 1.74
  capability: push
- id: p2
  position: [14.58, 90.73]
  radius: 1.78
  weight: 0.41
  effort: 11.21
  capability: grip
- id: p3
  position: [85.68, 59.91]
  radius: 1.34
  weight: 0.49
  effort: 1.74
  capability: lift
- id: p4
  position: [61.35, 12.92]
  radius: 1.58
  weight: 4.4
  effort: 0.86
  capability: lift
- id: p5
  position: [95.53, 42.71]
  radius: 0.79
  weight: 6.06
  effort: 1.8
  capability: push
- id: p6
  position: [7.82, 46.48]
  radius: 1.48
  weight: 2.71
  effort: 1.83
  capability: push
- id: p7
  position: [94.58, 28.13]
  radius: 0.63
  weight: 1.05
  effort: 0.56
  capability: grip
- id: p8
  position: [83.87, 80.36]
  radius: 1.16
  weight: 0.58
  effort: 1.17
  capability: grip
- id: p9
  position: [22.57, 91.37]
  radius: 1.21
  weight: 0.58
  effort: 1.76
  capability: grip
- id: p10
  position: [95.47, 4.18]
  radius: 1.93
  weight: 1.94
  effort: 1.03
  capability: push
- id: p11
  position: [31.67, 22.72]
  radius: 1.11
  weight: 2.44
  effort: 5.78
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p3, p4]
- [p0, p5]
- [p1, p6]
- [p5, p7]
- [p4, p8]
- [p4, p9]
- [p0, p10]
- [p10, p11]
- [p4, p6]
- [p2, p3]
- [p5, p8]
