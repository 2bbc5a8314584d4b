name: test50-34
description: 'generated: graph random, 3 robots, 6 parts, 7 obstacles, 2 moving'
goal:
  position: [60.02, 39.61]
  radius: 7.14
obstacles:
- id: c0
  shape: circle
  position: [17.36, 64.24]
  radius: 2.15
- id: c1
  shape: circle
  position: [82.1, 84.24]
  radius: 5.48
- id: c2
  shape: circle
  position: [41.89, 16.54]
  radius: 3.33
- id: b3
  shape: rect
  min: [85.71, 30.71]
  max: [91.92, 42.18]
- id: c4
  shape: circle
  position: [72.01, 72.73]
  radius: 4.54
- id: c5
  shape: circle
  position: [45.43, 61.5]
  radius: 2.31
- id: c6
  shape: circle
  position: [50.26, 16.6]
  radius: 5.61
dynamic_obstacles:
- id: d0
  position: [79.16, 7.93]
  radius: 1.91
  speed: 0.69
  heading: 0.51
  motion: random_walk
- id: d1
  position: [75.89, 30.15]
  radius: 2.04
  speed: 0.3
  heading: -1.38
robots:
- id: pusher-0
  position: [54.37, 53.57]
  heading: -2.47
  speed: 0.83
  turn_rate: 0.65
  capabilities: [push]
  capacity: 2.98
  operating_cost: 1.16
  detection_range: 8.0
- id: lifter-1
  position: [2.32, 51.11]
  heading: -0.89
  speed: 0.92
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 4.57
  operating_cost: 2.26
  detection_range: 13.02
- id: gripper-2
  position: [16.35, 20.34]
  heading: -0.43
  speed: 1.37
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.73
  operating_cost: 0.86
  detection_range: 8.56
parts:
- id: p0
  position: [62.73, 67.81]
  radius: 1.87
  weight: 1.48
  effort: 1.83
  capability: push
- id: p1
  position: [81.96, 36.14]
  radius: 1.19
  weight: 1.98
  effort: 1.18
  capability: lift
- id: p2
  position: [31.85, 21.28]
  radius: 1.67
  weight: 4.27
  effort: 0.86
  capability: lift
- id: p3
  position: [50.09, 74.36]
  radius: 1.4
  weight: 4.7
  effort: 1.26
  capability: push
- id: p4
  position: [73.22, 83.5]
  radius: 1.16
  weight: 6.59
  effort: 1.06
  capability: push
- id: p5
  position: [58.27, 96.96]
  radius: 1.52
  weight: 2.37
  effort: 1.86
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p2, p4]
- [p2, p5]
- [p2, p3]
