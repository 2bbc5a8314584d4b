name: test50b-24
description: 'generated: graph cart, 4 robots, 10 parts, 5 obstacles, 3 moving'
goal:
  position: [48.6, 54.05]
  radius: 5.28
obstacles:
- id: b0
  shape: rect
  min: [12.99, 56.98]
  max: [23.01, 63.8]
- id: b1
  shape: rect
  min: [36.63, 18.68]
  max: [49.06, 21.56]
- id: c2
  shape: circle
  position: [14.21, 89.04]
  radius: 4.53
- id: b3
  shape: rect
  min: [47.04, 77.5]
  max: [52.15, 80.25]
- id: c4
  shape: circle
  position: [39.69, 84.76]
  radius: 5.78
dynamic_obstacles:
- id: d0
  position: [60.35, 48.11]
  radius: 1.04
  speed: 0.24
  heading: 3.04
  motion: random_walk
- id: d1
  position: [21.27, 81.75]
  radius: 1.07
  speed: 0.55
  heading: 0.58
  motion: random_walk
- id: d2
  position: [64.9, 77.94]
  radius: 2.44
  speed: 0.69
  heading: -0.62
  motion: random_walk
robots:
- id: lifter-0
  position: [8.54, 60.06]
  heading: -1.13
  speed: 0.82
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 3.73
  operating_cost: 2.27
  detection_range: 11.26
- id: allround-1
  position: [88.05, 27.47]
  heading: 2.3
  speed: 1.06
  turn_rate: 0.39
  capabilities: [push, grip, lift]
  capacity: 3.13
  operating_cost: 3.43
  detection_range: 9.68
- id: gripper-2
  position: [73.65, 28.06]
  heading: 2.71
  speed: 1.37
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.79
  operating_cost: 0.96
  detection_range: 7.5
- id: pusher-3
  position: [79.64, 84.57]
  heading: 2.48
  speed: 0.82
  turn_rate: 0.59
  capabilities: [push]
  capacity: 2.35
  operating_cost: 0.92
  detection_range: 10.62
parts:
- id: wheel-1
  position: [36.37, 63.78]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [33.68, 95.57]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [5.16, 68.64]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [71.92, 44.37]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [42.39, 15.39]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [21.36, 94.76]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [61.62, 33.65]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [75.76, 43.85]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [9.92, 53.63]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [75.97, 6.85]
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
