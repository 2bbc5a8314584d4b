name: test50d-44
description: 'generated: graph tree, 5 robots, 3 parts, 1 obstacles, 0 moving'
goal:
  position: [55.49, 51.53]
  radius: 6.82
obstacles:
- id: c0
  shape: circle
  position: [63.32, 12.3]
  radius: 2.54
robots:
- id: gripper-0
  position: [50.74, 72.96]
  heading: 0.05
  speed: 1.01
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 1.17
  detection_range: 10.02
- id: pusher-1
  position: [71.37, 29.73]
  heading: -2.61
  speed: 0.82
  turn_rate: 0.78
  capabilities: [push]
  capacity: 3.19
  operating_cost: 0.87
  detection_range: 6.21
- id: lifter-2
  position: [29.15, 65.93]
  heading: 0.48
  speed: 0.96
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 3.92
  operating_cost: 1.86
  detection_range: 8.54
- id: lifter-3
  position: [97.57, 19.71]
  heading: -0.36
  speed: 0.95
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 3.87
  operating_cost: 1.86
  detection_range: 8.86
- id: allround-4
  position: [80.14, 49.84]
  heading: 1.22
  speed: 1.08
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 3.16
  operating_cost: 3.2
  detection_range: 11.71
parts:
- id: p0
  position: [6.1, 16.36]
  radius: 1.26
  weight: 5.73
  effort: 1.74
  capability: lift
- id: p1
  position: [38.31, 97.08]
  radius: 1.54
  weight: 3.74
  effort: 1.88
  capability: push
- id: p2
  position: [85.8, 54.73]
  radius: 1.23
  weight: 2.3
  effort: 1.84
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
