name: test50c-02
description: 'generated: graph tree, 3 robots, 6 parts, 9 obstacles, 2 moving'
goal:
  position: [54.12, 36.28]
  radius: 6.37
obstacles:
- id: c0
  shape: circle
  position: [24.05, 80.13]
  radius: 5.57
- id: c1
  shape: circle
  position: [76.0, 23.61]
  radius: 2.02
- id: c2
  shape: circle
  position: [67.03, 70.49]
  radius: 4.46
- id: c3
  shape: circle
  position: [86.12, 54.92]
  radius: 4.96
- id: b4
  shape: rect
  min: [81.7, 49.56]
  max: [90.08, 57.08]
- id: b5
  shape: rect
  min: [55.98, 85.72]
  max: [64.87, 97.91]
- id: c6
  shape: circle
  position: [51.34, 86.6]
  radius: 4.91
- id: c7
  shape: circle
  position: [31.85, 66.27]
  radius: 2.87
- id: b8
  shape: rect
  min: [74.65, 80.2]
  max: [80.68, 90.26]
dynamic_obstacles:
- id: d0
  position: [36.73, 35.37]
  radius: 1.82
  speed: 0.45
  heading: 2.83
- id: d1
  position: [39.36, 57.36]
  radius: 1.06
  speed: 0.53
  heading: 0.59
robots:
- id: pusher-0
  position: [54.45, 35.05]
  heading: -2.49
  speed: 0.99
  turn_rate: 0.38
  capabilities: [push]
  capacity: 3.55
  operating_cost: 1.18
  detection_range: 6.2
- id: gripper-1
  position: [36.55, 53.11]
  heading: -1.09
  speed: 1.28
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.1
  operating_cost: 1.16
  detection_range: 7.44
- id: lifter-2
  position: [60.67, 62.56]
  heading: 2.36
  speed: 0.77
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 3.11
  operating_cost: 1.88
  detection_range: 7.76
parts:
- id: p0
  position: [70.06, 21.38]
  radius: 1.41
  weight: 3.12
  effort: 1.36
  capability: push
- id: p1
  position: [78.89, 65.39]
  radius: 1.52
  weight: 0.91
  effort: 1.75
  capability: grip
- id: p2
  position: [74.8, 53.3]
  radius: 1.93
  weight: 0.88
  effort: 0.73
  capability: push
- id: p3
  position: [12.95, 27.64]
  radius: 1.74
  weight: 2.9
  effort: 1.42
  capability: lift
- id: p4
  position: [9.68, 90.28]
  radius: 1.07
  weight: 2.8
  effort: 1.85
  capability: lift
- id: p5
  position: [68.12, 30.07]
  radius: 1.64
  weight: 1.85
  effort: 1.37
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
