name: test50e-30
description: 'generated: graph cart, 10 robots, 10 parts, 0 obstacles, 0 moving'
goal:
  position: [41.35, 64.08]
  radius: 5.74
robots:
- id: pusher-0
  position: [88.79, 7.2]
  heading: -0.48
  speed: 0.87
  turn_rate: 0.73
  capabilities: [push]
  capacity: 2.52
  operating_cost: 1.19
  detection_range: 7.56
- id: lifter-1
  position: [7.88, 87.94]
  heading: 1.58
  speed: 0.93
  turn_rate: 0.49
  capabilities: [lift, push]
  capacity: 3.2
  operating_cost: 2.03
  detection_range: 8.81
- id: allround-2
  position: [12.26, 33.89]
  heading: 2.47
  speed: 1.13
  turn_rate: 0.76
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 2.58
  detection_range: 9.42
- id: allround-3
  position: [94.79, 90.49]
  heading: 1.13
  speed: 0.81
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.54
  operating_cost: 3.0
  detection_range: 13.72
- id: allround-4
  position: [11.22, 38.17]
  heading: 0.4
  speed: 1.12
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 3.13
  operating_cost: 3.0
  detection_range: 11.69
- id: allround-5
  position: [31.89, 30.61]
  heading: -1.1
  speed: 1.05
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 3.32
  operating_cost: 3.42
  detection_range: 7.24
- id: gripper-6
  position: [28.32, 55.03]
  heading: -1.72
  speed: 1.3
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.91
  operating_cost: 1.19
  detection_range: 11.62
- id: gripper-7
  position: [18.02, 18.75]
  heading: 1.53
  speed: 1.52
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.94
  detection_range: 8.61
- id: gripper-8
  position: [84.39, 5.42]
  heading: -0.73
  speed: 1.34
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.51
  operating_cost: 1.04
  detection_range: 8.14
- id: pusher-9
  position: [75.18, 41.15]
  heading: -0.58
  speed: 1.22
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.86
  operating_cost: 0.94
  detection_range: 10.04
parts:
- id: wheel-1
  position: [12.79, 58.2]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [59.6, 92.03]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [49.72, 20.51]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [73.14, 64.49]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [71.27, 10.6]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [84.37, 59.5]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [54.62, 64.48]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [51.52, 75.24]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [65.02, 31.68]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [31.73, 71.69]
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
