name: test50c-36
description: 'generated: graph cart, 4 robots, 10 parts, 8 obstacles, 0 moving'
goal:
  position: [65.0, 66.85]
  radius: 6.28
obstacles:
- id: b0
  shape: rect
  min: [72.75, 73.94]
  max: [80.24, 83.13]
- id: c1
  shape: circle
  position: [28.99, 20.5]
  radius: 3.0
- id: b2
  shape: rect
  min: [76.57, 79.75]
  max: [89.59, 90.21]
- id: c3
  shape: circle
  position: [23.61, 24.03]
  radius: 5.67
- id: b4
  shape: rect
  min: [51.31, 37.4]
  max: [55.1, 46.94]
- id: c5
  shape: circle
  position: [30.6, 72.83]
  radius: 5.5
- id: b6
  shape: rect
  min: [14.24, 92.49]
  max: [20.67, 95.75]
- id: c7
  shape: circle
  position: [72.04, 45.14]
  radius: 3.28
robots:
- id: gripper-0
  position: [37.52, 83.56]
  heading: -2.15
  speed: 1.58
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.54
  operating_cost: 1.19
  detection_range: 10.26
- id: lifter-1
  position: [41.85, 5.79]
  heading: -2.42
  speed: 0.87
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 3.95
  operating_cost: 1.96
  detection_range: 9.64
- id: pusher-2
  position: [7.26, 47.86]
  heading: -0.6
  turn_rate: 0.71
  capabilities: [push]
  capacity: 3.5
  operating_cost: 0.9
  detection_range: 9.44
- id: allround-3
  position: [30.27, 36.2]
  heading: 0.83
  speed: 0.88
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.15
  operating_cost: 3.37
  detection_range: 11.21
parts:
- id: wheel-1
  position: [31.3, 12.89]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [64.99, 42.31]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [81.43, 21.74]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [97.46, 63.5]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [27.93, 45.79]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [95.47, 29.1]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [45.58, 91.86]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [6.06, 3.12]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [64.29, 10.64]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [86.82, 47.51]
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
