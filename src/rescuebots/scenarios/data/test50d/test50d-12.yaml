name: test50d-12
description: 'generated: graph cart, 6 robots, 10 parts, 2 obstacles, 2 moving'
goal:
  position: [57.59, 53.23]
  radius: 5.47
obstacles:
- id: c0
  shape: circle
  position: [21.38, 90.75]
  radius: 4.82
- id: b1
  shape: rect
  min: [23.21, 63.5]
  max: [32.2, 70.62]
dynamic_obstacles:
- id: d0
  position: [14.93, 34.86]
  radius: 1.73
  speed: 0.78
  heading: -0.93
- id: d1
  position: [33.0, 72.65]
  radius: 1.08
  speed: 0.55
  heading: 1.58
robots:
- id: allround-0
  position: [87.84, 33.63]
  speed: 1.08
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 2.46
  operating_cost: 2.98
  detection_range: 6.85
- id: lifter-1
  position: [33.66, 3.59]
  heading: -1.98
  speed: 0.89
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 3.2
  operating_cost: 1.94
  detection_range: 6.85
- id: gripper-2
  position: [92.0, 82.59]
  heading: 2.62
  speed: 1.11
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.61
  operating_cost: 1.0
  detection_range: 12.11
- id: allround-3
  position: [57.67, 43.61]
  heading: -1.37
  speed: 1.07
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 3.15
  operating_cost: 3.08
  detection_range: 10.93
- id: pusher-4
  position: [92.75, 94.7]
  heading: 1.48
  speed: 1.09
  turn_rate: 0.71
  capabilities: [push]
  capacity: 3.69
  operating_cost: 0.94
  detection_range: 11.31
- id: pusher-5
  position: [74.64, 27.1]
  heading: -2.73
  speed: 1.24
  turn_rate: 0.56
  capabilities: [push]
  capacity: 3.92
  operating_cost: 0.89
  detection_range: 13.2
parts:
- id: wheel-1
  position: [57.25, 25.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [74.28, 79.27]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [17.86, 48.5]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [34.17, 37.96]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [44.93, 36.95]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [69.88, 10.4]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [53.17, 21.61]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [75.35, 20.52]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [58.25, 83.19]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [25.88, 43.55]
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
