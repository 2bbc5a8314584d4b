name: test50c-01
description: 'generated: graph chain, 5 robots, 6 parts, 3 obstacles, 3 moving'
goal:
  position: [65.14, 39.9]
  radius: 5.24
obstacles:
- id: c0
  shape: circle
  position: [51.37, 35.67]
  radius: 2.68
- id: c1
  shape: circle
  position: [47.27, 59.38]
  radius: 4.89
- id: b2
  shape: rect
  min: [74.13, 18.44]
  max: [88.03, 31.89]
dynamic_obstacles:
- id: d0
  position: [58.61, 89.12]
  radius: 1.45
  speed: 0.41
  heading: 2.15
  motion: random_walk
- id: d1
  position: [96.23, 95.46]
  radius: 1.04
  speed: 0.51
  heading: 2.4
- id: d2
  position: [30.22, 33.97]
  radius: 1.2
  speed: 0.58
  heading: 3.1
robots:
- id: gripper-0
  position: [92.15, 9.34]
  heading: -2.96
  speed: 1.34
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.13
  operating_cost: 1.16
  detection_range: 9.63
- id: pusher-1
  position: [78.13, 10.17]
  heading: 2.09
  speed: 0.86
  turn_rate: 0.47
  capabilities: [push]
  capacity: 2.24
  operating_cost: 1.04
  detection_range: 13.16
- id: lifter-2
  position: [6.46, 16.67]
  heading: -0.84
  speed: 0.87
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 4.73
  operating_cost: 2.03
  detection_range: 6.78
- id: pusher-3
  position: [8.16, 15.71]
  heading: -1.01
  speed: 1.12
  turn_rate: 0.73
  capabilities: [push]
  capacity: 2.18
  operating_cost: 0.96
  detection_range: 10.03
- id: allround-4
  position: [53.82, 1.63]
  heading: -0.15
  speed: 0.99
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.38
  operating_cost: 3.32
  detection_range: 12.79
parts:
- id: p0
  position: [94.77, 59.67]
  radius: 1.3
  weight: 2.97
  effort: 1.4
  capability: lift
- id: p1
  position: [32.54, 6.44]
  radius: 0.61
  weight: 2.38
  effort: 1.73
  capability: lift
- id: p2
  position: [88.11, 87.57]
  radius: 0.63
  weight: 3.39
  effort: 3.85
  capability: lift
- id: p3
  position: [43.95, 80.72]
  radius: 0.94
  weight: 3.81
  effort: 0.89
  capability: push
- id: p4
  position: [59.5, 66.25]
  radius: 1.8
  weight: 2.43
  effort: 5.19
  capability: lift
- id: p5
  position: [54.56, 25.94]
  radius: 1.11
  weight: 1.21
  effort: 1.09
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
