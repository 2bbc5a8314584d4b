name: test50c-06
description: 'generated: graph cart, 8 robots, 10 parts, 0 obstacles, 2 moving'
goal:
  position: [38.01, 66.98]
  radius: 6.47
dynamic_obstacles:
- id: d0
  position: [82.21, 19.45]
  radius: 2.06
  speed: 0.41
  heading: 0.03
  motion: random_walk
- id: d1
  position: [41.12, 93.68]
  radius: 2.07
  speed: 0.69
  heading: 0.64
robots:
- id: gripper-0
  position: [25.74, 25.49]
  heading: 1.48
  speed: 1.47
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 0.95
  detection_range: 6.06
- id: lifter-1
  position: [20.42, 74.13]
  heading: 1.91
  speed: 0.87
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.57
  operating_cost: 2.34
  detection_range: 9.69
- id: pusher-2
  position: [56.15, 47.97]
  heading: -2.12
  turn_rate: 0.56
  capabilities: [push]
  capacity: 2.88
  operating_cost: 1.05
  detection_range: 12.09
- id: gripper-3
  position: [48.47, 84.08]
  heading: -1.18
  speed: 1.32
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.81
  detection_range: 10.85
- id: gripper-4
  position: [64.18, 76.15]
  heading: -1.74
  speed: 1.11
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 1.11
  detection_range: 6.9
- id: allround-5
  position: [35.76, 75.04]
  heading: 0.67
  speed: 0.85
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 3.08
  operating_cost: 3.43
  detection_range: 12.12
- id: allround-6
  position: [46.42, 57.43]
  heading: -1.8
  speed: 1.08
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.04
  operating_cost: 2.68
  detection_range: 10.89
- id: gripper-7
  position: [67.61, 88.67]
  heading: 0.97
  speed: 1.26
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.24
  operating_cost: 1.12
  detection_range: 6.34
parts:
- id: wheel-1
  position: [76.93, 9.16]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [57.26, 57.54]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [82.8, 53.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [8.68, 76.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [86.64, 6.37]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [60.98, 81.69]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [24.04, 91.73]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [52.64, 9.5]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [30.25, 36.88]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [34.15, 31.29]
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
