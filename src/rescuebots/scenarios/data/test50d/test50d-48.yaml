name: test50d-48
description: 'generated: graph cart, 7 robots, 10 parts, 4 obstacles, 0 moving'
goal:
  position: [49.43, 35.07]
  radius: 7.9
obstacles:
- id: b0
  shape: rect
  min: [11.33, 83.19]
  max: [24.75, 92.56]
- id: c1
  shape: circle
  position: [23.81, 63.46]
  radius: 3.03
- id: c2
  shape: circle
  position: [21.78, 86.27]
  radius: 3.18
- id: c3
  shape: circle
  position: [10.22, 54.85]
  radius: 2.05
robots:
- id: lifter-0
  position: [94.0, 59.01]
  heading: -2.17
  speed: 0.68
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 3.47
  operating_cost: 1.89
  detection_range: 12.07
- id: allround-1
  position: [95.51, 31.14]
  heading: 0.7
  speed: 1.06
  turn_rate: 0.6
  capabilities: [push, grip, lift]
  capacity: 2.22
  operating_cost: 3.28
  detection_range: 13.87
- id: lifter-2
  position: [18.23, 17.65]
  heading: 1.6
  speed: 0.7
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 5.61
  operating_cost: 1.7
  detection_range: 12.23
- id: pusher-3
  position: [10.66, 68.53]
  heading: -1.22
  speed: 1.15
  turn_rate: 0.72
  capabilities: [push]
  capacity: 2.62
  operating_cost: 1.14
  detection_range: 11.18
- id: allround-4
  position: [34.07, 81.9]
  heading: 0.94
  speed: 1.09
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.25
  operating_cost: 3.26
  detection_range: 10.74
- id: gripper-5
  position: [83.5, 77.75]
  heading: 0.48
  speed: 1.43
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.79
  operating_cost: 1.2
  detection_range: 11.77
- id: allround-6
  position: [84.44, 13.23]
  heading: -0.68
  speed: 1.16
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 2.14
  operating_cost: 2.63
  detection_range: 10.95
parts:
- id: wheel-1
  position: [90.73, 22.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [32.91, 11.35]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [78.03, 25.19]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [79.15, 47.51]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [82.57, 23.02]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [20.03, 15.57]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [25.32, 31.89]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [90.89, 84.27]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [15.72, 22.19]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [53.34, 65.32]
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
