name: test50e-36
description: 'generated: graph cart, 5 robots, 10 parts, 2 obstacles, 1 moving'
goal:
  position: [45.11, 67.8]
  radius: 6.44
obstacles:
- id: c0
  shape: circle
  position: [96.15, 44.64]
  radius: 2.21
- id: b1
  shape: rect
  min: [12.05, 80.49]
  max: [22.91, 90.24]
dynamic_obstacles:
- id: d0
  position: [61.64, 20.36]
  radius: 2.16
  speed: 0.55
  heading: -0.03
robots:
- id: allround-0
  position: [85.13, 59.34]
  heading: 2.8
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 3.15
  operating_cost: 2.69
  detection_range: 7.57
- id: pusher-1
  position: [39.78, 96.21]
  heading: -1.29
  speed: 1.25
  turn_rate: 0.68
  capabilities: [push]
  capacity: 2.44
  operating_cost: 0.88
  detection_range: 10.41
- id: allround-2
  position: [65.35, 70.38]
  heading: 2.47
  speed: 0.98
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 3.34
  operating_cost: 3.48
  detection_range: 6.89
- id: gripper-3
  position: [81.26, 52.54]
  heading: 1.08
  speed: 1.5
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 0.96
  detection_range: 7.54
- id: lifter-4
  position: [76.32, 4.88]
  heading: 1.22
  speed: 0.8
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 4.46
  operating_cost: 2.11
  detection_range: 12.86
parts:
- id: wheel-1
  position: [90.16, 63.45]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [46.45, 29.55]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [9.67, 66.11]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [18.35, 23.2]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [28.66, 70.07]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [74.76, 62.02]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [55.66, 47.23]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [91.87, 35.78]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [54.47, 21.31]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [90.05, 30.06]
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
