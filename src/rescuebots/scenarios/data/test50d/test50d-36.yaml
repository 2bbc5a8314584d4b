name: test50d-36
description: 'generated: graph cart, 5 robots, 10 parts, 10 obstacles, 3 moving'
goal:
  position: [30.14, 49.56]
  radius: 7.3
obstacles:
- id: c0
  shape: circle
  position: [46.89, 11.17]
  radius: 2.6
- id: b1
  shape: rect
  min: [92.9, 39.93]
  max: [98.26, 43.13]
- id: b2
  shape: rect
  min: [41.66, 57.85]
  max: [52.41, 67.35]
- id: c3
  shape: circle
  position: [35.7, 84.12]
  radius: 2.29
- id: b4
  shape: rect
  min: [51.29, 77.83]
  max: [58.15, 84.36]
- id: c5
  shape: circle
  position: [24.17, 15.16]
  radius: 2.43
- id: c7
  shape: circle
  position: [26.05, 92.01]
  radius: 3.9
- id: b8
  shape: rect
  min: [76.74, 13.96]
  max: [86.84, 24.52]
- id: c9
  shape: circle
  position: [10.04, 19.85]
  radius: 4.67
- id: c10
  shape: circle
  position: [70.1, 7.03]
  radius: 4.71
dynamic_obstacles:
- id: d0
  position: [30.52, 85.12]
  radius: 1.06
  speed: 0.32
  heading: 3.11
  motion: random_walk
- id: d1
  position: [40.11, 44.12]
  radius: 1.67
  speed: 0.26
  heading: -1.42
  motion: random_walk
- id: d2
  position: [26.43, 9.59]
  radius: 1.33
  speed: 0.73
  heading: 1.47
  motion: random_walk
robots:
- id: pusher-0
  position: [31.67, 31.64]
  speed: 0.94
  turn_rate: 0.53
  capabilities: [push]
  capacity: 3.24
  operating_cost: 1.15
  detection_range: 6.56
- id: allround-1
  position: [13.26, 60.34]
  heading: -0.02
  speed: 1.15
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 3.49
  operating_cost: 2.5
  detection_range: 9.28
- id: allround-2
  position: [43.83, 77.61]
  heading: -0.78
  speed: 1.09
  turn_rate: 0.78
  capabilities: [push, grip, lift]
  capacity: 3.5
  operating_cost: 3.59
  detection_range: 14.0
- id: lifter-3
  position: [2.87, 13.57]
  heading: -1.76
  speed: 0.69
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 5.46
  operating_cost: 1.96
  detection_range: 6.76
- id: gripper-4
  position: [39.46, 34.38]
  heading: 3.13
  speed: 1.51
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.21
  operating_cost: 1.11
  detection_range: 9.35
parts:
- id: wheel-1
  position: [59.1, 25.0]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [63.16, 26.88]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [75.27, 36.92]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [61.4, 88.09]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [96.39, 55.86]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [32.33, 36.09]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [68.83, 91.94]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [66.8, 69.51]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [52.73, 26.05]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [30.44, 63.65]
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
