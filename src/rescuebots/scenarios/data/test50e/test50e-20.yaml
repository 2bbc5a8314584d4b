name: test50e-20
description: 'generated: graph tree, 3 robots, 11 parts, 4 obstacles, 1 moving'
goal:
  position: [49.47, 30.23]
  radius: 6.96
obstacles:
- id: b0
  shape: rect
  min: [15.38, 62.15]
  max: [21.35, 67.1]
- id: c1
  shape: circle
  position: [49.08, 87.63]
  radius: 3.11
- id: b2
  shape: rect
  min: [0.76, 80.94]
  max: [8.91, 88.44]
- id: c3
  shape: circle
  position: [6.28, 55.85]
  radius: 3.54
dynamic_obstacles:
- id: d0
  position: [11.67, 61.72]
  radius: 2.25
  speed: 0.62
  heading: 2.5
robots:
- id: pusher-0
  position: [37.53, 93.81]
  heading: 1.84
  speed: 1.2
  turn_rate: 0.57
  capabilities: [push]
  capacity: 3.82
  operating_cost: 1.02
  detection_range: 13.17
- id: gripper-1
  position: [26.91, 69.28]
  heading: 1.94
  speed: 1.19
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.71
  operating_cost: 0.87
  detection_range: 11.55
- id: lifter-2
  position: [96.79, 11.01]
  heading: 2.74
  speed: 0.67
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 5.79
  operating_cost: 1.98
  detection_range: 7.74
parts:
- id: p0
  position: [93.76, 63.3]
  radius: 1.81
  weight: 4.6
  effort: 1.04
  capability: lift
- id: p1
  position: [90.83, 78.05]
  radius: 0.8
  weight: 3.3
  effort: 4.72
  capability: push
- id: p2
  position: [30.79, 91.98]
  radius: 1.23
  weight: 5.06
  effort: 0.74
  capability: push
- id: p3
  position: [25.26, 40.5]
  radius: 1.38
  weight: 8.75
  effort: 1.28
  capability: push
- id: p4
  position: [86.6, 56.97]
  radius: 1.41
  weight: 8.34
  effort: 0.6
  capability: push
- id: p5
  position: [56.5, 6.49]
  radius: 1.52
  weight: 7.74
  effort: 1.6
  capability: push
- id: p6
  position: [9.75, 24.27]
  radius: 1.25
  weight: 1.25
  effort: 4.97
  capability: grip
- id: p7
  position: [92.99, 87.3]
  radius: 1.71
  weight: 1.96
  effort: 1.97
  capability: lift
- id: p8
  position: [28.09, 10.22]
  radius: 1.05
  weight: 1.49
  effort: 0.62
  capability: grip
- id: p9
  position: [71.24, 10.6]
  radius: 1.11
  weight: 0.75
  effort: 23.31
  capability: lift
- id: p10
  position: [73.93, 95.16]
  radius: 0.83
  weight: 6.76
  effort: 1.28
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p2, p4]
- [p3, p5]
- [p5, p6]
- [p0, p7]
- [p0, p8]
- [p7, p9]
- [p5, p10]
