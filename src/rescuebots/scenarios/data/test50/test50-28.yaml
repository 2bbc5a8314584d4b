name: test50-28
description: 'generated: graph random, 6 robots, 5 parts, 7 obstacles, 0 moving'
goal:
  position: [39.96, 46.83]
  radius: 7.25
obstacles:
- id: c0
  shape: circle
  position: [37.2, 63.33]
  radius: 2.04
- id: c1
  shape: circle
  position: [59.98, 31.86]
  radius: 3.08
- id: b2
  shape: rect
  min: [7.02, 61.27]
  max: [16.75, 70.94]
- id: c3
  shape: circle
  position: [28.04, 83.68]
  radius: 4.98
- id: c4
  shape: circle
  position: [50.77, 93.79]
  radius: 5.36
- id: b5
  shape: rect
  min: [85.52, 88.11]
  max: [99.1, 90.84]
- id: b6
  shape: rect
  min: [6.26, 83.8]
  max: [10.2, 91.62]
robots:
- id: pusher-0
  position: [59.55, 65.16]
  heading: -1.47
  speed: 0.86
  turn_rate: 0.43
  capabilities: [push]
  capacity: 2.51
  operating_cost: 0.89
  detection_range: 7.91
- id: lifter-1
  position: [40.73, 29.95]
  heading: -0.57
  speed: 0.71
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 5.62
  operating_cost: 1.99
  detection_range: 12.11
- id: gripper-2
  position: [16.15, 87.34]
  heading: 1.32
  speed: 1.51
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.05
  operating_cost: 0.91
  detection_range: 6.51
- id: allround-3
  position: [45.26, 65.64]
  heading: -2.31
  speed: 1.08
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.87
  operating_cost: 3.24
  detection_range: 8.19
- id: gripper-4
  position: [48.57, 45.74]
  heading: 2.06
  speed: 1.34
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.11
  operating_cost: 0.82
  detection_range: 7.69
- id: lifter-5
  position: [8.42, 13.3]
  heading: -1.33
  speed: 0.94
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 5.11
  operating_cost: 2.37
  detection_range: 10.64
parts:
- id: p0
  position: [66.29, 72.98]
  radius: 1.61
  weight: 3.06
  effort: 1.05
  capability: grip
- id: p1
  position: [21.97, 17.89]
  radius: 0.66
  weight: 1.84
  effort: 2.0
  capability: grip
- id: p2
  position: [96.89, 85.39]
  radius: 0.67
  weight: 1.19
  effort: 3.1
  capability: grip
- id: p3
  position: [31.42, 12.27]
  radius: 1.33
  weight: 0.5
  effort: 1.94
  capability: grip
- id: p4
  position: [90.77, 62.85]
  radius: 1.19
  weight: 0.6
  effort: 1.56
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p0, p4]
