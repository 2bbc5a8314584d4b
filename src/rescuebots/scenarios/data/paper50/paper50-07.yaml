name: paper50-07
description: 'generated: graph chain, 3 robots, 6 parts, 1 obstacles, 2 moving'
goal:
  position: [57.35, 49.31]
  radius: 7.0
obstacles:
- id: b0
  shape: rect
  min: [43.1, 17.9]
  max: [54.29, 23.4]
dynamic_obstacles:
- id: d0
  position: [92.88, 17.09]
  radius: 2.2
  speed: 0.36
  heading: 1.27
- id: d1
  position: [30.18, 27.74]
  radius: 1.35
  speed: 0.75
  heading: -1.9
  motion: random_walk
robots:
- id: pusher-0
  position: [77.71, 25.3]
  heading: -0.28
  speed: 1.06
  turn_rate: 0.39
  capabilities: [push]
  capacity: 3.44
  operating_cost: 1.04
  detection_range: 11.02
- id: lifter-1
  position: [14.73, 34.48]
  heading: 0.49
  speed: 0.67
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 3.37
  operating_cost: 1.7
  detection_range: 12.27
- id: gripper-2
  position: [42.74, 66.73]
  heading: 2.49
  speed: 1.12
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.39
  operating_cost: 0.91
  detection_range: 12.86
parts:
- id: p0
  position: [23.09, 42.89]
  radius: 0.51
  weight: 2.99
  effort: 0.56
  capability: lift
- id: p1
  position: [24.14, 38.82]
  radius: 1.16
  weight: 0.31
  effort: 1.66
  capability: grip
- id: p2
  position: [55.74, 9.46]
  radius: 1.06
  weight: 2.02
  effort: 5.78
  capability: push
- id: p3
  position: [56.89, 66.11]
  radius: 0.88
  weight: 0.92
  effort: 1.46
  capability: grip
- id: p4
  position: [20.22, 79.44]
  radius: 0.62
  weight: 2.55
  effort: 1.22
  capability: lift
- id: p5
  position: [9.68, 19.43]
  radius: 0.93
  weight: 1.51
  effort: 8.75
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
