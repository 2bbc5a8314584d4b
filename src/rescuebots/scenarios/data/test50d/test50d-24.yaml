name: test50d-24
description: 'generated: graph cart, 10 robots, 10 parts, 0 obstacles, 0 moving'
goal:
  position: [63.38, 63.6]
  radius: 5.65
robots:
- id: lifter-0
  position: [71.49, 89.16]
  heading: 1.49
  speed: 0.66
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 4.57
  operating_cost: 2.08
  detection_range: 9.36
- id: lifter-1
  position: [28.97, 80.41]
  heading: 0.87
  speed: 0.78
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 4.07
  operating_cost: 2.21
  detection_range: 13.68
- id: allround-2
  position: [44.42, 91.39]
  heading: 1.96
  speed: 1.17
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.7
  operating_cost: 3.24
  detection_range: 6.54
- id: gripper-3
  position: [22.58, 68.41]
  heading: -2.25
  speed: 1.12
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 1.14
  detection_range: 12.29
- id: gripper-4
  position: [59.48, 87.32]
  heading: 2.74
  speed: 1.21
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.42
  operating_cost: 1.07
  detection_range: 12.19
- id: pusher-5
  position: [45.32, 34.64]
  heading: 2.53
  speed: 1.16
  turn_rate: 0.71
  capabilities: [push]
  capacity: 3.75
  operating_cost: 1.19
  detection_range: 10.97
- id: allround-6
  position: [25.69, 55.28]
  heading: 0.4
  speed: 0.98
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.9
  operating_cost: 2.77
  detection_range: 12.41
- id: allround-7
  position: [37.98, 35.69]
  heading: -0.56
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.53
  operating_cost: 3.5
  detection_range: 12.23
- id: lifter-8
  position: [39.18, 17.46]
  heading: -0.28
  speed: 0.76
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 5.53
  operating_cost: 1.77
  detection_range: 7.59
- id: lifter-9
  position: [22.43, 12.71]
  heading: 0.41
  speed: 0.84
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 5.43
  operating_cost: 1.78
  detection_range: 6.87
parts:
- id: wheel-1
  position: [21.08, 90.79]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [91.64, 23.71]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [20.59, 17.95]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [78.15, 66.51]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [5.27, 71.54]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [32.61, 9.64]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [62.8, 20.7]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [86.44, 50.96]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [59.87, 12.1]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [3.49, 61.77]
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
