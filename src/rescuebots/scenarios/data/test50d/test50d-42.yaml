name: test50d-42
description: 'generated: graph cart, 4 robots, 10 parts, 1 obstacles, 0 moving'
goal:
  position: [49.51, 39.87]
  radius: 5.92
obstacles:
- id: b0
  shape: rect
  min: [85.39, 20.83]
  max: [95.41, 28.0]
robots:
- id: pusher-0
  position: [74.89, 25.03]
  heading: 0.49
  speed: 1.06
  turn_rate: 0.45
  capabilities: [push]
  capacity: 2.05
  operating_cost: 0.9
  detection_range: 10.11
- id: lifter-1
  position: [50.34, 60.44]
  heading: 0.75
  speed: 0.7
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 3.16
  operating_cost: 2.0
  detection_range: 8.42
- id: gripper-2
  position: [93.91, 39.9]
  heading: 2.13
  speed: 1.24
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 1.03
  detection_range: 8.22
- id: allround-3
  position: [64.66, 59.26]
  heading: 0.37
  speed: 0.93
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 2.51
  operating_cost: 3.41
  detection_range: 13.78
parts:
- id: wheel-1
  position: [32.73, 57.55]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [77.17, 71.8]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [58.62, 11.22]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [90.65, 95.3]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [17.49, 70.8]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [60.03, 30.07]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [90.78, 76.71]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [31.61, 46.93]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [16.6, 92.77]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [80.62, 82.18]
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
