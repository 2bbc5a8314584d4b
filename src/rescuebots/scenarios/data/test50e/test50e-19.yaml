name: test50e-19
description: 'generated: graph chain, 9 robots, 5 parts, 3 obstacles, 0 moving'
goal:
  position: [69.83, 52.55]
  radius: 5.26
obstacles:
- id: c0
  shape: circle
  position: [14.06, 61.04]
  radius: 4.79
- id: c1
  shape: circle
  position: [14.0, 12.5]
  radius: 3.69
- id: c3
  shape: circle
  position: [61.21, 96.62]
  radius: 2.28
robots:
- id: gripper-0
  position: [25.71, 57.72]
  heading: 0.77
  speed: 1.45
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.52
  operating_cost: 0.94
  detection_range: 13.63
- id: lifter-1
  position: [78.42, 85.22]
  heading: 2.38
  speed: 0.97
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 3.62
  operating_cost: 2.21
  detection_range: 9.69
- id: allround-2
  position: [89.74, 7.87]
  heading: -2.01
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.08
  operating_cost: 3.59
  detection_range: 13.95
- id: gripper-3
  position: [70.45, 8.72]
  heading: -0.32
  speed: 1.36
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.91
  operating_cost: 1.01
  detection_range: 13.87
- id: lifter-4
  position: [81.65, 43.16]
  heading: 3.0
  speed: 0.73
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 4.3
  operating_cost: 2.03
  detection_range: 9.43
- id: lifter-5
  position: [92.44, 75.4]
  heading: -0.18
  speed: 0.71
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 4.23
  operating_cost: 2.33
  detection_range: 8.71
- id: gripper-6
  position: [92.1, 84.68]
  heading: -0.26
  speed: 1.35
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.35
  operating_cost: 0.87
  detection_range: 9.4
- id: allround-7
  position: [3.32, 21.71]
  heading: -3.13
  speed: 1.05
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 2.07
  operating_cost: 3.17
  detection_range: 8.86
- id: pusher-8
  position: [29.63, 68.69]
  heading: 0.66
  speed: 0.91
  turn_rate: 0.8
  capabilities: [push]
  capacity: 3.41
  operating_cost: 0.81
  detection_range: 11.01
parts:
- id: p0
  position: [92.97, 67.28]
  radius: 0.93
  weight: 0.54
  effort: 0.87
  capability: grip
- id: p1
  position: [24.92, 80.26]
  radius: 1.35
  weight: 0.7
  effort: 0.61
  capability: push
- id: p2
  position: [39.23, 77.6]
  radius: 1.81
  weight: 1.54
  effort: 1.86
  capability: lift
- id: p3
  position: [56.07, 36.85]
  radius: 0.74
  weight: 2.65
  effort: 1.23
  capability: grip
- id: p4
  position: [82.3, 28.61]
  radius: 1.74
  weight: 3.82
  effort: 1.8
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
