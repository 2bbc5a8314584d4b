name: test50e-06
description: 'generated: graph cart, 8 robots, 10 parts, 8 obstacles, 1 moving'
goal:
  position: [65.05, 59.29]
  radius: 6.92
obstacles:
- id: c0
  shape: circle
  position: [91.54, 75.15]
  radius: 2.82
- id: c1
  shape: circle
  position: [52.31, 33.73]
  radius: 5.35
- id: b2
  shape: rect
  min: [51.36, 32.91]
  max: [60.16, 41.8]
- id: c3
  shape: circle
  position: [39.19, 67.97]
  radius: 3.88
- id: c5
  shape: circle
  position: [87.45, 73.65]
  radius: 2.79
- id: b6
  shape: rect
  min: [88.55, 45.76]
  max: [98.97, 56.38]
- id: c7
  shape: circle
  position: [78.89, 71.63]
  radius: 5.57
- id: c8
  shape: circle
  position: [91.39, 35.57]
  radius: 5.88
dynamic_obstacles:
- id: d0
  position: [12.55, 17.6]
  radius: 2.14
  speed: 0.75
  heading: 0.84
  motion: random_walk
robots:
- id: gripper-0
  position: [88.2, 20.45]
  heading: 0.46
  speed: 1.52
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 0.92
  detection_range: 11.12
- id: allround-1
  position: [76.07, 38.93]
  heading: -1.84
  speed: 0.96
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.74
  operating_cost: 2.67
  detection_range: 7.37
- id: lifter-2
  position: [42.96, 56.53]
  heading: 1.58
  speed: 0.84
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 5.74
  operating_cost: 1.93
  detection_range: 12.29
- id: allround-3
  position: [25.01, 19.41]
  heading: -1.99
  speed: 0.91
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.1
  operating_cost: 3.04
  detection_range: 7.36
- id: pusher-4
  position: [31.16, 65.23]
  heading: -1.85
  speed: 1.23
  turn_rate: 0.32
  capabilities: [push]
  capacity: 2.76
  operating_cost: 0.92
  detection_range: 8.71
- id: pusher-5
  position: [70.32, 29.16]
  heading: 1.62
  speed: 0.83
  turn_rate: 0.57
  capabilities: [push]
  capacity: 3.45
  operating_cost: 1.01
  detection_range: 12.35
- id: gripper-6
  position: [48.91, 65.88]
  heading: 2.86
  speed: 1.3
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 1.11
  detection_range: 7.7
- id: allround-7
  position: [25.55, 82.87]
  heading: -2.36
  speed: 0.97
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.77
  operating_cost: 2.71
  detection_range: 8.22
parts:
- id: wheel-1
  position: [73.68, 14.86]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [33.85, 84.92]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [71.21, 76.76]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [93.49, 95.75]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [11.81, 97.14]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [19.23, 69.23]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [51.42, 57.58]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [75.22, 83.53]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [49.37, 52.95]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [61.29, 26.95]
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
