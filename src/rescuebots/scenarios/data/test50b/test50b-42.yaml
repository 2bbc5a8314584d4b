name: test50b-42
description: 'generated: graph cart, 4 robots, 10 parts, 5 obstacles, 0 moving'
goal:
  position: [46.61, 41.96]
  radius: 5.72
obstacles:
- id: c0
  shape: circle
  position: [30.93, 50.02]
  radius: 5.18
- id: b1
  shape: rect
  min: [79.47, 6.42]
  max: [89.81, 10.84]
- id: c2
  shape: circle
  position: [27.7, 20.3]
  radius: 5.06
- id: c3
  shape: circle
  position: [41.73, 88.33]
  radius: 5.49
- id: c4
  shape: circle
  position: [8.47, 90.78]
  radius: 4.83
robots:
- id: allround-0
  position: [28.6, 67.91]
  heading: 0.29
  speed: 0.95
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.87
  operating_cost: 2.92
  detection_range: 12.2
- id: pusher-1
  position: [59.53, 71.14]
  heading: 0.54
  speed: 0.9
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.73
  operating_cost: 0.85
  detection_range: 12.32
- id: lifter-2
  position: [87.08, 72.04]
  heading: -0.07
  speed: 0.77
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 3.21
  operating_cost: 1.95
  detection_range: 12.17
- id: gripper-3
  position: [91.09, 17.01]
  heading: 2.93
  speed: 1.13
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.5
  operating_cost: 0.82
  detection_range: 12.66
parts:
- id: wheel-1
  position: [6.41, 66.69]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [23.62, 56.23]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [30.94, 96.65]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [61.66, 78.15]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [56.95, 18.69]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [62.45, 62.5]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [35.76, 34.09]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [61.02, 57.5]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [82.67, 20.74]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [75.29, 37.73]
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
