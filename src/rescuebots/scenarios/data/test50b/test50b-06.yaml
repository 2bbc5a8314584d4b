name: test50b-06
description: 'generated: graph cart, 4 robots, 10 parts, 10 obstacles, 0 moving'
goal:
  position: [59.39, 42.47]
  radius: 5.6
obstacles:
- id: c0
  shape: circle
  position: [65.37, 16.97]
  radius: 5.8
- id: b1
  shape: rect
  min: [56.89, 64.92]
  max: [66.42, 73.93]
- id: b2
  shape: rect
  min: [56.17, 7.34]
  max: [68.49, 9.53]
- id: b4
  shape: rect
  min: [75.2, 44.22]
  max: [82.38, 49.09]
- id: c5
  shape: circle
  position: [89.4, 58.03]
  radius: 3.72
- id: b6
  shape: rect
  min: [89.12, 85.85]
  max: [97.72, 93.32]
- id: c7
  shape: circle
  position: [7.43, 66.89]
  radius: 5.31
- id: b8
  shape: rect
  min: [1.23, 2.23]
  max: [3.51, 9.73]
- id: c9
  shape: circle
  position: [53.16, 86.54]
  radius: 2.94
- id: c10
  shape: circle
  position: [86.34, 82.7]
  radius: 3.75
robots:
- id: allround-0
  position: [39.5, 43.71]
  heading: 3.14
  speed: 0.95
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 3.12
  operating_cost: 3.15
  detection_range: 7.73
- id: pusher-1
  position: [43.65, 87.31]
  heading: 2.27
  speed: 1.12
  turn_rate: 0.44
  capabilities: [push]
  capacity: 2.39
  operating_cost: 1.07
  detection_range: 13.78
- id: gripper-2
  position: [31.54, 73.78]
  heading: -2.75
  speed: 1.44
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 0.96
  detection_range: 7.77
- id: lifter-3
  position: [69.69, 39.67]
  heading: 2.62
  speed: 0.63
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 4.73
  operating_cost: 2.35
  detection_range: 13.87
parts:
- id: wheel-1
  position: [10.69, 41.69]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [47.3, 44.64]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [78.2, 60.86]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [13.79, 32.6]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [12.77, 22.75]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [26.81, 39.48]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [18.12, 20.43]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [39.34, 3.32]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [51.71, 61.39]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [36.78, 46.12]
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
