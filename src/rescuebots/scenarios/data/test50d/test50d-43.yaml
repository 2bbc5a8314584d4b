name: test50d-43
description: 'generated: graph chain, 5 robots, 5 parts, 1 obstacles, 2 moving'
goal:
  position: [49.34, 57.87]
  radius: 7.42
obstacles:
- id: b0
  shape: rect
  min: [50.43, 69.26]
  max: [59.48, 79.01]
dynamic_obstacles:
- id: d0
  position: [40.89, 95.34]
  radius: 1.68
  speed: 0.49
  heading: 2.5
- id: d1
  position: [25.69, 74.12]
  radius: 1.36
  speed: 0.56
  heading: -1.28
robots:
- id: allround-0
  position: [12.4, 35.27]
  heading: 2.91
  speed: 0.99
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 3.01
  operating_cost: 3.39
  detection_range: 11.04
- id: pusher-1
  position: [79.12, 18.3]
  heading: 2.62
  speed: 1.14
  turn_rate: 0.72
  capabilities: [push]
  capacity: 3.3
  operating_cost: 0.98
  detection_range: 9.65
- id: pusher-2
  position: [77.35, 11.88]
  heading: -1.12
  speed: 1.11
  turn_rate: 0.67
  capabilities: [push]
  capacity: 2.68
  operating_cost: 0.84
  detection_range: 10.35
- id: lifter-3
  position: [10.88, 38.28]
  heading: -1.26
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 5.53
  operating_cost: 2.29
  detection_range: 9.25
- id: gripper-4
  position: [32.27, 74.8]
  heading: 3.08
  speed: 1.46
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 0.9
  detection_range: 10.38
parts:
- id: p0
  position: [89.69, 9.59]
  radius: 1.29
  weight: 8.04
  effort: 1.89
  capability: lift
- id: p1
  position: [81.76, 85.29]
  radius: 1.26
  weight: 0.47
  effort: 1.46
  capability: lift
- id: p2
  position: [60.25, 21.22]
  radius: 0.78
  weight: 2.97
  effort: 0.77
  capability: lift
- id: p3
  position: [26.12, 26.75]
  radius: 1.17
  weight: 1.6
  effort: 5.77
  capability: push
- id: p4
  position: [30.6, 57.73]
  radius: 1.25
  weight: 1.89
  effort: 0.52
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
