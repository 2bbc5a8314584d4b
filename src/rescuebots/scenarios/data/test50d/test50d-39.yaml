name: test50d-39
description: 'generated: graph star, 5 robots, 6 parts, 2 obstacles, 0 moving'
goal:
  position: [34.23, 69.18]
  radius: 5.13
obstacles:
- id: b0
  shape: rect
  min: [79.97, 83.89]
  max: [83.12, 91.38]
- id: b1
  shape: rect
  min: [79.83, 50.8]
  max: [89.09, 59.56]
robots:
- id: lifter-0
  position: [68.07, 32.57]
  heading: 0.97
  speed: 0.98
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 3.14
  operating_cost: 1.65
  detection_range: 8.9
- id: pusher-1
  position: [41.1, 13.54]
  heading: 0.91
  speed: 0.91
  turn_rate: 0.73
  capabilities: [push]
  capacity: 3.98
  operating_cost: 1.09
  detection_range: 8.62
- id: allround-2
  position: [19.33, 37.08]
  heading: -0.02
  speed: 1.02
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.43
  operating_cost: 2.82
  detection_range: 6.16
- id: gripper-3
  position: [73.59, 48.8]
  heading: -0.84
  speed: 1.07
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.09
  operating_cost: 0.91
  detection_range: 11.65
- id: allround-4
  position: [52.02, 59.0]
  heading: 1.32
  speed: 1.05
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.8
  operating_cost: 2.42
  detection_range: 10.32
parts:
- id: p0
  position: [13.52, 69.02]
  radius: 0.89
  weight: 2.43
  effort: 1.25
  capability: lift
- id: p1
  position: [40.21, 78.72]
  radius: 0.57
  weight: 1.19
  effort: 1.93
  capability: push
- id: p2
  position: [90.22, 76.07]
  radius: 1.63
  weight: 1.72
  effort: 1.13
  capability: lift
- id: p3
  position: [15.42, 77.0]
  radius: 1.87
  weight: 1.46
  effort: 1.23
  capability: grip
- id: p4
  position: [66.29, 90.38]
  radius: 1.48
  weight: 2.53
  effort: 1.92
  capability: lift
- id: p5
  position: [91.99, 18.04]
  radius: 1.81
  weight: 1.24
  effort: 7.89
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
