name: test50d-00
description: 'generated: graph cart, 8 robots, 10 parts, 0 obstacles, 0 moving'
goal:
  position: [54.06, 57.31]
  radius: 5.94
robots:
- id: gripper-0
  position: [44.5, 79.55]
  heading: 0.95
  speed: 1.26
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 0.81
  detection_range: 6.95
- id: pusher-1
  position: [10.3, 61.96]
  heading: -0.7
  speed: 1.13
  turn_rate: 0.7
  capabilities: [push]
  capacity: 3.73
  operating_cost: 0.83
  detection_range: 10.8
- id: lifter-2
  position: [50.69, 87.9]
  heading: 1.54
  speed: 0.78
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 5.82
  operating_cost: 2.39
  detection_range: 7.69
- id: gripper-3
  position: [2.65, 79.16]
  heading: -0.82
  speed: 1.18
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 1.05
  detection_range: 6.35
- id: gripper-4
  position: [67.11, 41.11]
  heading: 2.11
  speed: 1.52
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 1.08
  detection_range: 6.23
- id: pusher-5
  position: [45.5, 10.19]
  heading: -1.84
  speed: 1.19
  turn_rate: 0.43
  capabilities: [push]
  capacity: 2.22
  operating_cost: 1.01
  detection_range: 7.17
- id: allround-6
  position: [29.9, 61.11]
  heading: -2.92
  speed: 0.93
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 3.21
  operating_cost: 3.21
  detection_range: 11.87
- id: allround-7
  position: [54.15, 87.42]
  heading: 0.74
  speed: 0.92
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 2.52
  operating_cost: 3.31
  detection_range: 13.97
parts:
- id: wheel-1
  position: [27.4, 61.66]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [34.21, 55.49]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [4.06, 56.8]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [90.73, 26.19]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [86.42, 8.26]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [37.87, 60.34]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [31.43, 28.47]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [52.33, 90.75]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [6.25, 33.56]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [44.16, 36.14]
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
