name: test50e-18
description: 'generated: graph cart, 10 robots, 10 parts, 3 obstacles, 3 moving'
goal:
  position: [33.97, 43.7]
  radius: 7.19
obstacles:
- id: b0
  shape: rect
  min: [82.95, 89.66]
  max: [91.24, 99.81]
- id: c1
  shape: circle
  position: [11.74, 26.17]
  radius: 2.42
- id: b2
  shape: rect
  min: [34.15, 10.54]
  max: [38.27, 22.47]
dynamic_obstacles:
- id: d0
  position: [7.86, 86.01]
  radius: 1.19
  speed: 0.7
  heading: 1.96
  motion: random_walk
- id: d1
  position: [70.96, 45.23]
  radius: 2.37
  speed: 0.6
  heading: -0.08
  motion: random_walk
- id: d2
  position: [12.21, 4.16]
  radius: 1.56
  speed: 0.46
  heading: -1.78
  motion: random_walk
robots:
- id: allround-0
  position: [39.5, 40.76]
  heading: -1.54
  speed: 1.08
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.65
  operating_cost: 2.86
  detection_range: 11.97
- id: lifter-1
  position: [76.18, 50.81]
  heading: 2.95
  speed: 0.68
  capabilities: [lift, push]
  capacity: 3.46
  operating_cost: 1.64
  detection_range: 10.41
- id: gripper-2
  position: [51.81, 32.82]
  heading: 2.08
  speed: 1.48
  turn_rate: 0.46
  capabilities: [grip]
  capacity: 1.55
  operating_cost: 1.12
  detection_range: 6.71
- id: gripper-3
  position: [42.85, 2.3]
  heading: -1.68
  speed: 1.4
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.82
  detection_range: 7.22
- id: pusher-4
  position: [29.55, 24.12]
  heading: 0.16
  speed: 0.99
  turn_rate: 0.62
  capabilities: [push]
  capacity: 2.47
  operating_cost: 1.0
  detection_range: 12.31
- id: allround-5
  position: [67.0, 67.98]
  heading: -0.58
  speed: 0.99
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.04
  operating_cost: 2.57
  detection_range: 13.74
- id: gripper-6
  position: [7.13, 3.21]
  heading: 0.01
  speed: 1.4
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 1.19
  detection_range: 10.07
- id: allround-7
  position: [6.91, 45.86]
  heading: 1.83
  speed: 0.95
  turn_rate: 0.76
  capabilities: [push, grip, lift]
  capacity: 3.09
  operating_cost: 2.61
  detection_range: 8.06
- id: pusher-8
  position: [47.9, 20.14]
  heading: -1.66
  speed: 1.25
  turn_rate: 0.72
  capabilities: [push]
  capacity: 3.98
  operating_cost: 1.03
  detection_range: 8.28
- id: allround-9
  position: [78.15, 96.68]
  heading: -0.66
  speed: 0.94
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.22
  operating_cost: 3.57
  detection_range: 10.12
parts:
- id: wheel-1
  position: [23.85, 52.48]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [73.48, 73.67]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [94.54, 7.04]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [39.85, 7.31]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [80.22, 78.73]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [67.4, 76.01]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [46.79, 38.35]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [92.46, 41.41]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [65.54, 93.27]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [66.52, 15.54]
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
