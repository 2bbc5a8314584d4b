name: paper50-24
description: 'generated: graph cart, 6 robots, 10 parts, 2 obstacles, 3 moving'
goal:
  position: [58.03, 31.67]
  radius: 5.28
obstacles:
- id: b0
  shape: rect
  min: [29.93, 17.72]
  max: [37.73, 20.92]
- id: b1
  shape: rect
  min: [39.62, 87.58]
  max: [45.25, 92.01]
dynamic_obstacles:
- id: d0
  position: [26.88, 87.65]
  radius: 2.17
  speed: 0.43
  heading: 2.79
  motion: random_walk
- id: d1
  position: [41.35, 4.3]
  radius: 1.22
  speed: 0.68
  heading: 0.37
- id: d2
  position: [7.22, 38.55]
  radius: 1.49
  speed: 0.21
  heading: 2.05
robots:
- id: pusher-0
  position: [73.13, 38.22]
  heading: 0.45
  speed: 1.21
  turn_rate: 0.48
  capabilities: [push]
  capacity: 3.54
  operating_cost: 1.05
  detection_range: 10.23
- id: allround-1
  position: [89.71, 56.48]
  heading: -3.01
  speed: 1.18
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 2.54
  operating_cost: 3.43
  detection_range: 13.26
- id: gripper-2
  position: [61.09, 36.62]
  heading: -2.42
  speed: 1.45
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.93
  detection_range: 12.88
- id: pusher-3
  position: [80.31, 14.92]
  heading: 0.21
  speed: 0.95
  turn_rate: 0.65
  capabilities: [push]
  capacity: 2.8
  operating_cost: 0.89
  detection_range: 12.18
- id: lifter-4
  position: [20.91, 78.64]
  heading: 2.84
  speed: 0.82
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 4.79
  operating_cost: 1.9
  detection_range: 6.87
- id: pusher-5
  position: [95.94, 36.21]
  heading: 0.04
  speed: 0.96
  turn_rate: 0.55
  capabilities: [push]
  capacity: 2.03
  operating_cost: 0.93
  detection_range: 12.95
parts:
- id: wheel-1
  position: [9.47, 29.14]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [22.83, 57.08]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [11.08, 41.5]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [63.65, 20.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [53.03, 70.86]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [23.82, 13.23]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [30.92, 94.33]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [42.97, 44.4]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [96.44, 73.65]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [11.34, 13.15]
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
