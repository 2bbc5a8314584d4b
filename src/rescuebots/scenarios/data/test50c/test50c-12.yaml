name: test50c-12
description: 'generated: graph cart, 9 robots, 10 parts, 9 obstacles, 0 moving'
goal:
  position: [65.13, 60.38]
  radius: 5.6
obstacles:
- id: b0
  shape: rect
  min: [11.46, 52.05]
  max: [25.4, 65.96]
- id: c1
  shape: circle
  position: [8.99, 77.64]
  radius: 5.07
- id: c2
  shape: circle
  position: [14.41, 32.98]
  radius: 4.35
- id: c3
  shape: circle
  position: [91.09, 39.67]
  radius: 3.44
- id: c4
  shape: circle
  position: [94.9, 24.11]
  radius: 4.25
- id: c5
  shape: circle
  position: [8.36, 85.17]
  radius: 3.19
- id: c6
  shape: circle
  position: [51.31, 41.8]
  radius: 3.6
- id: c7
  shape: circle
  position: [48.77, 80.16]
  radius: 3.48
- id: b8
  shape: rect
  min: [82.26, 32.85]
  max: [86.45, 46.28]
robots:
- id: gripper-0
  position: [26.3, 37.41]
  heading: -2.36
  speed: 1.33
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 1.12
  detection_range: 13.84
- id: allround-1
  position: [90.42, 94.75]
  heading: -1.88
  speed: 0.98
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 2.61
  operating_cost: 3.55
  detection_range: 8.69
- id: allround-2
  position: [69.2, 11.07]
  heading: 2.44
  speed: 1.01
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 2.43
  operating_cost: 3.43
  detection_range: 6.58
- id: pusher-3
  position: [86.37, 13.96]
  heading: -1.58
  speed: 1.03
  turn_rate: 0.31
  capabilities: [push]
  capacity: 2.88
  operating_cost: 0.98
  detection_range: 10.34
- id: gripper-4
  position: [61.47, 77.88]
  heading: -0.12
  speed: 1.3
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.85
  operating_cost: 0.96
  detection_range: 12.96
- id: lifter-5
  position: [65.06, 63.53]
  heading: -2.54
  speed: 0.66
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 3.64
  operating_cost: 1.83
  detection_range: 7.44
- id: gripper-6
  position: [35.6, 32.51]
  heading: -2.96
  speed: 1.6
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.92
  detection_range: 12.26
- id: allround-7
  position: [94.59, 12.78]
  heading: 0.35
  speed: 0.99
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 2.41
  operating_cost: 2.77
  detection_range: 11.73
- id: gripper-8
  position: [25.17, 7.17]
  heading: 2.78
  speed: 1.39
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 0.97
  detection_range: 10.66
parts:
- id: wheel-1
  position: [59.98, 71.6]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [66.63, 7.11]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [44.44, 69.27]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [48.65, 51.27]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [21.74, 90.54]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [53.45, 20.83]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [10.89, 14.81]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [36.84, 94.21]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [98.43, 57.04]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [60.89, 75.71]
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
