name: test50d-32
description: 'generated: graph tree, 7 robots, 5 parts, 1 obstacles, 0 moving'
goal:
  position: [64.61, 57.49]
  radius: 5.1
obstacles:
- id: b0
  shape: rect
  min: [39.51, 48.79]
  max: [49.72, 59.05]
robots:
- id: lifter-0
  position: [2.94, 81.64]
  heading: -2.11
  speed: 0.63
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 3.98
  operating_cost: 1.74
  detection_range: 11.64
- id: allround-1
  position: [52.33, 83.15]
  heading: -1.31
  speed: 0.96
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.79
  operating_cost: 3.0
  detection_range: 12.31
- id: lifter-2
  position: [47.16, 30.75]
  heading: 0.64
  speed: 0.86
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 3.7
  operating_cost: 1.91
  detection_range: 9.49
- id: lifter-3
  position: [64.37, 40.32]
  heading: 0.43
  speed: 0.61
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.31
  operating_cost: 2.21
  detection_range: 9.18
- id: pusher-4
  position: [92.6, 98.38]
  heading: -1.78
  speed: 1.18
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.53
  operating_cost: 1.18
  detection_range: 6.32
- id: gripper-5
  position: [31.74, 54.31]
  heading: 0.09
  speed: 1.51
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 0.8
  detection_range: 9.94
- id: gripper-6
  position: [17.09, 76.97]
  heading: -1.65
  speed: 1.35
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 0.94
  detection_range: 8.21
parts:
- id: p0
  position: [10.28, 55.44]
  radius: 1.89
  weight: 4.26
  effort: 2.41
  capability: lift
- id: p1
  position: [35.17, 30.49]
  radius: 0.96
  weight: 3.25
  effort: 0.67
  capability: grip
- id: p2
  position: [32.36, 30.34]
  radius: 0.81
  weight: 2.44
  effort: 1.41
  capability: grip
- id: p3
  position: [71.72, 67.84]
  radius: 1.61
  weight: 1.22
  effort: 1.32
  capability: grip
- id: p4
  position: [9.9, 38.68]
  radius: 0.62
  weight: 2.09
  effort: 1.39
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p1, p4]
