name: small-07
description: 'generated: graph none, 2 robots, 3 parts, 0 obstacles, 0 moving'
goal:
  position: [52.06, 47.32]
  radius: 5.94
robots:
- id: pusher-0
  position: [50.86, 53.34]
  heading: 2.51
  speed: 0.95
  turn_rate: 0.69
  capabilities: [push]
  capacity: 3.13
  operating_cost: 0.89
  detection_range: 6.22
- id: gripper-1
  position: [44.65, 43.5]
  heading: 0.01
  speed: 1.07
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.49
  operating_cost: 0.88
  detection_range: 10.12
parts:
- id: p0
  position: [97.93, 82.29]
  radius: 0.74
  weight: 1.25
  effort: 3.03
  capability: grip
- id: p1
  position: [58.89, 89.67]
  radius: 1.31
  weight: 0.75
  effort: 1.78
  capability: grip
- id: p2
  position: [41.4, 24.71]
  radius: 1.87
  weight: 1.45
  effort: 0.53
  capability: push
