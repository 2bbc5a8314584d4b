name: test50-48
description: 'generated: graph cart, 8 robots, 10 parts, 5 obstacles, 1 moving'
goal:
  position: [43.53, 53.71]
obstacles:
- id: u-base
  shape: rect
  min: [25.3, 33.68]
  max: [52.44, 35.18]
- id: u-left
  shape: rect
  min: [23.8, 6.54]
  max: [25.3, 35.18]
- id: u-right
  shape: rect
  min: [52.44, 6.54]
  max: [53.94, 35.18]
- id: c0
  shape: circle
  position: [8.76, 53.59]
  radius: 5.12
- id: b1
  shape: rect
  min: [46.31, 84.7]
  max: [59.19, 92.15]
dynamic_obstacles:
- id: d0
  position: [63.28, 51.25]
  radius: 2.39
  speed: 0.69
  heading: 2.28
  motion: random_walk
robots:
- id: pusher-0
  position: [85.67, 56.45]
  heading: -0.48
  speed: 0.82
  turn_rate: 0.68
  capabilities: [push]
  capacity: 2.41
  operating_cost: 1.06
  detection_range: 9.73
- id: lifter-1
  position: [27.04, 58.09]
  heading: 0.91
  speed: 0.92
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 3.25
  operating_cost: 1.69
  detection_range: 6.16
- id: gripper-2
  position: [95.45, 20.72]
  heading: -1.43
  speed: 1.41
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 1.09
  detection_range: 9.07
- id: allround-3
  position: [24.04, 48.19]
  heading: 2.72
  speed: 1.15
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.39
  operating_cost: 3.5
  detection_range: 7.32
- id: allround-4
  position: [53.52, 72.63]
  heading: 2.94
  speed: 0.91
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 3.24
  operating_cost: 2.44
  detection_range: 8.49
- id: allround-5
  position: [26.86, 72.3]
  heading: 2.31
  speed: 0.82
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 2.16
  operating_cost: 3.51
  detection_range: 6.8
- id: gripper-6
  position: [42.02, 73.16]
  heading: 2.05
  speed: 1.52
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 1.11
  detection_range: 7.14
- id: pusher-7
  position: [2.7, 12.96]
  heading: -1.47
  speed: 1.07
  turn_rate: 0.48
  capabilities: [push]
  capacity: 2.09
  operating_cost: 1.03
  detection_range: 8.04
parts:
- id: wheel-1
  position: [24.43, 57.24]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [48.34, 70.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [65.76, 36.27]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [83.42, 49.22]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [93.16, 73.15]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [60.46, 2.89]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [22.74, 63.43]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [3.97, 88.19]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [65.73, 10.04]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [5.18, 5.65]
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
