name: small-18
description: 'generated: graph star, 3 robots, 3 parts, 0 obstacles, 1 moving'
goal:
  position: [68.71, 45.08]
  radius: 7.29
dynamic_obstacles:
- id: d0
  position: [3.5, 35.4]
  radius: 1.87
  speed: 0.4
  heading: 1.4
robots:
- id: lifter-0
  position: [37.41, 50.23]
  speed: 0.61
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 4.56
  operating_cost: 2.2
  detection_range: 10.68
- id: gripper-1
  position: [64.45, 66.33]
  heading: -0.11
  speed: 1.46
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 1.17
  detection_range: 6.51
- id: pusher-2
  position: [41.55, 17.25]
  heading: -0.94
  speed: 1.11
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.37
  operating_cost: 0.96
  detection_range: 11.84
parts:
- id: p0
  position: [61.81, 69.83]
  radius: 0.73
  weight: 4.16
  effort: 1.18
  capability: lift
- id: p1
  position: [51.8, 8.53]
  radius: 1.07
  weight: 1.38
  effort: 11.47
  capability: lift
- id: p2
  position: [46.35, 10.73]
  radius: 0.71
  weight: 2.6
  effort: 6.51
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
