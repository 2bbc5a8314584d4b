name: test50b-00
description: 'generated: graph cart, 3 robots, 10 parts, 1 obstacles, 2 moving'
goal:
  position: [50.04, 51.35]
  radius: 6.42
obstacles:
- id: c0
  shape: circle
  position: [67.22, 13.62]
  radius: 3.38
dynamic_obstacles:
- id: d0
  position: [51.33, 74.81]
  radius: 2.2
  speed: 0.3
  heading: 0.44
- id: d1
  position: [20.68, 72.45]
  radius: 1.98
  speed: 0.27
  heading: -0.48
  motion: random_walk
robots:
- id: gripper-0
  position: [66.8, 81.73]
  heading: -1.0
  speed: 1.48
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 1.02
  detection_range: 9.45
- id: lifter-1
  position: [22.15, 80.34]
  heading: 1.14
  speed: 0.77
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 5.16
  operating_cost: 2.12
  detection_range: 10.71
- id: pusher-2
  position: [43.52, 36.47]
  heading: 0.83
  speed: 0.88
  turn_rate: 0.53
  capabilities: [push]
  capacity: 2.24
  operating_cost: 0.8
  detection_range: 11.8
parts:
- id: wheel-1
  position: [34.97, 89.54]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [29.88, 24.27]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [85.46, 15.42]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [94.4, 79.34]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [45.4, 92.49]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [58.95, 76.94]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [63.42, 21.49]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [89.18, 69.48]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [23.73, 47.76]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [95.74, 14.6]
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
