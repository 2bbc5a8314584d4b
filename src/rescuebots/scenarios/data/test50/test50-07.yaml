name: test50-07
description: 'generated: graph chain, 3 robots, 8 parts, 11 obstacles, 0 moving'
goal:
  position: [39.3, 55.25]
  radius: 7.16
obstacles:
- id: b0
  shape: rect
  min: [33.16, 27.43]
  max: [41.47, 35.94]
- id: b1
  shape: rect
  min: [81.26, 73.63]
  max: [92.43, 83.08]
- id: c2
  shape: circle
  position: [52.52, 94.42]
  radius: 4.89
- id: c3
  shape: circle
  position: [56.55, 55.61]
  radius: 4.01
- id: b4
  shape: rect
  min: [77.97, 68.45]
  max: [87.07, 81.72]
- id: c5
  shape: circle
  position: [54.22, 7.17]
  radius: 4.29
- id: c6
  shape: circle
  position: [24.26, 42.74]
  radius: 5.51
- id: c7
  shape: circle
  position: [78.69, 22.37]
  radius: 5.29
- id: c8
  shape: circle
  position: [95.74, 15.18]
  radius: 2.57
- id: c9
  shape: circle
  position: [61.05, 52.23]
  radius: 3.86
- id: b10
  shape: rect
  min: [86.18, 56.74]
  max: [89.19, 69.37]
robots:
- id: lifter-0
  position: [21.64, 58.41]
  heading: -0.03
  speed: 0.79
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 4.45
  operating_cost: 2.15
  detection_range: 8.87
- id: gripper-1
  position: [22.98, 14.28]
  heading: 2.06
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.46
  operating_cost: 0.85
  detection_range: 7.9
- id: pusher-2
  position: [79.5, 39.93]
  heading: -1.67
  speed: 1.09
  turn_rate: 0.79
  capabilities: [push]
  capacity: 2.17
  operating_cost: 0.96
  detection_range: 12.32
parts:
- id: p0
  position: [90.66, 41.55]
  radius: 0.73
  weight: 4.42
  effort: 2.92
  capability: lift
- id: p1
  position: [18.8, 73.6]
  radius: 0.59
  weight: 2.59
  effort: 1.63
  capability: push
- id: p2
  position: [47.3, 31.48]
  radius: 1.01
  weight: 2.48
  effort: 1.06
  capability: push
- id: p3
  position: [87.58, 93.15]
  radius: 0.58
  weight: 6.13
  effort: 1.29
  capability: push
- id: p4
  position: [61.42, 79.06]
  radius: 1.53
  weight: 1.05
  effort: 1.16
  capability: grip
- id: p5
  position: [54.78, 84.99]
  radius: 0.83
  weight: 3.12
  effort: 0.71
  capability: lift
- id: p6
  position: [47.74, 18.04]
  radius: 0.51
  weight: 0.43
  effort: 0.8
  capability: grip
- id: p7
  position: [87.93, 51.44]
  radius: 0.81
  weight: 1.02
  effort: 11.82
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
