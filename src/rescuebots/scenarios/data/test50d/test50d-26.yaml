name: test50d-26
description: 'generated: graph tree, 3 robots, 9 parts, 8 obstacles, 1 moving'
goal:
  position: [30.2, 68.75]
  radius: 6.97
obstacles:
- id: c0
  shape: circle
  position: [62.98, 54.89]
  radius: 5.66
- id: c1
  shape: circle
  position: [75.37, 60.17]
  radius: 2.63
- id: b2
  shape: rect
  min: [57.68, 90.08]
  max: [62.95, 97.97]
- id: b4
  shape: rect
  min: [5.31, 62.64]
  max: [14.09, 68.5]
- id: b5
  shape: rect
  min: [50.65, 8.78]
  max: [61.29, 17.46]
- id: b6
  shape: rect
  min: [79.66, 23.14]
  max: [92.65, 35.83]
- id: b7
  shape: rect
  min: [79.77, 62.29]
  max: [89.02, 65.23]
- id: c8
  shape: circle
  position: [82.56, 18.34]
  radius: 3.37
dynamic_obstacles:
- id: d0
  position: [48.82, 27.61]
  radius: 2.35
  speed: 0.57
  heading: -0.3
robots:
- id: pusher-0
  position: [41.03, 74.4]
  heading: 1.52
  speed: 1.18
  turn_rate: 0.7
  capabilities: [push]
  capacity: 2.67
  operating_cost: 0.82
  detection_range: 6.89
- id: gripper-1
  position: [71.15, 72.32]
  heading: 0.22
  speed: 1.39
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.0
  detection_range: 13.98
- id: lifter-2
  position: [97.2, 25.4]
  heading: -2.89
  speed: 0.71
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 3.03
  operating_cost: 2.18
  detection_range: 12.64
parts:
- id: p0
  position: [2.04, 90.26]
  radius: 0.55
  weight: 3.28
  effort: 1.23
  capability: push
- id: p1
  position: [60.17, 3.36]
  radius: 1.52
  weight: 5.38
  effort: 0.52
  capability: push
- id: p2
  position: [52.55, 30.72]
  radius: 0.55
  weight: 1.76
  effort: 0.97
  capability: push
- id: p3
  position: [56.18, 64.83]
  radius: 0.79
  weight: 1.29
  effort: 6.76
  capability: lift
- id: p4
  position: [22.54, 5.89]
  radius: 1.77
  weight: 0.36
  effort: 15.22
  capability: grip
- id: p5
  position: [83.58, 77.61]
  radius: 1.05
  weight: 1.5
  effort: 1.83
  capability: lift
- id: p6
  position: [5.35, 57.41]
  radius: 1.65
  weight: 2.98
  effort: 1.1
  capability: lift
- id: p7
  position: [80.55, 39.05]
  radius: 1.35
  weight: 0.79
  effort: 0.77
  capability: push
- id: p8
  position: [70.07, 5.16]
  radius: 1.15
  weight: 4.27
  effort: 2.54
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p3, p4]
- [p3, p5]
- [p3, p6]
- [p5, p7]
- [p5, p8]
