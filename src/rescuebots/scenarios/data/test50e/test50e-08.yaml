name: test50e-08
description: 'generated: graph tree, 3 robots, 3 parts, 6 obstacles, 0 moving'
goal:
  position: [50.52, 60.3]
  radius: 5.54
obstacles:
- id: c0
  shape: circle
  position: [17.45, 76.79]
  radius: 5.75
- id: c1
  shape: circle
  position: [8.33, 27.97]
  radius: 4.27
- id: b2
  shape: rect
  min: [7.27, 64.52]
  max: [17.72, 67.22]
- id: c3
  shape: circle
  position: [32.4, 60.49]
  radius: 2.92
- id: b4
  shape: rect
  min: [84.39, 60.67]
  max: [91.55, 66.43]
- id: b5
  shape: rect
  min: [92.93, 80.1]
  max: [99.01, 83.97]
robots:
- id: gripper-0
  position: [71.03, 13.48]
  heading: -1.05
  speed: 1.28
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 0.95
  detection_range: 10.25
- id: pusher-1
  position: [90.69, 2.36]
  heading: -0.14
  speed: 1.22
  turn_rate: 0.49
  capabilities: [push]
  capacity: 2.49
  operating_cost: 1.13
  detection_range: 10.89
- id: lifter-2
  position: [40.9, 8.19]
  heading: -1.93
  speed: 0.64
  turn_rate: 0.49
  capabilities: [lift, push]
  capacity: 5.3
  operating_cost: 2.36
  detection_range: 6.06
parts:
- id: p0
  position: [76.39, 69.28]
  radius: 0.64
  weight: 1.04
  effort: 0.77
  capability: grip
- id: p1
  position: [46.25, 38.59]
  radius: 1.11
  weight: 4.91
  effort: 2.28
  capability: push
- id: p2
  position: [85.26, 80.72]
  radius: 1.91
  weight: 0.6
  effort: 10.8
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
