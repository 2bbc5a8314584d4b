name: small-16
description: 'generated: graph chain, 4 robots, 4 parts, 2 obstacles, 0 moving'
goal:
  position: [54.91, 62.01]
  radius: 5.06
obstacles:
- id: c0
  shape: circle
  position: [78.19, 69.66]
  radius: 2.55
- id: b1
  shape: rect
  min: [24.52, 10.76]
  max: [28.07, 18.64]
robots:
- id: allround-0
  position: [76.3, 24.68]
  heading: -1.69
  speed: 1.16
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.23
  operating_cost: 2.92
  detection_range: 11.65
- id: lifter-1
  position: [52.59, 11.26]
  heading: 2.88
  speed: 0.89
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 4.7
  operating_cost: 1.99
  detection_range: 7.43
- id: pusher-2
  position: [33.63, 30.27]
  heading: -1.04
  speed: 0.85
  turn_rate: 0.76
  capabilities: [push]
  capacity: 3.7
  operating_cost: 1.19
  detection_range: 9.28
- id: gripper-3
  position: [5.92, 85.93]
  heading: -2.71
  speed: 1.01
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 0.89
  detection_range: 6.25
parts:
- id: p0
  position: [87.12, 71.85]
  radius: 1.49
  weight: 0.89
  effort: 1.21
  capability: grip
- id: p1
  position: [85.99, 49.42]
  radius: 1.66
  weight: 3.38
  effort: 4.22
  capability: push
- id: p2
  position: [57.2, 34.34]
  radius: 1.63
  weight: 2.85
  effort: 0.61
  capability: grip
- id: p3
  position: [74.74, 33.08]
  radius: 0.56
  weight: 2.6
  effort: 1.11
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
