name: small-09
description: 'generated: graph tree, 3 robots, 1 parts, 2 obstacles, 0 moving'
goal:
  position: [56.81, 64.27]
  radius: 5.17
obstacles:
- id: c0
  shape: circle
  position: [16.51, 77.24]
  radius: 4.29
- id: b1
  shape: rect
  min: [21.42, 35.88]
  max: [32.34, 41.99]
robots:
- id: lifter-0
  position: [60.19, 31.48]
  heading: -1.44
  speed: 0.79
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 4.69
  operating_cost: 2.33
  detection_range: 7.82
- id: gripper-1
  position: [86.45, 57.16]
  heading: -2.33
  speed: 1.26
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.07
  operating_cost: 1.14
  detection_range: 6.19
- id: pusher-2
  position: [44.24, 94.32]
  heading: 0.11
  speed: 1.05
  turn_rate: 0.42
  capabilities: [push]
  capacity: 2.85
  operating_cost: 0.84
  detection_range: 7.02
parts:
- id: p0
  position: [38.07, 37.54]
  radius: 1.22
  weight: 0.98
  effort: 4.27
  capability: grip
