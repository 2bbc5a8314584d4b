name: paper50-36
description: 'generated: graph cart, 6 robots, 10 parts, 8 obstacles, 1 moving'
goal:
  position: [47.72, 68.8]
  radius: 6.93
obstacles:
- id: b1
  shape: rect
  min: [40.4, 5.72]
  max: [48.84, 18.43]
- id: b2
  shape: rect
  min: [1.66, 13.93]
  max: [11.18, 26.22]
- id: c3
  shape: circle
  position: [23.13, 13.52]
  radius: 3.08
- id: c4
  shape: circle
  position: [44.16, 14.43]
  radius: 2.85
- id: b5
  shape: rect
  min: [47.1, 15.24]
  max: [55.06, 20.65]
- id: c6
  shape: circle
  position: [73.18, 33.69]
  radius: 5.89
- id: b8
  shape: rect
  min: [58.9, 77.75]
  max: [64.03, 82.48]
- id: c9
  shape: circle
  position: [37.44, 31.21]
  radius: 4.32
dynamic_obstacles:
- id: d0
  position: [62.18, 16.39]
  radius: 1.13
  speed: 0.43
  heading: 0.89
robots:
- id: pusher-0
  position: [46.92, 63.99]
  heading: -2.66
  speed: 1.06
  turn_rate: 0.36
  capabilities: [push]
  capacity: 3.32
  operating_cost: 0.94
  detection_range: 11.17
- id: lifter-1
  position: [87.67, 12.93]
  heading: 2.19
  speed: 0.62
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 3.46
  operating_cost: 2.26
  detection_range: 10.43
- id: gripper-2
  position: [32.3, 40.21]
  heading: -2.72
  speed: 1.01
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 0.8
  detection_range: 11.02
- id: gripper-3
  position: [34.92, 64.93]
  heading: 0.36
  speed: 1.04
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 0.96
  detection_range: 8.82
- id: allround-4
  position: [15.75, 80.78]
  heading: 2.99
  speed: 0.82
  turn_rate: 0.39
  capabilities: [push, grip, lift]
  capacity: 2.48
  operating_cost: 2.9
  detection_range: 7.27
- id: lifter-5
  position: [83.0, 29.82]
  heading: -0.19
  speed: 0.63
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 5.21
  operating_cost: 1.68
  detection_range: 11.56
parts:
- id: wheel-1
  position: [48.91, 42.07]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [60.55, 58.57]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [88.7, 24.19]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [29.46, 17.59]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [72.29, 10.62]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [32.18, 9.8]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [88.99, 88.25]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [67.68, 86.85]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [89.84, 6.49]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [93.57, 90.63]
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
