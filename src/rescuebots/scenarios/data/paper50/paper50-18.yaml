name: paper50-18
description: 'generated: graph cart, 8 robots, 10 parts, 7 obstacles, 3 moving'
goal:
  position: [51.58, 50.9]
  radius: 5.8
obstacles:
- id: b0
  shape: rect
  min: [62.77, 29.01]
  max: [68.05, 37.57]
- id: c1
  shape: circle
  position: [85.38, 22.31]
  radius: 5.48
- id: b2
  shape: rect
  min: [0.88, 57.91]
  max: [7.58, 63.35]
- id: b3
  shape: rect
  min: [2.14, 36.29]
  max: [13.47, 38.48]
- id: c4
  shape: circle
  position: [49.59, 34.96]
  radius: 2.97
- id: b5
  shape: rect
  min: [27.31, 21.6]
  max: [34.9, 30.59]
- id: c6
  shape: circle
  position: [78.84, 71.71]
  radius: 5.01
dynamic_obstacles:
- id: d0
  position: [41.0, 75.38]
  radius: 1.13
  speed: 0.32
  heading: 2.63
  motion: random_walk
- id: d1
  position: [31.54, 36.1]
  radius: 2.07
  speed: 0.37
  heading: -2.21
- id: d2
  position: [42.42, 55.3]
  radius: 2.39
  speed: 0.36
  heading: -1.79
robots:
- id: allround-0
  position: [58.9, 7.33]
  heading: -1.6
  speed: 0.85
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 3.34
  operating_cost: 2.41
  detection_range: 8.46
- id: lifter-1
  position: [46.3, 53.01]
  heading: -0.21
  speed: 0.63
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 3.47
  operating_cost: 2.09
  detection_range: 12.81
- id: lifter-2
  position: [62.71, 86.57]
  heading: -1.95
  speed: 0.7
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 3.18
  operating_cost: 1.87
  detection_range: 12.95
- id: pusher-3
  position: [74.1, 52.28]
  heading: 2.95
  speed: 0.9
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.73
  operating_cost: 0.91
  detection_range: 12.44
- id: allround-4
  position: [42.85, 17.89]
  heading: 0.23
  speed: 0.94
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 2.74
  detection_range: 6.61
- id: gripper-5
  position: [89.28, 2.89]
  heading: 0.72
  speed: 1.05
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.08
  operating_cost: 0.95
  detection_range: 12.69
- id: gripper-6
  position: [20.16, 44.53]
  heading: 2.58
  speed: 1.44
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 1.17
  detection_range: 6.25
- id: allround-7
  position: [64.52, 56.04]
  heading: -0.93
  speed: 0.94
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.27
  operating_cost: 2.47
  detection_range: 13.84
parts:
- id: wheel-1
  position: [61.27, 66.3]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [6.49, 29.75]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [91.72, 47.78]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [86.33, 7.5]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [86.27, 50.6]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [63.83, 62.65]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [62.7, 92.13]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [42.89, 21.68]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [33.38, 65.32]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [54.87, 84.42]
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
