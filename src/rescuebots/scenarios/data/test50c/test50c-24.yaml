name: test50c-24
description: 'generated: graph cart, 3 robots, 10 parts, 1 obstacles, 2 moving'
goal:
  position: [44.8, 63.47]
  radius: 5.3
obstacles:
- id: b0
  shape: rect
  min: [44.02, 23.25]
  max: [46.81, 35.84]
dynamic_obstacles:
- id: d0
  position: [68.99, 59.84]
  radius: 2.33
  speed: 0.65
  heading: -0.2
  motion: random_walk
- id: d1
  position: [85.54, 62.11]
  radius: 2.46
  speed: 0.73
  heading: -1.66
  motion: random_walk
robots:
- id: gripper-0
  position: [71.47, 85.71]
  heading: 2.35
  speed: 1.37
  turn_rate: 0.3
  capabilities: [grip]
  capacity: 1.73
  operating_cost: 0.99
  detection_range: 9.24
- id: pusher-1
  position: [90.65, 83.21]
  heading: -0.2
  speed: 1.11
  turn_rate: 0.74
  capabilities: [push]
  capacity: 2.69
  operating_cost: 0.86
  detection_range: 10.11
- id: lifter-2
  position: [89.17, 61.38]
  heading: -0.44
  speed: 0.87
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 5.6
  operating_cost: 1.86
  detection_range: 11.55
parts:
- id: wheel-1
  position: [36.2, 83.76]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [33.34, 69.43]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [6.17, 51.09]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [75.89, 50.3]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [61.98, 62.08]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [85.98, 68.7]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [47.38, 14.12]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [66.32, 14.76]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [39.88, 43.89]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [74.32, 4.12]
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
