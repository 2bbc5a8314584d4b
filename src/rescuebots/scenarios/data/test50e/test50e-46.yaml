name: test50e-46
description: 'generated: graph random, 7 robots, 9 parts, 5 obstacles, 0 moving'
goal:
  position: [65.11, 33.67]
  radius: 6.62
obstacles:
- id: c0
  shape: circle
  position: [42.81, 11.26]
  radius: 2.62
- id: c1
  shape: circle
  position: [44.7, 17.74]
  radius: 5.89
- id: b2
  shape: rect
  min: [32.81, 45.79]
  max: [40.59, 50.8]
- id: c3
  shape: circle
  position: [71.38, 96.39]
  radius: 2.76
- id: b4
  shape: rect
  min: [66.23, 79.58]
  max: [76.18, 89.31]
robots:
- id: pusher-0
  position: [44.72, 4.7]
  heading: 2.6
  speed: 1.08
  turn_rate: 0.59
  capabilities: [push]
  capacity: 2.84
  operating_cost: 1.1
  detection_range: 12.93
- id: gripper-1
  position: [9.18, 82.01]
  heading: 2.61
  speed: 1.46
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 0.98
  detection_range: 8.53
- id: allround-2
  position: [48.89, 90.67]
  heading: -1.52
  speed: 0.98
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.04
  operating_cost: 3.54
  detection_range: 13.3
- id: lifter-3
  position: [30.64, 42.38]
  heading: 0.05
  speed: 0.99
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 5.16
  operating_cost: 1.72
  detection_range: 11.49
- id: lifter-4
  position: [57.0, 83.21]
  heading: -0.54
  speed: 0.93
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 3.14
  operating_cost: 2.01
  detection_range: 10.56
- id: pusher-5
  position: [15.44, 24.73]
  heading: 0.65
  speed: 1.13
  turn_rate: 0.47
  capabilities: [push]
  capacity: 2.12
  operating_cost: 0.98
  detection_range: 13.4
- id: gripper-6
  position: [44.32, 69.04]
  heading: -1.38
  speed: 1.43
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 0.96
  detection_range: 10.81
parts:
- id: p0
  position: [49.15, 45.73]
  radius: 0.72
  weight: 0.92
  effort: 2.0
  capability: grip
- id: p1
  position: [57.25, 62.16]
  radius: 1.22
  weight: 1.47
  effort: 0.83
  capability: grip
- id: p2
  position: [63.14, 61.33]
  radius: 1.46
  weight: 4.47
  effort: 1.58
  capability: lift
- id: p3
  position: [35.67, 6.38]
  radius: 1.45
  weight: 1.22
  effort: 1.81
  capability: lift
- id: p4
  position: [39.67, 66.64]
  radius: 0.71
  weight: 1.86
  effort: 5.52
  capability: push
- id: p5
  position: [86.53, 15.39]
  radius: 1.91
  weight: 1.3
  effort: 0.55
  capability: grip
- id: p6
  position: [17.43, 79.24]
  radius: 0.69
  weight: 1.24
  effort: 1.26
  capability: lift
- id: p7
  position: [23.88, 36.89]
  radius: 1.02
  weight: 1.33
  effort: 0.68
  capability: grip
- id: p8
  position: [34.47, 29.22]
  radius: 1.44
  weight: 4.33
  effort: 2.59
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
- [p3, p5]
- [p4, p6]
- [p5, p7]
- [p1, p8]
- [p7, p8]
- [p0, p4]
