name: test50-06
description: 'generated: graph cart, 6 robots, 10 parts, 1 obstacles, 3 moving'
goal:
  position: [63.48, 64.4]
  radius: 6.73
obstacles:
- id: b0
  shape: rect
  min: [80.08, 7.89]
  max: [88.48, 17.81]
dynamic_obstacles:
- id: d0
  position: [20.63, 7.11]
  radius: 2.37
  speed: 0.42
  heading: -0.25
  motion: random_walk
- id: d1
  position: [74.59, 88.65]
  radius: 2.21
  speed: 0.31
  heading: -0.75
  motion: random_walk
- id: d2
  position: [39.77, 59.88]
  radius: 2.26
  speed: 0.75
  heading: -1.2
robots:
- id: lifter-0
  position: [64.39, 29.61]
  heading: -2.64
  speed: 0.63
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 5.38
  operating_cost: 1.91
  detection_range: 8.66
- id: pusher-1
  position: [23.14, 28.99]
  heading: 0.4
  speed: 1.03
  turn_rate: 0.59
  capabilities: [push]
  capacity: 3.85
  operating_cost: 1.0
  detection_range: 8.76
- id: gripper-2
  position: [83.62, 45.3]
  heading: 2.05
  speed: 1.23
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.55
  operating_cost: 1.02
  detection_range: 7.35
- id: gripper-3
  position: [25.85, 65.33]
  heading: 2.33
  speed: 1.56
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 1.01
  detection_range: 10.65
- id: lifter-4
  position: [52.73, 77.43]
  heading: 1.73
  speed: 0.68
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 3.14
  operating_cost: 2.08
  detection_range: 12.17
- id: allround-5
  position: [54.62, 59.63]
  heading: -1.51
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.05
  operating_cost: 3.48
  detection_range: 13.79
parts:
- id: wheel-1
  position: [84.24, 24.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [61.17, 5.63]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [56.27, 36.12]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [57.95, 11.37]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [58.1, 50.39]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [95.37, 20.18]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [46.99, 56.63]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [18.59, 59.78]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [5.15, 62.92]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [59.6, 77.7]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
edges:
- [wheel-1, shaft-1]
- [wheel-2, shaft-1]
- [wheel-3, shaft-2]
- [wheel-4, shaft-2]
- [shaft-1, screw-1]
- [shaft-2, screw-2]
- [screw-1, bed]
- [screw-2, bed]
- [bed, handle]
