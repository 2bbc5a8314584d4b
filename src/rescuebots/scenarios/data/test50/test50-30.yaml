name: test50-30
description: 'generated: graph cart, 7 robots, 10 parts, 5 obstacles, 0 moving'
goal:
  position: [30.93, 49.43]
  radius: 6.61
obstacles:
- id: c0
  shape: circle
  position: [48.95, 30.18]
  radius: 2.23
- id: b1
  shape: rect
  min: [68.93, 43.4]
  max: [75.65, 47.15]
- id: b3
  shape: rect
  min: [61.73, 74.07]
  max: [73.73, 78.19]
- id: c4
  shape: circle
  position: [45.61, 23.14]
  radius: 2.97
- id: b5
  shape: rect
  min: [60.76, 50.53]
  max: [74.19, 56.09]
robots:
- id: allround-0
  position: [48.35, 3.44]
  heading: 2.03
  speed: 0.85
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 3.52
  detection_range: 8.78
- id: pusher-1
  position: [32.38, 37.35]
  heading: -2.14
  speed: 1.12
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.81
  operating_cost: 0.97
  detection_range: 8.22
- id: gripper-2
  position: [69.93, 2.78]
  heading: -1.64
  speed: 1.03
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 1.09
  detection_range: 6.99
- id: gripper-3
  position: [74.17, 11.16]
  heading: -2.74
  speed: 1.26
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.71
  operating_cost: 1.05
  detection_range: 9.48
- id: lifter-4
  position: [90.9, 35.83]
  heading: -0.39
  speed: 0.98
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 3.53
  operating_cost: 1.71
  detection_range: 13.03
- id: allround-5
  position: [66.48, 89.9]
  heading: 3.0
  speed: 1.14
  capabilities: [push, grip, lift]
  capacity: 2.31
  operating_cost: 3.56
  detection_range: 10.63
- id: allround-6
  position: [68.51, 84.71]
  heading: 1.96
  speed: 1.03
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.05
  operating_cost: 2.58
  detection_range: 6.89
parts:
- id: wheel-1
  position: [24.05, 77.02]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [25.15, 84.55]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [84.08, 51.55]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [67.54, 69.09]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [44.28, 95.17]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [96.56, 36.17]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [71.62, 91.72]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [46.09, 76.68]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [88.23, 9.3]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [48.35, 43.28]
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
