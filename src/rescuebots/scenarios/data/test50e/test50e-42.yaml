name: test50e-42
description: 'generated: graph cart, 4 robots, 10 parts, 4 obstacles, 1 moving'
goal:
  position: [44.36, 33.57]
  radius: 7.4
obstacles:
- id: c0
  shape: circle
  position: [53.15, 96.28]
  radius: 3.52
- id: b1
  shape: rect
  min: [92.04, 29.48]
  max: [95.46, 39.09]
- id: b2
  shape: rect
  min: [70.68, 66.63]
  max: [76.56, 80.03]
- id: c3
  shape: circle
  position: [93.17, 18.45]
  radius: 5.67
dynamic_obstacles:
- id: d0
  position: [86.75, 81.87]
  radius: 2.46
  speed: 0.49
  heading: -0.15
robots:
- id: allround-0
  position: [40.95, 42.3]
  heading: -0.67
  speed: 0.83
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 2.54
  operating_cost: 3.51
  detection_range: 10.43
- id: pusher-1
  position: [72.97, 11.83]
  heading: 2.3
  speed: 1.1
  capabilities: [push]
  capacity: 2.43
  operating_cost: 0.98
  detection_range: 8.29
- id: lifter-2
  position: [52.43, 51.48]
  heading: -2.18
  speed: 0.77
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 5.5
  operating_cost: 2.19
  detection_range: 12.51
- id: gripper-3
  position: [19.38, 68.12]
  heading: 1.49
  speed: 1.11
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 0.8
  detection_range: 9.71
parts:
- id: wheel-1
  position: [70.57, 88.34]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [13.44, 82.14]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [69.95, 25.49]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [86.19, 30.28]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [21.31, 82.44]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [80.92, 11.15]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [18.0, 42.86]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [76.81, 89.06]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [47.22, 90.16]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [87.19, 70.55]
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
