name: test50-09
description: 'generated: graph star, 4 robots, 5 parts, 2 obstacles, 3 moving'
goal:
  position: [59.99, 65.77]
  radius: 6.07
obstacles:
- id: c0
  shape: circle
  position: [84.44, 91.05]
  radius: 2.93
- id: b2
  shape: rect
  min: [84.32, 3.64]
  max: [87.98, 8.6]
dynamic_obstacles:
- id: d0
  position: [58.29, 5.45]
  radius: 1.51
  speed: 0.76
  heading: -0.62
- id: d1
  position: [71.42, 45.9]
  radius: 1.48
  speed: 0.35
  heading: -1.6
- id: d2
  position: [7.49, 36.53]
  radius: 1.84
  speed: 0.51
  heading: 1.48
robots:
- id: gripper-0
  position: [70.08, 25.14]
  heading: 0.42
  speed: 1.46
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.81
  operating_cost: 0.94
  detection_range: 10.2
- id: pusher-1
  position: [39.73, 20.35]
  heading: 1.37
  speed: 1.24
  turn_rate: 0.45
  capabilities: [push]
  capacity: 2.2
  operating_cost: 0.84
  detection_range: 12.54
- id: lifter-2
  position: [10.24, 30.69]
  heading: -1.48
  speed: 0.87
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 5.28
  operating_cost: 2.04
  detection_range: 9.04
- id: allround-3
  position: [15.63, 38.01]
  heading: -1.2
  speed: 0.99
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.37
  operating_cost: 3.31
  detection_range: 8.96
parts:
- id: p0
  position: [89.02, 66.81]
  radius: 1.03
  weight: 2.36
  effort: 1.29
  capability: grip
- id: p1
  position: [40.43, 56.06]
  radius: 0.67
  weight: 3.61
  effort: 0.91
  capability: lift
- id: p2
  position: [24.73, 61.14]
  radius: 0.77
  weight: 2.75
  effort: 1.13
  capability: push
- id: p3
  position: [18.49, 81.98]
  radius: 1.29
  weight: 1.38
  effort: 1.69
  capability: lift
- id: p4
  position: [36.61, 27.91]
  radius: 0.7
  weight: 4.75
  effort: 1.36
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
