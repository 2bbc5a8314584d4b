name: test50e-31
description: 'generated: graph chain, 3 robots, 11 parts, 1 obstacles, 1 moving'
goal:
  position: [69.86, 57.01]
  radius: 5.38
obstacles:
- id: c0
  shape: circle
  position: [60.86, 87.43]
  radius: 3.92
dynamic_obstacles:
- id: d0
  position: [35.17, 46.69]
  radius: 2.43
  speed: 0.31
  heading: 2.85
  motion: random_walk
robots:
- id: gripper-0
  position: [93.06, 87.3]
  heading: 1.32
  speed: 1.21
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.72
  operating_cost: 0.87
  detection_range: 10.57
- id: lifter-1
  position: [48.34, 94.52]
  heading: -1.09
  speed: 0.88
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.63
  operating_cost: 2.16
  detection_range: 11.81
- id: pusher-2
  position: [83.4, 79.1]
  heading: 2.41
  speed: 0.98
  turn_rate: 0.32
  capabilities: [push]
  capacity: 2.16
  operating_cost: 0.93
  detection_range: 6.45
parts:
- id: p0
  position: [58.65, 44.0]
  radius: 1.06
  weight: 0.96
  effort: 22.56
  capability: lift
- id: p1
  position: [67.21, 70.06]
  radius: 1.85
  weight: 1.25
  effort: 0.57
  capability: lift
- id: p2
  position: [74.03, 12.83]
  radius: 0.73
  weight: 3.05
  effort: 0.58
  capability: lift
- id: p3
  position: [20.86, 41.9]
  radius: 0.85
  weight: 0.73
  effort: 1.06
  capability: grip
- id: p4
  position: [17.06, 38.38]
  radius: 1.04
  weight: 0.87
  effort: 0.85
  capability: lift
- id: p5
  position: [43.59, 73.93]
  radius: 1.76
  weight: 3.67
  effort: 1.28
  capability: push
- id: p6
  position: [17.52, 19.19]
  radius: 0.81
  weight: 0.4
  effort: 1.3
  capability: grip
- id: p7
  position: [42.12, 87.96]
  radius: 1.71
  weight: 0.7
  effort: 1.02
  capability: lift
- id: p8
  position: [53.85, 53.12]
  radius: 1.84
  weight: 2.68
  effort: 0.71
  capability: lift
- id: p9
  position: [43.95, 18.49]
  radius: 0.65
  weight: 4.21
  effort: 1.19
  capability: lift
- id: p10
  position: [39.49, 9.51]
  radius: 1.87
  weight: 0.33
  effort: 0.77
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
