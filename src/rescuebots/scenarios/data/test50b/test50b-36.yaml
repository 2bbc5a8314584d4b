name: test50b-36
description: 'generated: graph cart, 7 robots, 10 parts, 1 obstacles, 1 moving'
goal:
  position: [30.03, 69.47]
  radius: 5.75
obstacles:
- id: b0
  shape: rect
  min: [84.34, 90.52]
  max: [96.14, 97.82]
dynamic_obstacles:
- id: d0
  position: [80.28, 61.39]
  radius: 1.71
  speed: 0.62
  heading: -0.56
  motion: random_walk
robots:
- id: gripper-0
  position: [12.28, 79.13]
  heading: -2.79
  speed: 1.17
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 1.17
  detection_range: 13.42
- id: gripper-1
  position: [95.85, 45.4]
  heading: -0.68
  speed: 1.06
  turn_rate: 0.76
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 1.05
  detection_range: 11.25
- id: allround-2
  position: [26.93, 72.47]
  heading: -0.75
  speed: 0.84
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 2.75
  detection_range: 10.15
- id: allround-3
  position: [74.61, 79.32]
  heading: -0.68
  speed: 1.02
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.9
  operating_cost: 2.74
  detection_range: 12.79
- id: pusher-4
  position: [47.69, 75.0]
  heading: -1.77
  speed: 0.87
  turn_rate: 0.35
  capabilities: [push]
  capacity: 2.69
  operating_cost: 0.89
  detection_range: 11.83
- id: lifter-5
  position: [6.84, 66.18]
  heading: -1.76
  speed: 0.88
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 5.86
  operating_cost: 1.82
  detection_range: 9.1
- id: allround-6
  position: [10.58, 76.89]
  heading: 2.07
  speed: 0.84
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.91
  operating_cost: 2.41
  detection_range: 6.89
parts:
- id: wheel-1
  position: [17.3, 21.86]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [48.36, 81.55]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [85.9, 77.72]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [50.58, 38.77]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [47.11, 72.1]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [93.18, 76.31]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [80.48, 30.51]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [17.27, 95.38]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [53.05, 40.59]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [25.66, 52.04]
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
