name: test50b-30
description: 'generated: graph cart, 6 robots, 10 parts, 11 obstacles, 1 moving'
goal:
  position: [37.75, 31.54]
  radius: 7.13
obstacles:
- id: c0
  shape: circle
  position: [40.59, 53.95]
  radius: 2.73
- id: c1
  shape: circle
  position: [64.34, 28.51]
  radius: 3.35
- id: b2
  shape: rect
  min: [73.61, 47.21]
  max: [84.96, 58.5]
- id: c3
  shape: circle
  position: [3.71, 68.21]
  radius: 2.64
- id: c4
  shape: circle
  position: [33.62, 5.66]
  radius: 2.07
- id: b5
  shape: rect
  min: [43.56, 73.32]
  max: [47.84, 84.87]
- id: b6
  shape: rect
  min: [60.65, 59.22]
  max: [71.18, 72.25]
- id: b7
  shape: rect
  min: [74.0, 89.93]
  max: [87.2, 93.82]
- id: b8
  shape: rect
  min: [76.37, 36.15]
  max: [88.63, 44.6]
- id: b9
  shape: rect
  min: [12.6, 63.78]
  max: [23.44, 77.01]
- id: b10
  shape: rect
  min: [54.66, 19.37]
  max: [67.47, 28.28]
dynamic_obstacles:
- id: d0
  position: [90.1, 51.12]
  radius: 1.12
  speed: 0.42
  heading: 2.76
  motion: random_walk
robots:
- id: allround-0
  position: [36.57, 89.17]
  heading: -1.72
  speed: 1.04
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.73
  operating_cost: 3.22
  detection_range: 12.17
- id: lifter-1
  position: [92.64, 65.57]
  heading: 2.38
  speed: 0.9
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 3.13
  operating_cost: 1.69
  detection_range: 7.1
- id: pusher-2
  position: [33.72, 29.23]
  heading: -0.49
  speed: 0.89
  turn_rate: 0.74
  capabilities: [push]
  capacity: 3.14
  operating_cost: 0.86
  detection_range: 9.41
- id: allround-3
  position: [50.31, 69.69]
  heading: 2.34
  speed: 1.13
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.3
  operating_cost: 3.15
  detection_range: 10.62
- id: lifter-4
  position: [83.78, 79.02]
  heading: 1.08
  speed: 0.85
  capabilities: [lift, push]
  capacity: 3.79
  operating_cost: 2.31
  detection_range: 11.56
- id: gripper-5
  position: [26.35, 3.49]
  heading: -1.61
  speed: 1.45
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 0.92
  detection_range: 7.15
parts:
- id: wheel-1
  position: [93.23, 23.06]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [79.85, 15.25]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [24.56, 45.51]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [60.14, 55.81]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [61.54, 2.85]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [42.32, 14.52]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [80.17, 66.05]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [5.4, 28.56]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [39.83, 66.92]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [27.61, 87.37]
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
