name: test50d-06
description: 'generated: graph cart, 5 robots, 10 parts, 5 obstacles, 0 moving'
goal:
  position: [69.67, 33.95]
  radius: 5.9
obstacles:
- id: c0
  shape: circle
  position: [31.18, 25.9]
  radius: 2.22
- id: c1
  shape: circle
  position: [73.56, 69.25]
  radius: 4.05
- id: c2
  shape: circle
  position: [31.59, 19.02]
  radius: 2.07
- id: c3
  shape: circle
  position: [21.48, 78.49]
  radius: 3.84
- id: c4
  shape: circle
  position: [92.42, 39.08]
  radius: 2.61
robots:
- id: lifter-0
  position: [98.42, 60.85]
  heading: 1.11
  speed: 0.91
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 4.14
  operating_cost: 1.73
  detection_range: 12.74
- id: allround-1
  position: [33.92, 63.96]
  heading: 0.34
  speed: 0.84
  turn_rate: 0.38
  capabilities: [push, grip, lift]
  capacity: 3.13
  operating_cost: 3.19
  detection_range: 9.14
- id: pusher-2
  position: [65.41, 50.54]
  heading: -1.55
  speed: 1.13
  turn_rate: 0.44
  capabilities: [push]
  capacity: 3.44
  operating_cost: 0.84
  detection_range: 11.88
- id: gripper-3
  position: [82.69, 69.47]
  heading: 2.17
  speed: 1.27
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.79
  operating_cost: 0.87
  detection_range: 10.12
- id: pusher-4
  position: [47.41, 18.16]
  heading: -2.73
  speed: 0.9
  turn_rate: 0.73
  capabilities: [push]
  capacity: 3.17
  operating_cost: 1.04
  detection_range: 11.43
parts:
- id: wheel-1
  position: [5.16, 74.72]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [44.21, 70.17]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [3.39, 25.01]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [44.31, 32.64]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [87.49, 35.87]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [90.58, 80.71]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [59.66, 25.9]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [94.93, 13.53]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [22.09, 60.52]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [97.49, 47.08]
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
