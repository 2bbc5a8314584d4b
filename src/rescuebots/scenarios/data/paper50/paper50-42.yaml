name: paper50-42
description: 'generated: graph cart, 8 robots, 10 parts, 1 obstacles, 3 moving'
goal:
  position: [37.36, 60.4]
  radius: 6.89
obstacles:
- id: c0
  shape: circle
  position: [49.51, 28.16]
  radius: 4.79
dynamic_obstacles:
- id: d0
  position: [19.51, 58.73]
  radius: 1.27
  speed: 0.41
  heading: -2.53
  motion: random_walk
- id: d1
  position: [74.8, 70.34]
  radius: 2.34
  speed: 0.46
  heading: 1.13
- id: d2
  position: [27.65, 76.53]
  radius: 2.04
  speed: 0.57
  heading: -1.42
robots:
- id: lifter-0
  position: [18.59, 39.74]
  heading: -1.2
  speed: 0.88
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 5.81
  operating_cost: 2.34
  detection_range: 8.94
- id: pusher-1
  position: [91.87, 70.07]
  heading: -2.99
  speed: 0.94
  turn_rate: 0.41
  capabilities: [push]
  capacity: 3.92
  operating_cost: 0.82
  detection_range: 13.41
- id: gripper-2
  position: [35.93, 25.05]
  heading: 1.71
  speed: 1.13
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.7
  operating_cost: 1.02
  detection_range: 9.68
- id: gripper-3
  position: [51.85, 52.63]
  heading: -2.83
  speed: 1.29
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 1.12
  detection_range: 12.52
- id: allround-4
  position: [27.93, 58.22]
  heading: -1.52
  speed: 0.91
  turn_rate: 0.6
  capabilities: [push, grip, lift]
  capacity: 2.2
  operating_cost: 2.62
  detection_range: 12.12
- id: gripper-5
  position: [63.41, 23.68]
  heading: -1.3
  speed: 1.01
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 0.88
  detection_range: 7.08
- id: gripper-6
  position: [63.13, 74.45]
  heading: 1.12
  speed: 1.23
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 1.13
  detection_range: 9.54
- id: allround-7
  position: [51.79, 39.91]
  heading: 2.65
  speed: 1.02
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.1
  operating_cost: 3.47
  detection_range: 12.86
parts:
- id: wheel-1
  position: [16.96, 26.02]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [81.63, 93.56]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [14.33, 46.05]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [35.96, 79.98]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [68.49, 26.05]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [83.77, 40.37]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [41.25, 6.0]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [62.93, 38.5]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [74.75, 75.61]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [56.23, 73.76]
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
