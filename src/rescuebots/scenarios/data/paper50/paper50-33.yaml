name: paper50-33
description: 'generated: graph star, 6 robots, 9 parts, 9 obstacles, 2 moving'
goal:
  position: [34.45, 67.61]
  radius: 7.73
obstacles:
- id: c0
  shape: circle
  position: [6.31, 90.94]
  radius: 3.05
- id: c1
  shape: circle
  position: [82.22, 58.82]
  radius: 4.63
- id: b3
  shape: rect
  min: [42.25, 45.83]
  max: [46.68, 57.32]
- id: c4
  shape: circle
  position: [4.47, 68.19]
  radius: 2.55
- id: b5
  shape: rect
  min: [3.89, 65.55]
  max: [9.45, 68.47]
- id: c6
  shape: circle
  position: [79.59, 35.37]
  radius: 5.61
- id: b7
  shape: rect
  min: [47.7, 24.11]
  max: [60.92, 36.31]
- id: c8
  shape: circle
  position: [6.58, 89.28]
  radius: 2.38
- id: b9
  shape: rect
  min: [65.18, 64.94]
  max: [71.24, 68.73]
dynamic_obstacles:
- id: d0
  position: [40.87, 61.9]
  radius: 1.99
  speed: 0.24
  heading: -2.47
- id: d1
  position: [27.95, 93.6]
  radius: 2.36
  speed: 0.73
  heading: 2.39
robots:
- id: lifter-0
  position: [57.82, 56.45]
  heading: 2.51
  speed: 0.69
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 3.05
  operating_cost: 2.02
  detection_range: 13.44
- id: allround-1
  position: [70.04, 95.47]
  heading: -0.8
  speed: 0.98
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 2.67
  detection_range: 13.98
- id: gripper-2
  position: [90.08, 97.06]
  heading: 2.14
  speed: 1.33
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.84
  operating_cost: 0.93
  detection_range: 12.97
- id: pusher-3
  position: [74.02, 11.61]
  heading: 2.8
  speed: 0.81
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.0
  operating_cost: 1.16
  detection_range: 11.59
- id: lifter-4
  position: [94.22, 42.79]
  heading: 2.9
  speed: 0.81
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 4.14
  operating_cost: 1.98
  detection_range: 13.93
- id: gripper-5
  position: [29.48, 6.96]
  heading: 0.19
  speed: 1.57
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 1.11
  detection_range: 8.3
parts:
- id: p0
  position: [56.01, 93.92]
  radius: 1.38
  weight: 3.16
  effort: 1.92
  capability: grip
- id: p1
  position: [6.35, 11.49]
  radius: 1.42
  weight: 0.63
  effort: 1.55
  capability: push
- id: p2
  position: [60.34, 89.95]
  radius: 1.39
  weight: 2.52
  effort: 1.05
  capability: grip
- id: p3
  position: [21.53, 95.36]
  radius: 1.48
  weight: 3.67
  effort: 1.54
  capability: grip
- id: p4
  position: [86.71, 6.03]
  radius: 1.75
  weight: 2.5
  effort: 1.29
  capability: grip
- id: p5
  position: [59.89, 64.86]
  radius: 1.07
  weight: 1.07
  effort: 0.57
  capability: grip
- id: p6
  position: [8.69, 4.63]
  radius: 0.93
  weight: 2.69
  effort: 1.16
  capability: grip
- id: p7
  position: [48.64, 73.51]
  radius: 1.07
  weight: 2.84
  effort: 1.86
  capability: grip
- id: p8
  position: [58.93, 70.91]
  radius: 1.2
  weight: 6.77
  effort: 1.3
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
