name: paper50-13
description: 'generated: graph chain, 6 robots, 6 parts, 3 obstacles, 0 moving'
goal:
  position: [42.05, 64.16]
  radius: 5.35
obstacles:
- id: u-base
  shape: rect
  min: [34.77, 50.94]
  max: [62.71, 52.44]
- id: u-left
  shape: rect
  min: [33.27, 23.0]
  max: [34.77, 52.44]
- id: u-right
  shape: rect
  min: [62.71, 23.0]
  max: [64.21, 52.44]
robots:
- id: pusher-0
  position: [62.89, 83.5]
  heading: -2.91
  speed: 0.82
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.99
  operating_cost: 1.2
  detection_range: 10.07
- id: lifter-1
  position: [8.28, 82.73]
  heading: 1.96
  speed: 0.78
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 3.39
  operating_cost: 2.01
  detection_range: 9.15
- id: gripper-2
  position: [30.03, 75.02]
  heading: -0.84
  speed: 1.34
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.85
  detection_range: 13.38
- id: allround-3
  position: [73.86, 4.19]
  heading: 2.58
  speed: 1.04
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 3.26
  operating_cost: 2.95
  detection_range: 7.87
- id: allround-4
  position: [51.58, 74.33]
  heading: -3.08
  speed: 0.82
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 3.44
  operating_cost: 2.89
  detection_range: 7.13
- id: pusher-5
  position: [8.97, 97.24]
  heading: -2.63
  speed: 0.9
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.32
  operating_cost: 0.92
  detection_range: 6.02
parts:
- id: p0
  position: [52.1, 75.92]
  radius: 0.5
  weight: 1.28
  effort: 0.68
  capability: lift
- id: p1
  position: [89.99, 65.91]
  radius: 0.95
  weight: 3.06
  effort: 0.96
  capability: lift
- id: p2
  position: [26.99, 8.64]
  radius: 1.19
  weight: 1.02
  effort: 1.54
  capability: lift
- id: p3
  position: [95.06, 56.19]
  radius: 0.51
  weight: 2.47
  effort: 1.46
  capability: push
- id: p4
  position: [91.71, 49.11]
  radius: 1.91
  weight: 2.08
  effort: 1.26
  capability: lift
- id: p5
  position: [82.9, 20.07]
  radius: 0.71
  weight: 1.17
  effort: 1.64
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
