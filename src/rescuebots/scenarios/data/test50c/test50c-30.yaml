name: test50c-30
description: 'generated: graph cart, 3 robots, 10 parts, 2 obstacles, 2 moving'
goal:
  position: [55.83, 65.23]
  radius: 6.83
obstacles:
- id: b0
  shape: rect
  min: [51.58, 94.33]
  max: [54.53, 97.61]
- id: c1
  shape: circle
  position: [79.11, 93.58]
  radius: 5.23
dynamic_obstacles:
- id: d0
  position: [49.58, 84.5]
  radius: 2.09
  speed: 0.49
  heading: -1.5
- id: d1
  position: [70.86, 7.14]
  radius: 1.3
  speed: 0.44
  heading: -1.79
robots:
- id: pusher-0
  position: [84.78, 58.0]
  heading: -1.1
  speed: 0.89
  turn_rate: 0.58
  capabilities: [push]
  capacity: 2.23
  operating_cost: 0.82
  detection_range: 11.61
- id: lifter-1
  position: [13.36, 75.36]
  heading: 0.5
  speed: 0.75
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 4.9
  operating_cost: 2.34
  detection_range: 12.2
- id: gripper-2
  position: [28.06, 57.96]
  heading: 0.85
  speed: 1.15
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.97
  operating_cost: 1.16
  detection_range: 12.61
parts:
- id: wheel-1
  position: [57.12, 7.89]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [36.96, 25.79]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [32.67, 83.45]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [79.03, 5.05]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [76.01, 61.61]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [37.03, 62.92]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [12.27, 39.0]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [71.03, 61.53]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [46.29, 96.26]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [41.82, 22.12]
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
