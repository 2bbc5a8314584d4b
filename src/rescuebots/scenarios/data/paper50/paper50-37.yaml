name: paper50-37
description: 'generated: graph chain, 3 robots, 11 parts, 4 obstacles, 1 moving'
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
  position: [59.66, 88.27]
  radius: 2.33
  speed: 0.49
  heading: 1.87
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
  position: [52.26, 64.86]
  radius: 1.36
  weight: 1.47
  effort: 0.55
  capability: push
- id: p1
  position: [43.61, 93.95]
  radius: 1.47
  weight: 2.6
  effort: 1.71
  capability: lift
- id: p2
  position: [6.32, 6.25]
  radius: 1.43
  weight: 1.38
  effort: 1.5
  capability: grip
- id: p3
  position: [15.99, 28.69]
  radius: 1.82
  weight: 0.47
  effort: 0.78
  capability: grip
- id: p4
  position: [97.0, 17.76]
  radius: 1.15
  weight: 1.11
  effort: 1.8
  capability: lift
- id: p5
  position: [73.57, 11.77]
  weight: 2.15
  effort: 0.65
  capability: lift
- id: p6
  position: [69.63, 31.84]
  radius: 0.51
  weight: 6.24
  effort: 1.2
  capability: push
- id: p7
  position: [74.37, 84.36]
  radius: 1.35
  weight: 0.86
  effort: 0.62
  capability: grip
- id: p8
  position: [23.2, 37.14]
  radius: 1.72
  weight: 2.87
  effort: 4.32
  capability: lift
- id: p9
  position: [62.76, 10.3]
  radius: 1.49
  weight: 1.63
  effort: 5.43
  capability: lift
- id: p10
  position: [25.67, 30.62]
  radius: 1.29
  weight: 0.95
  effort: 0.98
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
