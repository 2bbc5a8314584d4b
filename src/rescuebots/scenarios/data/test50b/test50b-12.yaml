name: test50b-12
description: 'generated: graph cart, 7 robots, 10 parts, 1 obstacles, 1 moving'
goal:
  position: [59.73, 46.19]
  radius: 6.06
obstacles:
- id: b0
  shape: rect
  min: [10.34, 54.06]
  max: [13.02, 65.66]
dynamic_obstacles:
- id: d0
  position: [58.42, 18.18]
  radius: 1.6
  speed: 0.34
  heading: 0.6
robots:
- id: lifter-0
  position: [42.24, 55.58]
  heading: -2.58
  speed: 0.63
  turn_rate: 0.67
  capabilities: [lift, push]
  capacity: 3.08
  operating_cost: 1.77
  detection_range: 7.88
- id: allround-1
  position: [48.15, 87.27]
  heading: 3.11
  speed: 0.85
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 3.08
  operating_cost: 2.59
  detection_range: 7.36
- id: lifter-2
  position: [33.4, 85.14]
  heading: -0.07
  speed: 0.89
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 3.01
  operating_cost: 1.65
  detection_range: 9.64
- id: lifter-3
  position: [39.65, 68.68]
  heading: 2.89
  speed: 0.96
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 4.59
  operating_cost: 2.29
  detection_range: 7.35
- id: allround-4
  position: [58.15, 95.28]
  heading: 2.67
  speed: 1.19
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 2.54
  detection_range: 11.74
- id: pusher-5
  position: [7.63, 35.5]
  heading: 2.15
  speed: 0.99
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.59
  operating_cost: 0.82
  detection_range: 9.32
- id: gripper-6
  position: [25.85, 92.67]
  heading: -1.63
  speed: 1.11
  turn_rate: 0.3
  capabilities: [grip]
  capacity: 1.09
  operating_cost: 1.01
  detection_range: 9.49
parts:
- id: wheel-1
  position: [82.85, 28.61]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [61.8, 84.47]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [66.5, 87.1]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [88.79, 47.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [44.51, 81.54]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [90.28, 13.68]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [32.86, 61.34]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [17.73, 59.98]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [78.41, 25.67]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [63.71, 15.02]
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
