name: test50e-03
description: 'generated: graph star, 3 robots, 7 parts, 11 obstacles, 0 moving'
goal:
  position: [38.36, 46.68]
  radius: 6.81
obstacles:
- id: b0
  shape: rect
  min: [84.42, 67.01]
  max: [86.61, 78.44]
- id: b1
  shape: rect
  min: [80.72, 30.79]
  max: [89.66, 41.78]
- id: b2
  shape: rect
  min: [29.98, 89.07]
  max: [43.55, 98.53]
- id: c3
  shape: circle
  position: [76.48, 13.44]
  radius: 2.94
- id: c4
  shape: circle
  position: [79.79, 21.76]
  radius: 4.73
- id: c5
  shape: circle
  position: [19.4, 21.26]
  radius: 2.99
- id: b6
  shape: rect
  min: [65.55, 3.61]
  max: [77.06, 15.54]
- id: c7
  shape: circle
  position: [76.27, 78.27]
  radius: 2.86
- id: c8
  shape: circle
  position: [60.64, 97.03]
  radius: 2.13
- id: c10
  shape: circle
  position: [57.14, 12.02]
  radius: 3.39
- id: b11
  shape: rect
  min: [78.89, 15.94]
  max: [91.66, 18.82]
robots:
- id: pusher-0
  position: [97.98, 28.88]
  heading: 1.13
  speed: 1.19
  capabilities: [push]
  capacity: 2.72
  operating_cost: 1.18
  detection_range: 11.99
- id: lifter-1
  position: [81.97, 88.75]
  heading: 2.18
  speed: 0.95
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 5.49
  operating_cost: 1.76
  detection_range: 8.65
- id: gripper-2
  position: [12.23, 65.32]
  heading: -0.11
  speed: 1.09
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.88
  detection_range: 10.53
parts:
- id: p0
  position: [8.06, 24.78]
  radius: 1.12
  weight: 1.09
  effort: 3.01
  capability: grip
- id: p1
  position: [23.15, 72.16]
  radius: 0.56
  weight: 1.03
  effort: 1.47
  capability: lift
- id: p2
  position: [9.65, 95.4]
  radius: 0.91
  weight: 0.36
  effort: 1.2
  capability: grip
- id: p3
  position: [9.29, 59.05]
  radius: 1.55
  weight: 5.45
  effort: 1.92
  capability: lift
- id: p4
  position: [32.79, 64.82]
  radius: 1.06
  weight: 0.58
  effort: 6.03
  capability: grip
- id: p5
  position: [56.12, 36.48]
  radius: 1.01
  weight: 5.76
  effort: 0.62
  capability: push
- id: p6
  position: [73.7, 26.11]
  radius: 1.15
  weight: 0.84
  effort: 1.28
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
