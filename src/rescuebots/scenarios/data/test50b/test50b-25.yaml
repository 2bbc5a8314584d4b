name: test50b-25
description: 'generated: graph chain, 3 robots, 7 parts, 9 obstacles, 2 moving'
goal:
  position: [53.65, 30.68]
  radius: 7.34
obstacles:
- id: b0
  shape: rect
  min: [21.29, 59.38]
  max: [24.98, 64.8]
- id: b1
  shape: rect
  min: [44.04, 61.31]
  max: [52.65, 70.06]
- id: c2
  shape: circle
  position: [93.02, 20.31]
  radius: 5.88
- id: c3
  shape: circle
  position: [33.63, 13.64]
  radius: 3.37
- id: c4
  shape: circle
  position: [61.39, 56.17]
  radius: 5.99
- id: c5
  shape: circle
  position: [60.28, 94.66]
  radius: 4.7
- id: c6
  shape: circle
  position: [79.37, 28.58]
  radius: 5.82
- id: b7
  shape: rect
  min: [52.98, 49.49]
  max: [63.59, 60.17]
- id: b8
  shape: rect
  min: [44.91, 8.18]
  max: [53.06, 15.64]
dynamic_obstacles:
- id: d0
  position: [36.06, 62.41]
  radius: 1.81
  speed: 0.8
  heading: 1.93
- id: d1
  position: [66.74, 68.61]
  radius: 2.39
  speed: 0.27
  heading: 1.71
robots:
- id: gripper-0
  position: [60.49, 45.8]
  heading: -1.4
  speed: 1.05
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 1.19
  detection_range: 13.27
- id: lifter-1
  position: [71.6, 65.26]
  heading: -1.01
  speed: 0.79
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 3.25
  operating_cost: 2.4
  detection_range: 9.96
- id: pusher-2
  position: [62.3, 11.92]
  heading: 0.31
  speed: 1.29
  capabilities: [push]
  capacity: 2.34
  operating_cost: 1.07
  detection_range: 9.78
parts:
- id: p0
  position: [88.22, 36.26]
  radius: 0.6
  weight: 2.9
  effort: 0.61
  capability: lift
- id: p1
  position: [38.02, 28.85]
  radius: 1.29
  weight: 2.71
  effort: 1.65
  capability: push
- id: p2
  position: [21.49, 54.82]
  radius: 1.72
  weight: 0.96
  effort: 1.48
  capability: grip
- id: p3
  position: [31.43, 97.72]
  radius: 1.25
  weight: 0.77
  effort: 0.86
  capability: grip
- id: p4
  position: [74.25, 40.17]
  radius: 1.15
  weight: 0.49
  effort: 0.89
  capability: lift
- id: p5
  position: [11.55, 82.96]
  radius: 1.75
  weight: 0.75
  effort: 1.59
  capability: grip
- id: p6
  position: [10.66, 51.48]
  radius: 1.5
  weight: 0.92
  effort: 1.95
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
