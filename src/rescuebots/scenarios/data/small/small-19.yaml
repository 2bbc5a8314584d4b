name: small-19
description: 'generated: graph none, 4 robots, 2 parts, 0 obstacles, 0 moving'
goal:
  position: [69.6, 50.46]
  radius: 6.37
robots:
- id: pusher-0
  position: [49.09, 81.78]
  heading: -2.03
  speed: 1.04
  turn_rate: 0.51
  capabilities: [push]
  capacity: 2.25
  operating_cost: 0.8
  detection_range: 13.07
- id: lifter-1
  position: [23.57, 68.8]
  heading: 0.56
  speed: 0.67
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 4.04
  operating_cost: 1.87
  detection_range: 8.94
- id: gripper-2
  position: [62.48, 19.96]
  heading: 2.34
  speed: 1.55
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.44
  operating_cost: 0.96
  detection_range: 12.78
- id: allround-3
  position: [75.44, 47.91]
  heading: -2.78
  speed: 0.85
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 2.14
  operating_cost: 2.57
  detection_range: 7.75
parts:
- id: p0
  position: [58.61, 71.47]
  radius: 1.95
  weight: 1.1
  effort: 1.14
  capability: push
- id: p1
  position: [89.29, 15.09]
  radius: 0.68
  weight: 0.46
  effort: 1.8
  capability: grip
