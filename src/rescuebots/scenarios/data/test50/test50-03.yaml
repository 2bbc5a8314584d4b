name: test50-03
description: 'generated: graph star, 7 robots, 9 parts, 2 obstacles, 0 moving'
goal:
  position: [41.54, 55.64]
  radius: 7.96
obstacles:
- id: b0
  shape: rect
  min: [61.22, 60.57]
  max: [72.69, 70.62]
- id: c2
  shape: circle
  position: [58.26, 91.98]
  radius: 2.76
robots:
- id: pusher-0
  position: [18.46, 78.39]
  heading: -0.83
  speed: 1.13
  turn_rate: 0.57
  capabilities: [push]
  capacity: 3.96
  operating_cost: 0.97
  detection_range: 13.24
- id: gripper-1
  position: [9.05, 79.24]
  heading: -1.61
  speed: 1.51
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.15
  detection_range: 6.8
- id: pusher-2
  position: [32.81, 53.95]
  heading: -1.64
  speed: 1.23
  capabilities: [push]
  capacity: 2.13
  operating_cost: 1.02
  detection_range: 11.49
- id: allround-3
  position: [47.82, 69.33]
  heading: -2.63
  speed: 1.1
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.79
  operating_cost: 2.45
  detection_range: 7.18
- id: lifter-4
  position: [39.93, 21.77]
  heading: 1.01
  speed: 0.88
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 5.91
  operating_cost: 1.99
  detection_range: 7.94
- id: allround-5
  position: [33.06, 46.34]
  heading: 0.91
  speed: 0.89
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.94
  operating_cost: 3.05
  detection_range: 9.2
- id: lifter-6
  position: [11.69, 90.32]
  heading: 1.62
  speed: 0.77
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.93
  operating_cost: 2.11
  detection_range: 11.82
parts:
- id: p0
  position: [73.64, 40.35]
  radius: 0.88
  weight: 3.39
  effort: 0.94
  capability: grip
- id: p1
  position: [94.29, 12.04]
  radius: 1.48
  weight: 1.35
  effort: 1.95
  capability: grip
- id: p2
  position: [77.24, 45.0]
  radius: 1.54
  weight: 2.36
  effort: 1.28
  capability: grip
- id: p3
  position: [60.32, 13.36]
  radius: 1.23
  weight: 3.35
  effort: 1.49
  capability: grip
- id: p4
  position: [34.44, 2.26]
  radius: 1.01
  weight: 8.74
  effort: 0.81
  capability: push
- id: p5
  position: [74.29, 7.1]
  radius: 1.9
  weight: 4.27
  effort: 1.52
  capability: lift
- id: p6
  position: [60.54, 53.26]
  radius: 1.17
  weight: 1.78
  effort: 1.1
  capability: lift
- id: p7
  position: [49.33, 75.45]
  radius: 1.91
  weight: 1.49
  effort: 5.07
  capability: grip
- id: p8
  position: [3.71, 6.0]
  radius: 1.68
  weight: 0.89
  effort: 1.82
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
