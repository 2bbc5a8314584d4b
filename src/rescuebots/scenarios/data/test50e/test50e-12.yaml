name: test50e-12
description: 'generated: graph cart, 10 robots, 10 parts, 9 obstacles, 0 moving'
goal:
  position: [37.42, 60.34]
  radius: 6.98
obstacles:
- id: u-base
  shape: rect
  min: [51.85, 67.7]
  max: [68.41, 69.2]
- id: u-left
  shape: rect
  min: [50.35, 69.2]
  max: [51.85, 87.26]
- id: u-right
  shape: rect
  min: [68.41, 69.2]
  max: [69.91, 87.26]
- id: b0
  shape: rect
  min: [35.15, 31.65]
  max: [42.66, 38.39]
- id: b1
  shape: rect
  min: [57.95, 80.84]
  max: [64.2, 90.43]
- id: b2
  shape: rect
  min: [52.33, 80.95]
  max: [66.09, 83.23]
- id: c3
  shape: circle
  position: [61.44, 33.97]
  radius: 4.34
- id: b4
  shape: rect
  min: [52.97, 40.28]
  max: [59.44, 51.54]
- id: c5
  shape: circle
  position: [11.64, 44.57]
  radius: 3.89
robots:
- id: gripper-0
  position: [33.24, 12.07]
  heading: -2.2
  speed: 1.14
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 1.1
  detection_range: 13.21
- id: pusher-1
  position: [24.09, 55.6]
  heading: -0.4
  speed: 1.26
  turn_rate: 0.61
  capabilities: [push]
  capacity: 2.18
  operating_cost: 0.96
  detection_range: 11.3
- id: allround-2
  position: [26.81, 81.49]
  heading: -2.25
  speed: 0.99
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 3.26
  operating_cost: 2.75
  detection_range: 10.96
- id: allround-3
  position: [82.56, 17.2]
  heading: 0.22
  speed: 0.98
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.3
  operating_cost: 3.03
  detection_range: 7.18
- id: gripper-4
  position: [38.23, 86.05]
  heading: -1.06
  speed: 1.48
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.68
  operating_cost: 1.09
  detection_range: 9.05
- id: lifter-5
  position: [55.76, 1.95]
  heading: -2.95
  speed: 0.77
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 5.87
  operating_cost: 2.3
  detection_range: 11.79
- id: lifter-6
  position: [72.49, 62.57]
  heading: 0.08
  speed: 0.71
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 4.94
  operating_cost: 2.0
  detection_range: 8.84
- id: allround-7
  position: [30.87, 32.56]
  heading: -0.09
  speed: 0.89
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 3.32
  operating_cost: 3.52
  detection_range: 11.15
- id: allround-8
  position: [93.68, 67.71]
  heading: 1.01
  speed: 0.85
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.24
  operating_cost: 2.6
  detection_range: 13.84
- id: pusher-9
  position: [35.02, 77.85]
  heading: -1.73
  speed: 1.1
  turn_rate: 0.68
  capabilities: [push]
  capacity: 3.91
  operating_cost: 1.06
  detection_range: 11.86
parts:
- id: wheel-1
  position: [34.2, 80.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [7.91, 27.75]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [30.12, 72.87]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [95.69, 91.05]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [80.23, 39.64]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [79.9, 69.31]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [55.19, 11.21]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [70.77, 20.3]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [73.94, 51.82]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [5.59, 41.01]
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
