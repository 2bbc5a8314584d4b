name: test50e-39
description: 'generated: graph star, 10 robots, 3 parts, 1 obstacles, 0 moving'
goal:
  position: [31.24, 62.82]
  radius: 5.36
obstacles:
- id: b0
  shape: rect
  min: [80.07, 31.42]
  max: [90.25, 37.69]
robots:
- id: allround-0
  position: [24.91, 16.84]
  heading: 0.72
  speed: 0.97
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 2.96
  detection_range: 11.71
- id: pusher-1
  position: [30.79, 15.39]
  heading: -2.64
  speed: 1.23
  turn_rate: 0.48
  capabilities: [push]
  capacity: 3.52
  operating_cost: 1.07
  detection_range: 10.26
- id: gripper-2
  position: [18.1, 32.31]
  heading: 2.08
  speed: 1.35
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.92
  operating_cost: 0.94
  detection_range: 9.34
- id: gripper-3
  position: [24.33, 89.15]
  heading: 0.19
  speed: 1.57
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.69
  operating_cost: 0.99
  detection_range: 6.8
- id: lifter-4
  position: [80.41, 57.84]
  heading: -0.54
  speed: 0.95
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 3.78
  operating_cost: 1.75
  detection_range: 9.34
- id: pusher-5
  position: [29.18, 12.47]
  heading: -0.01
  speed: 0.89
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.35
  operating_cost: 1.1
  detection_range: 9.06
- id: pusher-6
  position: [45.73, 88.75]
  heading: -2.15
  speed: 1.11
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.03
  operating_cost: 0.99
  detection_range: 6.43
- id: lifter-7
  position: [68.77, 48.89]
  heading: 1.85
  speed: 0.73
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 3.52
  operating_cost: 2.27
  detection_range: 13.43
- id: allround-8
  position: [58.5, 95.8]
  heading: -2.66
  speed: 1.05
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 3.32
  operating_cost: 3.05
  detection_range: 6.16
- id: pusher-9
  position: [7.05, 23.8]
  heading: 0.86
  speed: 1.3
  turn_rate: 0.66
  capabilities: [push]
  capacity: 3.3
  operating_cost: 1.03
  detection_range: 7.92
parts:
- id: p0
  position: [55.23, 78.85]
  radius: 1.36
  weight: 0.48
  effort: 1.52
  capability: grip
- id: p1
  position: [9.1, 20.61]
  radius: 0.58
  weight: 1.56
  effort: 6.87
  capability: push
- id: p2
  position: [82.23, 22.39]
  radius: 1.65
  weight: 7.03
  effort: 1.73
  capability: push
edges:
- [p0, p1]
- [p0, p2]
