name: test50c-42
description: 'generated: graph cart, 3 robots, 10 parts, 11 obstacles, 0 moving'
goal:
  position: [47.87, 30.91]
  radius: 7.65
obstacles:
- id: b0
  shape: rect
  min: [10.53, 40.3]
  max: [15.17, 46.35]
- id: c1
  shape: circle
  position: [32.24, 70.04]
  radius: 3.14
- id: b2
  shape: rect
  min: [32.5, 76.44]
  max: [46.08, 80.25]
- id: b3
  shape: rect
  min: [25.27, 6.88]
  max: [31.18, 20.81]
- id: c4
  shape: circle
  position: [2.46, 18.65]
  radius: 2.21
- id: c5
  shape: circle
  position: [88.15, 15.06]
  radius: 3.02
- id: b6
  shape: rect
  min: [1.95, 2.9]
  max: [9.21, 15.83]
- id: c7
  shape: circle
  position: [22.52, 39.92]
  radius: 4.48
- id: c8
  shape: circle
  position: [87.05, 16.73]
  radius: 5.26
- id: c9
  shape: circle
  position: [43.25, 88.23]
  radius: 4.01
- id: b10
  shape: rect
  min: [15.36, 2.17]
  max: [17.87, 11.53]
robots:
- id: lifter-0
  position: [65.7, 57.44]
  heading: 0.01
  speed: 0.81
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 3.6
  operating_cost: 1.66
  detection_range: 12.58
- id: pusher-1
  position: [41.05, 34.18]
  heading: -1.02
  speed: 1.21
  turn_rate: 0.51
  capabilities: [push]
  capacity: 2.53
  operating_cost: 1.12
  detection_range: 11.52
- id: gripper-2
  position: [50.84, 32.94]
  heading: -1.16
  speed: 1.13
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.92
  operating_cost: 1.12
  detection_range: 7.95
parts:
- id: wheel-1
  position: [70.35, 27.05]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [83.31, 30.58]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [48.21, 66.96]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [7.51, 35.2]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [54.0, 62.28]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [67.82, 19.39]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [14.33, 52.25]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [50.28, 51.32]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [50.67, 97.84]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [50.18, 92.87]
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
