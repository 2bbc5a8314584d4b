name: paper50-37
description: 'generated: graph chain, 3 robots, 11 parts, 4 obstacles, 2 moving'
goal:
  position: [44.69, 37.97]
  radius: 6.42
obstacles:
- id: c0
  shape: circle
  position: [7.65, 48.57]
  radius: 2.95
- id: b1
  shape: rect
  min: [45.93, 22.69]
  max: [57.26, 25.67]
- id: c2
  shape: circle
  position: [50.12, 16.07]
  radius: 5.65
- id: b3
  shape: rect
  min: [20.67, 81.88]
  max: [32.04, 86.66]
dynamic_obstacles:
- id: d0
  position: [69.37, 32.08]
  radius: 1.15
  speed: 0.65
  heading: 2.27
- id: d1
  position: [62.74, 10.35]
  radius: 1.55
  speed: 0.35
  heading: -1.28
  motion: random_walk
robots:
- id: pusher-0
  position: [79.01, 63.53]
  heading: 0.94
  speed: 0.91
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.77
  operating_cost: 1.13
  detection_range: 12.39
- id: lifter-1
  position: [85.17, 53.73]
  heading: -1.83
  speed: 0.74
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 3.22
  operating_cost: 1.67
  detection_range: 8.0
- id: gripper-2
  position: [84.0, 26.81]
  heading: -1.81
  speed: 1.56
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 0.96
  detection_range: 7.35
parts:
- id: p0
  position: [79.53, 45.81]
  radius: 1.67
  weight: 1.47
  effort: 0.55
  capability: push
- id: p1
  position: [80.14, 12.5]
  radius: 1.71
  weight: 1.98
  effort: 1.68
  capability: lift
- id: p2
  position: [18.61, 65.06]
  radius: 1.94
  weight: 1.03
  effort: 1.06
  capability: grip
- id: p3
  position: [29.35, 57.37]
  radius: 1.43
  weight: 1.05
  effort: 1.32
  capability: grip
- id: p4
  position: [52.62, 52.24]
  radius: 1.82
  weight: 0.51
  effort: 1.71
  capability: grip
- id: p5
  position: [64.8, 43.63]
  radius: 1.56
  weight: 1.27
  effort: 1.8
  capability: push
- id: p6
  position: [93.46, 6.84]
  radius: 2.0
  weight: 2.15
  effort: 0.65
  capability: lift
- id: p7
  position: [29.12, 15.06]
  radius: 0.52
  weight: 0.67
  effort: 1.22
  capability: grip
- id: p8
  position: [28.1, 49.94]
  radius: 0.51
  weight: 0.83
  effort: 1.26
  capability: grip
- id: p9
  position: [43.68, 96.71]
  radius: 1.45
  weight: 1.74
  effort: 0.62
  capability: lift
- id: p10
  position: [17.66, 73.57]
  radius: 1.01
  weight: 1.24
  effort: 1.82
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
- [p9, p10]
