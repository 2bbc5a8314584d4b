name: paper50-30
description: 'generated: graph cart, 6 robots, 10 parts, 5 obstacles, 3 moving'
goal:
  position: [58.89, 49.51]
  radius: 6.71
obstacles:
- id: b0
  shape: rect
  min: [62.11, 60.18]
  max: [68.6, 72.08]
- id: b1
  shape: rect
  min: [20.43, 58.49]
  max: [28.21, 62.67]
- id: b2
  shape: rect
  min: [26.47, 81.69]
  max: [28.99, 95.39]
- id: c3
  shape: circle
  position: [36.75, 19.78]
  radius: 5.65
- id: c4
  shape: circle
  position: [78.0, 18.02]
  radius: 5.31
dynamic_obstacles:
- id: d0
  position: [65.8, 90.64]
  radius: 1.92
  speed: 0.56
  heading: -3.14
  motion: random_walk
- id: d1
  position: [35.35, 81.37]
  radius: 1.11
  speed: 0.71
  heading: 2.41
  motion: random_walk
- id: d2
  position: [73.07, 52.83]
  radius: 1.97
  speed: 0.66
  heading: -0.88
  motion: random_walk
robots:
- id: lifter-0
  position: [79.57, 38.89]
  heading: -1.15
  speed: 0.73
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 2.31
  detection_range: 13.28
- id: gripper-1
  position: [56.45, 92.48]
  heading: 2.65
  speed: 1.49
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 1.08
  detection_range: 7.06
- id: allround-2
  position: [20.21, 77.51]
  heading: 2.38
  speed: 1.13
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.47
  operating_cost: 2.98
  detection_range: 6.87
- id: pusher-3
  position: [74.42, 41.06]
  heading: -1.8
  speed: 0.81
  turn_rate: 0.3
  capabilities: [push]
  capacity: 3.18
  operating_cost: 1.18
  detection_range: 12.62
- id: pusher-4
  position: [53.4, 52.0]
  heading: -0.17
  speed: 1.24
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.03
  operating_cost: 1.02
  detection_range: 9.5
- id: gripper-5
  position: [49.48, 21.19]
  heading: -2.96
  speed: 1.46
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.72
  operating_cost: 1.0
  detection_range: 7.03
parts:
- id: wheel-1
  position: [59.29, 88.05]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [19.69, 7.23]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [76.77, 30.96]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [82.73, 61.62]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [23.24, 21.66]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [40.37, 95.63]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [33.62, 91.55]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [2.5, 46.3]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [3.04, 32.0]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [59.94, 29.11]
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
