name: test50-18
description: 'generated: graph cart, 5 robots, 10 parts, 2 obstacles, 3 moving'
goal:
  position: [53.11, 60.35]
  radius: 7.18
obstacles:
- id: b0
  shape: rect
  min: [19.05, 25.47]
  max: [25.35, 28.95]
- id: b1
  shape: rect
  min: [41.02, 28.35]
  max: [48.63, 32.65]
dynamic_obstacles:
- id: d0
  position: [94.69, 13.22]
  radius: 2.2
  speed: 0.51
  heading: 2.24
  motion: random_walk
- id: d1
  position: [68.24, 35.18]
  radius: 1.03
  speed: 0.48
  heading: 2.8
- id: d2
  position: [32.6, 88.6]
  radius: 2.35
  speed: 0.44
  heading: 1.14
robots:
- id: pusher-0
  position: [25.08, 14.57]
  heading: -2.73
  speed: 1.01
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.59
  operating_cost: 0.87
  detection_range: 11.45
- id: gripper-1
  position: [76.5, 66.21]
  heading: 2.39
  speed: 1.17
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.11
  operating_cost: 0.88
  detection_range: 13.9
- id: allround-2
  position: [45.25, 42.37]
  heading: 3.06
  speed: 0.87
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.69
  operating_cost: 2.61
  detection_range: 7.06
- id: lifter-3
  position: [4.88, 40.87]
  heading: -0.84
  speed: 0.96
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 5.3
  operating_cost: 1.66
  detection_range: 9.63
- id: allround-4
  position: [29.75, 47.76]
  heading: 2.15
  speed: 1.14
  turn_rate: 0.6
  capabilities: [push, grip, lift]
  capacity: 2.96
  operating_cost: 2.81
  detection_range: 12.19
parts:
- id: wheel-1
  position: [61.27, 86.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [88.02, 77.12]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [22.24, 11.37]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [69.09, 20.82]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [63.99, 84.25]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [48.35, 15.07]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [82.77, 25.05]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [36.79, 25.07]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [37.07, 83.66]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [90.49, 73.25]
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
