name: small-12
description: 'generated: graph chain, 2 robots, 1 parts, 1 obstacles, 0 moving'
goal:
  position: [34.6, 65.91]
  radius: 5.97
obstacles:
- id: c0
  shape: circle
  position: [10.46, 35.58]
  radius: 4.58
robots:
- id: gripper-0
  position: [26.26, 24.31]
  heading: -2.29
  speed: 1.54
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 0.92
  detection_range: 8.45
- id: pusher-1
  position: [69.44, 69.95]
  heading: 2.42
  speed: 0.81
  turn_rate: 0.53
  capabilities: [push]
  capacity: 3.02
  operating_cost: 1.14
  detection_range: 12.31
parts:
- id: p0
  position: [46.29, 61.4]
  radius: 1.65
  weight: 2.44
  effort: 1.34
  capability: push
