name: test50-24
description: 'generated: graph cart, 9 robots, 10 parts, 8 obstacles, 3 moving'
goal:
  position: [47.67, 52.14]
  radius: 5.27
obstacles:
- id: c0
  shape: circle
  position: [17.94, 69.01]
  radius: 4.5
- id: c1
  shape: circle
  position: [22.24, 77.63]
  radius: 3.64
- id: c2
  shape: circle
  position: [38.96, 66.35]
  radius: 2.15
- id: c3
  shape: circle
  position: [79.18, 52.45]
  radius: 4.87
- id: c4
  shape: circle
  position: [25.06, 8.78]
  radius: 5.42
- id: c5
  shape: circle
  position: [68.62, 3.65]
  radius: 2.22
- id: c6
  shape: circle
  position: [33.27, 49.15]
  radius: 4.74
- id: b7
  shape: rect
  min: [13.95, 52.65]
  max: [27.51, 60.0]
dynamic_obstacles:
- id: d0
  position: [48.73, 71.2]
  radius: 2.09
  speed: 0.54
  heading: 1.42
  motion: random_walk
- id: d1
  position: [7.21, 67.01]
  radius: 1.51
  speed: 0.38
  heading: -2.6
  motion: random_walk
- id: d2
  position: [52.01, 54.5]
  radius: 1.28
  speed: 0.21
  heading: -1.67
robots:
- id: pusher-0
  position: [61.81, 61.85]
  heading: -1.4
  speed: 1.03
  turn_rate: 0.39
  capabilities: [push]
  capacity: 3.09
  operating_cost: 1.12
  detection_range: 7.05
- id: lifter-1
  position: [48.05, 95.52]
  heading: 1.76
  speed: 0.63
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 4.38
  operating_cost: 1.92
  detection_range: 7.38
- id: lifter-2
  position: [52.4, 58.07]
  heading: 3.05
  speed: 0.95
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 3.18
  operating_cost: 1.68
  detection_range: 11.35
- id: allround-3
  position: [37.74, 12.15]
  heading: 1.97
  speed: 0.99
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 3.0
  operating_cost: 3.48
  detection_range: 6.63
- id: pusher-4
  position: [61.96, 41.52]
  heading: -0.65
  speed: 1.08
  turn_rate: 0.33
  capabilities: [push]
  capacity: 2.26
  operating_cost: 1.18
  detection_range: 13.21
- id: gripper-5
  position: [9.63, 55.95]
  heading: 2.79
  speed: 1.27
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.09
  detection_range: 6.52
- id: allround-6
  position: [57.59, 24.99]
  heading: -1.07
  speed: 1.14
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.01
  operating_cost: 2.44
  detection_range: 8.75
- id: allround-7
  position: [41.75, 76.21]
  heading: 1.6
  speed: 1.12
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.71
  detection_range: 11.86
- id: gripper-8
  position: [45.24, 96.51]
  heading: -1.71
  speed: 1.52
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.2
  operating_cost: 1.15
  detection_range: 12.0
parts:
- id: wheel-1
  position: [60.89, 79.55]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [15.7, 26.09]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [86.23, 91.14]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [29.14, 68.54]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [84.84, 40.42]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [58.66, 15.81]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [41.16, 39.09]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [21.32, 42.91]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [3.27, 12.72]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [4.35, 27.11]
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
