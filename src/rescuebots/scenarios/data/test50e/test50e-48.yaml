name: test50e-48
description: 'generated: graph cart, 6 robots, 10 parts, 2 obstacles, 0 moving'
goal:
  position: [53.07, 39.17]
  radius: 6.14
obstacles:
- id: c0
  shape: circle
  position: [6.76, 92.11]
  radius: 3.57
- id: c1
  shape: circle
  position: [24.01, 55.03]
  radius: 2.73
robots:
- id: allround-0
  position: [16.86, 14.37]
  heading: -1.87
  speed: 1.18
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 3.46
  operating_cost: 2.45
  detection_range: 12.32
- id: lifter-1
  position: [13.17, 7.86]
  heading: 2.13
  speed: 0.69
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 3.69
  operating_cost: 1.66
  detection_range: 6.5
- id: allround-2
  position: [90.72, 8.08]
  heading: -2.03
  speed: 1.02
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.65
  operating_cost: 2.91
  detection_range: 13.27
- id: gripper-3
  position: [17.17, 12.9]
  heading: 2.58
  speed: 1.52
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.48
  operating_cost: 0.87
  detection_range: 8.26
- id: pusher-4
  position: [64.47, 39.37]
  heading: -2.0
  speed: 1.27
  turn_rate: 0.42
  capabilities: [push]
  capacity: 3.04
  operating_cost: 0.85
  detection_range: 12.54
- id: gripper-5
  position: [18.51, 38.11]
  heading: 0.16
  speed: 1.34
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 1.16
  detection_range: 10.36
parts:
- id: wheel-1
  position: [30.23, 74.48]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [64.84, 96.56]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [26.93, 33.05]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [29.08, 88.12]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [30.96, 4.1]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [73.29, 26.21]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [61.03, 80.33]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [70.94, 53.95]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [84.8, 68.42]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [44.55, 55.14]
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
