name: test50d-18
description: 'generated: graph cart, 3 robots, 10 parts, 7 obstacles, 2 moving'
goal:
  position: [55.62, 61.4]
  radius: 7.14
obstacles:
- id: b0
  shape: rect
  min: [74.13, 23.7]
  max: [87.4, 32.74]
- id: c1
  shape: circle
  position: [11.88, 82.72]
  radius: 5.46
- id: b2
  shape: rect
  min: [77.24, 45.92]
  max: [90.14, 49.94]
- id: b3
  shape: rect
  min: [82.76, 12.74]
  max: [93.94, 24.87]
- id: b4
  shape: rect
  min: [48.65, 27.33]
  max: [57.83, 38.1]
- id: c5
  shape: circle
  position: [30.01, 31.8]
  radius: 3.42
- id: c6
  shape: circle
  position: [82.39, 59.42]
  radius: 3.53
dynamic_obstacles:
- id: d0
  position: [11.15, 52.78]
  radius: 1.98
  speed: 0.68
  heading: -2.06
- id: d1
  position: [97.05, 39.84]
  radius: 1.32
  speed: 0.78
  heading: -0.01
  motion: random_walk
robots:
- id: lifter-0
  position: [67.75, 96.48]
  heading: -2.71
  speed: 0.96
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 4.42
  operating_cost: 2.11
  detection_range: 8.23
- id: gripper-1
  position: [33.68, 43.56]
  heading: -2.5
  speed: 1.23
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.82
  operating_cost: 0.89
  detection_range: 8.41
- id: pusher-2
  position: [6.99, 54.39]
  heading: 1.44
  speed: 1.06
  turn_rate: 0.39
  capabilities: [push]
  capacity: 3.21
  operating_cost: 0.84
  detection_range: 9.82
parts:
- id: wheel-1
  position: [78.86, 11.64]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [57.75, 95.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [72.15, 89.03]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [37.46, 83.41]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [74.38, 71.29]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [21.19, 92.63]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [37.53, 93.71]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [36.39, 70.98]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [43.37, 40.48]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [18.58, 26.51]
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
