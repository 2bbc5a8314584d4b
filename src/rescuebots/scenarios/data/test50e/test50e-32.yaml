name: test50e-32
description: 'generated: graph tree, 7 robots, 3 parts, 1 obstacles, 1 moving'
goal:
  position: [54.56, 44.81]
  radius: 5.78
obstacles:
- id: b0
  shape: rect
  min: [90.64, 41.9]
  max: [96.08, 46.73]
dynamic_obstacles:
- id: d0
  position: [23.1, 63.15]
  radius: 1.76
  speed: 0.48
  heading: 0.45
robots:
- id: lifter-0
  position: [86.09, 17.24]
  heading: -0.6
  speed: 0.88
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 5.62
  operating_cost: 1.63
  detection_range: 7.04
- id: pusher-1
  position: [74.95, 33.64]
  heading: 1.12
  speed: 1.06
  turn_rate: 0.77
  capabilities: [push]
  capacity: 2.38
  operating_cost: 0.87
  detection_range: 6.02
- id: lifter-2
  position: [54.88, 88.41]
  heading: -0.03
  speed: 0.77
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 4.99
  operating_cost: 2.24
  detection_range: 8.36
- id: gripper-3
  position: [71.41, 30.26]
  heading: 0.89
  speed: 1.07
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 0.91
  detection_range: 6.19
- id: pusher-4
  position: [94.0, 87.29]
  heading: 2.05
  speed: 1.11
  turn_rate: 0.78
  capabilities: [push]
  capacity: 2.5
  operating_cost: 1.04
  detection_range: 11.87
- id: allround-5
  position: [55.16, 21.16]
  heading: 2.44
  speed: 0.98
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.35
  operating_cost: 2.86
  detection_range: 10.84
- id: pusher-6
  position: [33.89, 30.85]
  heading: -2.45
  speed: 0.84
  turn_rate: 0.45
  capabilities: [push]
  capacity: 2.07
  operating_cost: 1.0
  detection_range: 8.62
parts:
- id: p0
  position: [8.83, 3.39]
  radius: 1.55
  weight: 1.85
  effort: 0.86
  capability: push
- id: p1
  position: [38.1, 52.85]
  radius: 1.51
  weight: 1.83
  effort: 0.97
  capability: grip
- id: p2
  position: [60.89, 96.98]
  radius: 0.68
  weight: 1.38
  effort: 1.21
  capability: push
edges:
- [p0, p1]
- [p0, p2]
