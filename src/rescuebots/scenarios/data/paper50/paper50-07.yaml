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
  position: [21.07, 78.6]
  radius: 2.0
  speed: 0.25
  heading: -2.0
  motion: random_walk
- id: d1
  position: [17.26, 27.63]
  radius: 2.44
  speed: 0.62
  heading: -2.21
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
  position: [22.18, 10.66]
  radius: 1.8
  weight: 2.99
  effort: 0.56
  capability: lift
- id: p1
  position: [39.27, 68.02]
  radius: 1.66
  weight: 0.39
  effort: 0.52
  capability: grip
- id: p2
  position: [8.79, 90.17]
  radius: 1.32
  weight: 1.69
  effort: 1.3
  capability: push
- id: p3
  position: [29.49, 23.4]
  radius: 1.06
  weight: 0.48
  effort: 1.43
  capability: grip
- id: p4
  position: [38.89, 55.69]
  radius: 1.46
  weight: 1.07
  effort: 1.35
  capability: grip
- id: p5
  position: [9.6, 56.84]
  radius: 1.22
  weight: 0.58
  effort: 1.6
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
