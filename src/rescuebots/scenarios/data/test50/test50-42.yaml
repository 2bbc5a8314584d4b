name: test50-42
description: 'generated: graph cart, 5 robots, 10 parts, 0 obstacles, 3 moving'
goal:
  position: [55.26, 52.25]
  radius: 6.64
dynamic_obstacles:
- id: d0
  position: [81.56, 95.28]
  radius: 1.75
  heading: -2.21
  motion: random_walk
- id: d1
  position: [51.78, 54.51]
  radius: 2.04
  speed: 0.56
  heading: 1.59
- id: d2
  position: [50.18, 6.47]
  radius: 1.35
  speed: 0.58
  heading: -2.71
  motion: random_walk
robots:
- id: gripper-0
  position: [28.28, 17.99]
  heading: -2.59
  speed: 1.36
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.49
  operating_cost: 1.15
  detection_range: 7.55
- id: pusher-1
  position: [25.55, 90.33]
  heading: 2.6
  speed: 1.22
  turn_rate: 0.47
  capabilities: [push]
  capacity: 2.96
  operating_cost: 1.16
  detection_range: 7.95
- id: gripper-2
  position: [88.62, 9.91]
  heading: 0.31
  speed: 1.25
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.81
  operating_cost: 1.16
  detection_range: 6.83
- id: lifter-3
  position: [97.63, 11.18]
  heading: -1.82
  speed: 0.79
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 4.4
  operating_cost: 1.62
  detection_range: 12.39
- id: allround-4
  position: [57.43, 29.08]
  heading: 1.36
  speed: 1.1
  turn_rate: 0.79
  capabilities: [push, grip, lift]
  capacity: 3.23
  operating_cost: 2.94
  detection_range: 9.53
parts:
- id: wheel-1
  position: [24.94, 71.37]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [16.33, 46.51]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [53.75, 89.76]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [81.47, 84.15]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [40.21, 96.66]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [48.11, 71.92]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [82.34, 62.48]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [57.81, 7.89]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [61.76, 96.81]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [85.33, 8.99]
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
