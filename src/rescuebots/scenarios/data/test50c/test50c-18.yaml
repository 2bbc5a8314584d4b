name: test50c-18
description: 'generated: graph cart, 10 robots, 10 parts, 11 obstacles, 3 moving'
goal:
  position: [51.43, 35.54]
  radius: 5.28
obstacles:
- id: b0
  shape: rect
  min: [20.69, 22.14]
  max: [23.02, 25.42]
- id: c1
  shape: circle
  position: [73.12, 63.12]
  radius: 4.61
- id: b2
  shape: rect
  min: [31.28, 48.83]
  max: [40.98, 61.61]
- id: c3
  shape: circle
  position: [42.92, 71.95]
  radius: 4.5
- id: b4
  shape: rect
  min: [37.91, 15.58]
  max: [48.2, 24.12]
- id: c5
  shape: circle
  position: [48.89, 79.29]
  radius: 4.5
- id: c6
  shape: circle
  position: [89.94, 77.48]
  radius: 4.23
- id: c7
  shape: circle
  position: [62.5, 70.24]
  radius: 3.53
- id: b8
  shape: rect
  min: [19.3, 17.5]
  max: [22.78, 27.35]
- id: b9
  shape: rect
  min: [0.84, 6.93]
  max: [6.56, 13.74]
- id: b10
  shape: rect
  min: [21.75, 81.39]
  max: [24.84, 90.19]
dynamic_obstacles:
- id: d0
  position: [91.3, 20.61]
  radius: 2.01
  speed: 0.33
  heading: -0.18
- id: d1
  position: [89.62, 4.65]
  radius: 1.88
  speed: 0.64
  heading: 1.9
  motion: random_walk
- id: d2
  position: [68.04, 6.95]
  radius: 1.79
  speed: 0.39
  heading: -0.36
robots:
- id: lifter-0
  position: [96.96, 58.8]
  heading: -1.96
  speed: 0.69
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 5.79
  operating_cost: 1.8
  detection_range: 8.06
- id: allround-1
  position: [24.6, 36.68]
  heading: -0.79
  speed: 0.97
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.21
  operating_cost: 3.48
  detection_range: 9.64
- id: allround-2
  position: [2.53, 55.07]
  heading: -2.17
  speed: 1.19
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.64
  operating_cost: 2.93
  detection_range: 6.79
- id: pusher-3
  position: [16.47, 38.54]
  heading: -2.8
  speed: 1.23
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.24
  operating_cost: 0.83
  detection_range: 6.83
- id: gripper-4
  position: [94.58, 3.88]
  heading: -2.45
  speed: 1.48
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 0.84
  detection_range: 8.2
- id: gripper-5
  position: [88.42, 60.75]
  heading: -1.33
  speed: 1.11
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 1.05
  detection_range: 13.42
- id: pusher-6
  position: [14.68, 13.03]
  heading: -2.01
  speed: 0.99
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.63
  operating_cost: 1.08
  detection_range: 11.51
- id: gripper-7
  position: [70.02, 15.31]
  heading: -3.05
  speed: 1.48
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.17
  detection_range: 10.39
- id: allround-8
  position: [60.96, 51.35]
  heading: 0.06
  speed: 1.02
  turn_rate: 0.38
  capabilities: [push, grip, lift]
  capacity: 3.11
  operating_cost: 2.86
  detection_range: 13.03
- id: pusher-9
  position: [31.29, 27.96]
  heading: -2.28
  speed: 0.91
  turn_rate: 0.55
  capabilities: [push]
  capacity: 2.47
  operating_cost: 0.81
  detection_range: 12.0
parts:
- id: wheel-1
  position: [86.13, 53.21]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [11.77, 61.96]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [76.24, 34.71]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [55.3, 4.78]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [81.52, 93.77]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [7.98, 94.27]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [5.48, 27.76]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [11.35, 45.2]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [90.54, 47.24]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [47.2, 62.87]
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
