name: test50e-00
description: 'generated: graph cart, 5 robots, 10 parts, 3 obstacles, 1 moving'
goal:
  position: [42.22, 51.67]
  radius: 7.12
obstacles:
- id: u-base
  shape: rect
  min: [68.83, 57.81]
  max: [85.15, 59.31]
- id: u-left
  shape: rect
  min: [67.33, 59.31]
  max: [68.83, 77.13]
- id: u-right
  shape: rect
  min: [85.15, 59.31]
  max: [86.65, 77.13]
dynamic_obstacles:
- id: d0
  position: [88.14, 11.47]
  radius: 1.54
  speed: 0.79
  heading: -2.31
robots:
- id: lifter-0
  position: [17.63, 65.97]
  heading: 0.11
  speed: 0.74
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 5.83
  operating_cost: 1.92
  detection_range: 10.1
- id: allround-1
  position: [51.45, 13.13]
  heading: -2.96
  speed: 0.81
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 3.04
  operating_cost: 3.11
  detection_range: 12.86
- id: gripper-2
  position: [35.26, 51.11]
  heading: -0.6
  speed: 1.55
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.46
  operating_cost: 0.8
  detection_range: 8.2
- id: pusher-3
  position: [58.62, 4.33]
  heading: -1.21
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.56
  operating_cost: 1.0
  detection_range: 9.09
- id: pusher-4
  position: [92.54, 66.81]
  heading: 2.76
  speed: 1.08
  capabilities: [push]
  capacity: 2.97
  operating_cost: 1.18
  detection_range: 10.23
parts:
- id: wheel-1
  position: [75.19, 29.67]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [33.42, 82.42]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [70.31, 91.48]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [80.12, 24.01]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [4.55, 9.76]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [53.9, 14.74]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [54.43, 40.93]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [16.45, 4.0]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [27.26, 73.85]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [22.68, 84.44]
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
