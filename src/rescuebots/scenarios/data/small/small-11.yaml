name: small-11
description: 'generated: graph none, 4 robots, 2 parts, 1 obstacles, 0 moving'
goal:
  position: [54.31, 38.72]
  radius: 6.33
obstacles:
- id: b0
  shape: rect
  min: [81.71, 42.34]
  max: [86.24, 52.9]
robots:
- id: lifter-0
  position: [13.76, 93.99]
  heading: -2.43
  speed: 0.64
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 4.0
  operating_cost: 2.1
  detection_range: 9.21
- id: pusher-1
  position: [17.61, 58.35]
  heading: -0.07
  speed: 1.13
  turn_rate: 0.45
  capabilities: [push]
  capacity: 2.93
  operating_cost: 0.96
  detection_range: 6.79
- id: gripper-2
  position: [62.15, 23.22]
  heading: 1.52
  speed: 1.59
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.98
  operating_cost: 1.04
  detection_range: 7.16
- id: allround-3
  position: [34.0, 45.65]
  heading: 1.43
  speed: 1.08
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.98
  operating_cost: 2.94
  detection_range: 12.44
parts:
- id: p0
  position: [23.7, 88.04]
  radius: 0.75
  weight: 2.3
  effort: 1.53
  capability: grip
- id: p1
  position: [53.15, 82.28]
  radius: 0.72
  weight: 2.08
  effort: 4.92
  capability: push
