name: test50b-40
description: 'generated: graph random, 8 robots, 10 parts, 10 obstacles, 0 moving'
goal:
  position: [48.33, 61.89]
  radius: 5.41
obstacles:
- id: c0
  shape: circle
  position: [65.88, 83.18]
  radius: 2.76
- id: c1
  shape: circle
  position: [65.89, 12.48]
  radius: 4.52
- id: b2
  shape: rect
  min: [51.39, 24.42]
  max: [53.4, 33.56]
- id: c3
  shape: circle
  position: [17.91, 46.25]
  radius: 3.68
- id: b4
  shape: rect
  min: [87.23, 7.96]
  max: [93.75, 12.32]
- id: b5
  shape: rect
  min: [64.83, 20.31]
  max: [72.3, 31.61]
- id: c6
  shape: circle
  position: [84.36, 13.07]
  radius: 4.81
- id: b7
  shape: rect
  min: [76.94, 60.43]
  max: [79.37, 69.08]
- id: c8
  shape: circle
  position: [29.81, 67.8]
  radius: 2.36
- id: b9
  shape: rect
  min: [14.68, 78.63]
  max: [17.16, 91.69]
robots:
- id: gripper-0
  position: [28.21, 3.89]
  heading: -1.81
  speed: 1.03
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.59
  operating_cost: 0.89
  detection_range: 6.02
- id: pusher-1
  position: [45.98, 41.32]
  heading: 0.46
  speed: 0.82
  capabilities: [push]
  capacity: 3.48
  operating_cost: 1.12
  detection_range: 8.37
- id: allround-2
  position: [25.97, 78.07]
  heading: -2.3
  speed: 1.04
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.02
  operating_cost: 3.35
  detection_range: 6.01
- id: lifter-3
  position: [3.6, 80.41]
  heading: -0.57
  speed: 0.82
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.9
  operating_cost: 1.64
  detection_range: 8.15
- id: allround-4
  position: [60.61, 47.94]
  heading: -2.12
  speed: 0.96
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 2.57
  operating_cost: 2.48
  detection_range: 12.21
- id: lifter-5
  position: [40.45, 2.3]
  heading: -0.91
  speed: 0.75
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 5.82
  operating_cost: 1.72
  detection_range: 6.94
- id: pusher-6
  position: [47.17, 46.1]
  heading: 1.58
  speed: 0.82
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.38
  operating_cost: 0.91
  detection_range: 9.42
- id: gripper-7
  position: [96.7, 79.21]
  heading: -1.71
  speed: 1.25
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 1.03
  detection_range: 11.44
parts:
- id: p0
  position: [2.74, 41.18]
  radius: 0.58
  weight: 2.71
  effort: 0.9
  capability: lift
- id: p1
  position: [22.0, 95.67]
  radius: 1.05
  weight: 3.02
  effort: 1.63
  capability: grip
- id: p2
  position: [70.34, 46.9]
  radius: 1.01
  weight: 3.22
  effort: 1.26
  capability: grip
- id: p3
  position: [28.95, 55.92]
  radius: 1.28
  weight: 2.23
  effort: 1.51
  capability: grip
- id: p4
  position: [85.29, 41.86]
  radius: 0.52
  weight: 10.26
  effort: 1.96
  capability: lift
- id: p5
  position: [92.35, 35.56]
  radius: 1.35
  weight: 3.07
  effort: 0.77
  capability: grip
- id: p6
  position: [40.74, 41.28]
  radius: 1.52
  weight: 3.74
  effort: 0.67
  capability: grip
- id: p7
  position: [22.42, 24.76]
  radius: 0.79
  weight: 1.52
  effort: 0.72
  capability: grip
- id: p8
  position: [94.59, 30.48]
  radius: 1.29
  weight: 1.65
  effort: 1.83
  capability: grip
- id: p9
  position: [93.61, 69.47]
  radius: 1.58
  weight: 2.42
  effort: 1.49
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p0, p5]
- [p2, p6]
- [p6, p7]
- [p1, p8]
- [p0, p9]
- [p2, p9]
- [p1, p9]
- [p3, p5]
- [p5, p2]
- [p8, p7]
