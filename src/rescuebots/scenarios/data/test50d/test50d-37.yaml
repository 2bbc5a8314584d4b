name: test50d-37
description: 'generated: graph chain, 4 robots, 10 parts, 3 obstacles, 0 moving'
goal:
  position: [67.67, 61.18]
  radius: 6.9
obstacles:
- id: b0
  shape: rect
  min: [1.62, 61.97]
  max: [6.13, 67.62]
- id: c1
  shape: circle
  position: [3.54, 10.14]
  radius: 3.08
- id: c2
  shape: circle
  position: [40.02, 76.68]
  radius: 2.04
robots:
- id: gripper-0
  position: [24.5, 72.4]
  heading: 0.44
  speed: 1.57
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.9
  detection_range: 10.91
- id: allround-1
  position: [91.86, 11.62]
  heading: -0.32
  speed: 0.92
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 3.49
  operating_cost: 3.58
  detection_range: 12.74
- id: lifter-2
  position: [93.99, 36.78]
  heading: -0.73
  speed: 0.74
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 4.64
  operating_cost: 2.28
  detection_range: 7.65
- id: pusher-3
  position: [18.72, 49.74]
  heading: -1.43
  speed: 1.26
  turn_rate: 0.33
  capabilities: [push]
  capacity: 2.48
  operating_cost: 1.06
  detection_range: 7.6
parts:
- id: p0
  position: [92.76, 65.87]
  radius: 1.71
  weight: 5.24
  effort: 2.6
  capability: lift
- id: p1
  position: [34.1, 29.51]
  radius: 0.81
  weight: 4.59
  effort: 3.3
  capability: lift
- id: p2
  position: [27.25, 18.92]
  radius: 1.91
  weight: 0.83
  effort: 1.83
  capability: grip
- id: p3
  position: [90.83, 19.52]
  radius: 1.21
  weight: 1.21
  effort: 7.97
  capability: grip
- id: p4
  position: [83.18, 70.66]
  radius: 1.86
  weight: 5.01
  effort: 0.65
  capability: lift
- id: p5
  position: [64.84, 31.53]
  radius: 0.68
  weight: 3.32
  effort: 0.54
  capability: grip
- id: p6
  position: [74.14, 12.67]
  radius: 0.88
  weight: 0.64
  effort: 0.72
  capability: grip
- id: p7
  position: [77.64, 4.48]
  radius: 1.12
  weight: 3.19
  effort: 3.47
  capability: lift
- id: p8
  position: [65.01, 46.37]
  radius: 0.82
  weight: 3.59
  effort: 1.81
  capability: grip
- id: p9
  position: [71.6, 27.51]
  radius: 1.35
  weight: 2.23
  effort: 1.51
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
