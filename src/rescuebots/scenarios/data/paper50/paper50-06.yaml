name: paper50-06
description: 'generated: graph cart, 3 robots, 10 parts, 1 obstacles, 3 moving'
goal:
  position: [46.15, 41.95]
  radius: 5.18
obstacles:
- id: c0
  shape: circle
  position: [34.28, 57.01]
  radius: 5.19
dynamic_obstacles:
- id: d0
  position: [5.41, 66.73]
  radius: 1.86
  speed: 0.35
  heading: 0.26
- id: d1
  position: [18.67, 69.48]
  radius: 1.15
  speed: 0.45
  heading: -2.21
  motion: random_walk
- id: d2
  position: [46.63, 40.77]
  radius: 2.05
  speed: 0.33
  heading: -2.52
  motion: random_walk
robots:
- id: pusher-0
  position: [3.51, 34.61]
  heading: 1.13
  speed: 1.05
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.61
  operating_cost: 1.14
  detection_range: 8.65
- id: lifter-1
  position: [6.19, 48.2]
  heading: 2.36
  speed: 0.81
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 3.26
  operating_cost: 1.98
  detection_range: 7.78
- id: gripper-2
  position: [56.32, 73.32]
  heading: -0.51
  speed: 1.17
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.85
  operating_cost: 0.98
  detection_range: 10.59
parts:
- id: wheel-1
  position: [74.96, 24.25]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [75.98, 87.41]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [3.13, 50.34]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [75.34, 64.96]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [22.22, 28.95]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [27.74, 10.62]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [72.26, 37.09]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [35.09, 96.6]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [81.54, 21.29]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [89.73, 51.95]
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
