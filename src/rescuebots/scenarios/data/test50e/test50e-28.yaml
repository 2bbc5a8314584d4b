name: test50e-28
description: 'generated: graph random, 4 robots, 10 parts, 2 obstacles, 0 moving'
goal:
  position: [41.28, 39.66]
  radius: 7.45
obstacles:
- id: c0
  shape: circle
  position: [30.68, 62.65]
  radius: 4.47
- id: b1
  shape: rect
  min: [4.42, 17.41]
  max: [16.83, 29.64]
robots:
- id: gripper-0
  position: [46.71, 31.63]
  heading: 2.87
  speed: 1.32
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.25
  operating_cost: 1.0
  detection_range: 11.0
- id: allround-1
  position: [60.66, 82.26]
  heading: -1.0
  speed: 0.83
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.98
  operating_cost: 3.4
  detection_range: 7.84
- id: pusher-2
  position: [75.91, 37.37]
  heading: 2.25
  speed: 1.07
  turn_rate: 0.57
  capabilities: [push]
  capacity: 2.7
  operating_cost: 0.96
  detection_range: 9.24
- id: lifter-3
  position: [23.53, 79.33]
  heading: 1.28
  speed: 0.89
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 3.33
  operating_cost: 1.87
  detection_range: 7.63
parts:
- id: p0
  position: [40.77, 89.53]
  radius: 0.81
  weight: 0.66
  effort: 1.33
  capability: grip
- id: p1
  position: [65.96, 56.82]
  radius: 1.62
  weight: 1.65
  effort: 6.14
  capability: push
- id: p2
  position: [10.41, 12.84]
  radius: 1.71
  weight: 5.21
  effort: 0.91
  capability: push
- id: p3
  position: [53.81, 53.21]
  radius: 0.84
  weight: 1.35
  effort: 0.82
  capability: lift
- id: p4
  position: [25.94, 24.84]
  radius: 1.96
  weight: 4.33
  effort: 1.86
  capability: lift
- id: p5
  position: [30.73, 53.59]
  radius: 0.53
  weight: 4.13
  effort: 1.37
  capability: grip
- id: p6
  position: [4.71, 6.66]
  radius: 1.61
  weight: 1.2
  effort: 1.19
  capability: lift
- id: p7
  position: [61.73, 56.39]
  radius: 1.22
  weight: 3.04
  effort: 0.89
  capability: lift
- id: p8
  position: [57.62, 79.38]
  radius: 0.9
  weight: 3.76
  effort: 1.94
  capability: grip
- id: p9
  position: [97.22, 17.71]
  radius: 1.61
  weight: 2.87
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p3, p4]
- [p3, p5]
- [p5, p6]
- [p1, p7]
- [p1, p8]
- [p8, p9]
- [p7, p4]
- [p8, p2]
- [p6, p3]
- [p0, p6]
- [p2, p1]
