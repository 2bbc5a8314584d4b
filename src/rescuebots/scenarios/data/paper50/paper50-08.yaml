name: paper50-08
description: 'generated: graph tree, 6 robots, 10 parts, 8 obstacles, 3 moving'
goal:
  position: [41.01, 56.95]
  radius: 6.39
obstacles:
- id: b0
  shape: rect
  min: [17.45, 15.28]
  max: [24.19, 20.54]
- id: b2
  shape: rect
  min: [72.3, 78.19]
  max: [84.05, 86.35]
- id: b3
  shape: rect
  min: [32.35, 7.55]
  max: [35.02, 17.49]
- id: c4
  shape: circle
  position: [16.14, 29.2]
  radius: 4.33
- id: c5
  shape: circle
  position: [81.83, 84.59]
  radius: 4.35
- id: b6
  shape: rect
  min: [44.64, 81.35]
  max: [47.38, 91.38]
- id: c7
  shape: circle
  position: [79.64, 62.93]
  radius: 4.09
- id: b9
  shape: rect
  min: [6.03, 59.71]
  max: [17.88, 73.0]
dynamic_obstacles:
- id: d0
  position: [56.42, 45.56]
  radius: 2.26
  speed: 0.23
  heading: -0.94
  motion: random_walk
- id: d1
  position: [46.56, 48.54]
  radius: 2.15
  speed: 0.47
  heading: -2.05
- id: d2
  position: [91.02, 90.2]
  radius: 2.37
  speed: 0.38
  heading: -1.75
  motion: random_walk
robots:
- id: pusher-0
  position: [24.85, 82.62]
  heading: 3.01
  speed: 0.92
  turn_rate: 0.8
  capabilities: [push]
  capacity: 2.23
  operating_cost: 0.92
  detection_range: 8.3
- id: lifter-1
  position: [62.66, 51.97]
  heading: 1.82
  speed: 0.84
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.95
  operating_cost: 2.01
  detection_range: 7.88
- id: allround-2
  position: [9.55, 92.22]
  heading: 2.66
  speed: 0.88
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 2.22
  operating_cost: 3.32
  detection_range: 12.38
- id: gripper-3
  position: [95.06, 35.25]
  heading: -3.14
  speed: 1.03
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.54
  operating_cost: 1.02
  detection_range: 11.26
- id: lifter-4
  position: [12.97, 40.64]
  heading: -2.97
  speed: 0.63
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 4.5
  operating_cost: 2.22
  detection_range: 11.66
- id: pusher-5
  position: [53.52, 58.36]
  heading: -1.38
  speed: 0.94
  turn_rate: 0.53
  capabilities: [push]
  capacity: 2.59
  operating_cost: 0.87
  detection_range: 7.87
parts:
- id: p0
  position: [75.91, 95.35]
  radius: 1.31
  weight: 1.11
  effort: 0.99
  capability: grip
- id: p1
  position: [86.02, 75.31]
  radius: 0.9
  weight: 1.64
  effort: 0.75
  capability: grip
- id: p2
  position: [79.24, 15.28]
  radius: 1.4
  weight: 0.97
  effort: 6.22
  capability: grip
- id: p3
  position: [42.49, 26.2]
  radius: 1.55
  weight: 7.88
  effort: 1.84
  capability: lift
- id: p4
  position: [22.97, 73.83]
  radius: 1.51
  weight: 2.02
  effort: 0.68
  capability: grip
- id: p5
  position: [56.09, 87.73]
  radius: 1.85
  weight: 2.89
  effort: 1.81
  capability: push
- id: p6
  position: [32.75, 67.63]
  radius: 1.91
  weight: 1.76
  effort: 0.62
  capability: push
- id: p7
  position: [91.22, 55.3]
  radius: 1.03
  weight: 2.32
  effort: 0.51
  capability: lift
- id: p8
  position: [54.15, 55.08]
  radius: 1.56
  weight: 1.89
  effort: 1.06
  capability: grip
- id: p9
  position: [54.53, 3.49]
  radius: 1.52
  weight: 2.15
  effort: 1.32
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p0, p4]
- [p1, p5]
- [p0, p6]
- [p0, p7]
- [p4, p8]
- [p2, p9]
