name: test50d-45
description: 'generated: graph star, 3 robots, 6 parts, 0 obstacles, 0 moving'
goal:
  position: [55.05, 63.42]
  radius: 5.56
robots:
- id: lifter-0
  position: [44.25, 54.37]
  heading: 2.78
  speed: 0.75
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 3.18
  operating_cost: 2.12
  detection_range: 9.28
- id: pusher-1
  position: [86.93, 67.82]
  heading: 1.19
  speed: 1.02
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.2
  operating_cost: 1.18
  detection_range: 7.67
- id: gripper-2
  position: [67.07, 24.85]
  speed: 1.6
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.72
  operating_cost: 0.95
  detection_range: 6.38
parts:
- id: p0
  position: [11.81, 15.71]
  radius: 1.2
  weight: 0.79
  effort: 0.85
  capability: grip
- id: p1
  position: [68.31, 65.75]
  radius: 1.12
  weight: 0.48
  effort: 1.6
  capability: grip
- id: p2
  position: [40.2, 64.02]
  radius: 1.37
  weight: 5.69
  effort: 1.88
  capability: push
- id: p3
  position: [21.45, 82.31]
  radius: 1.58
  weight: 0.35
  effort: 19.41
  capability: grip
- id: p4
  position: [60.6, 49.94]
  radius: 0.91
  weight: 1.45
  effort: 1.47
  capability: push
- id: p5
  position: [89.88, 98.0]
  radius: 0.97
  weight: 1.6
  effort: 0.91
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
