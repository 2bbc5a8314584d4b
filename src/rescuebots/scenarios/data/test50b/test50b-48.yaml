name: test50b-48
description: 'generated: graph cart, 3 robots, 10 parts, 6 obstacles, 1 moving'
goal:
  position: [53.52, 37.63]
  radius: 6.23
obstacles:
- id: u-base
  shape: rect
  min: [61.18, 24.77]
  max: [79.36, 26.27]
- id: u-left
  shape: rect
  min: [59.68, 6.59]
  max: [61.18, 26.27]
- id: u-right
  shape: rect
  min: [79.36, 6.59]
  max: [80.86, 26.27]
- id: c0
  shape: circle
  position: [88.3, 79.03]
  radius: 5.36
- id: b1
  shape: rect
  min: [21.0, 9.42]
  max: [28.77, 15.08]
- id: c2
  shape: circle
  position: [35.35, 44.43]
  radius: 3.38
dynamic_obstacles:
- id: d0
  position: [73.96, 15.08]
  radius: 1.37
  speed: 0.42
  heading: -0.35
  motion: random_walk
robots:
- id: lifter-0
  position: [18.66, 3.64]
  heading: 1.93
  speed: 0.64
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 4.17
  operating_cost: 2.35
  detection_range: 13.47
- id: gripper-1
  position: [14.52, 76.52]
  heading: -2.05
  speed: 1.41
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.94
  detection_range: 11.43
- id: pusher-2
  position: [86.13, 16.43]
  heading: -2.47
  speed: 1.11
  turn_rate: 0.3
  capabilities: [push]
  capacity: 3.76
  operating_cost: 0.95
  detection_range: 9.19
parts:
- id: wheel-1
  position: [70.03, 89.27]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [83.11, 89.58]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [63.44, 56.82]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [24.48, 23.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [97.5, 59.86]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [48.22, 61.43]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [36.63, 95.74]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [65.19, 74.07]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [14.52, 9.2]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [44.34, 48.18]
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
