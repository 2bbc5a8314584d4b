name: test50-12
description: 'generated: graph cart, 8 robots, 10 parts, 5 obstacles, 0 moving'
goal:
  position: [57.58, 63.57]
  radius: 7.25
obstacles:
- id: b0
  shape: rect
  min: [5.16, 71.6]
  max: [15.62, 73.7]
- id: b1
  shape: rect
  min: [59.92, 41.58]
  max: [67.59, 50.66]
- id: c2
  shape: circle
  position: [84.03, 14.15]
  radius: 4.11
- id: b3
  shape: rect
  min: [0.61, 38.05]
  max: [2.62, 51.86]
- id: b4
  shape: rect
  min: [15.18, 79.3]
  max: [19.78, 81.72]
robots:
- id: gripper-0
  position: [92.57, 97.53]
  heading: 2.94
  speed: 1.26
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.52
  operating_cost: 1.06
  detection_range: 8.76
- id: gripper-1
  position: [41.31, 61.02]
  heading: 0.03
  speed: 1.3
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.61
  operating_cost: 1.07
  detection_range: 13.99
- id: pusher-2
  position: [93.25, 93.27]
  heading: -2.72
  speed: 1.02
  turn_rate: 0.58
  capabilities: [push]
  capacity: 2.3
  operating_cost: 1.17
  detection_range: 13.24
- id: lifter-3
  position: [88.58, 25.98]
  heading: -2.67
  speed: 0.67
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 3.28
  operating_cost: 1.86
  detection_range: 7.43
- id: gripper-4
  position: [27.11, 15.47]
  heading: -0.29
  speed: 1.43
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.35
  operating_cost: 1.18
  detection_range: 12.83
- id: allround-5
  position: [57.59, 61.14]
  heading: 2.04
  speed: 1.2
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.45
  operating_cost: 2.91
  detection_range: 7.25
- id: gripper-6
  position: [83.1, 94.12]
  heading: 0.52
  speed: 1.48
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.6
  operating_cost: 1.17
  detection_range: 13.77
- id: gripper-7
  position: [21.37, 31.21]
  heading: 2.61
  speed: 1.57
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.06
  operating_cost: 0.82
  detection_range: 11.45
parts:
- id: wheel-1
  position: [67.82, 34.09]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [83.54, 24.52]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [84.85, 46.43]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [53.35, 90.53]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [94.16, 60.74]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [35.06, 29.87]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [8.33, 92.21]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [24.26, 31.02]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [29.28, 84.87]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [8.6, 45.89]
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
