name: test50-19
description: 'generated: graph chain, 5 robots, 11 parts, 5 obstacles, 0 moving'
goal:
  position: [51.77, 36.5]
  radius: 7.42
obstacles:
- id: u-base
  shape: rect
  min: [55.03, 59.25]
  max: [75.31, 60.75]
- id: u-left
  shape: rect
  min: [53.53, 60.75]
  max: [55.03, 82.53]
- id: u-right
  shape: rect
  min: [75.31, 60.75]
  max: [76.81, 82.53]
- id: b0
  shape: rect
  min: [69.96, 51.66]
  max: [83.79, 56.12]
- id: b1
  shape: rect
  min: [39.29, 70.74]
  max: [52.8, 83.61]
robots:
- id: allround-0
  position: [60.44, 46.45]
  heading: 0.03
  speed: 1.1
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 3.41
  detection_range: 10.6
- id: lifter-1
  position: [90.17, 2.99]
  heading: -0.26
  speed: 0.99
  capabilities: [lift, push]
  capacity: 5.32
  operating_cost: 1.92
  detection_range: 12.14
- id: pusher-2
  position: [70.75, 77.11]
  heading: 2.28
  speed: 1.22
  turn_rate: 0.77
  capabilities: [push]
  capacity: 2.52
  operating_cost: 1.07
  detection_range: 10.99
- id: gripper-3
  position: [61.86, 66.36]
  heading: 2.38
  speed: 1.23
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.31
  operating_cost: 0.95
  detection_range: 7.6
- id: gripper-4
  position: [64.47, 19.62]
  heading: -0.61
  speed: 1.05
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.1
  operating_cost: 1.11
  detection_range: 11.12
parts:
- id: p0
  position: [54.47, 18.57]
  radius: 1.71
  weight: 3.87
  effort: 0.77
  capability: grip
- id: p1
  position: [21.16, 64.46]
  radius: 1.18
  weight: 6.72
  effort: 0.79
  capability: lift
- id: p2
  position: [4.88, 26.01]
  radius: 1.02
  weight: 2.29
  effort: 1.6
  capability: grip
- id: p3
  position: [28.46, 30.23]
  radius: 0.51
  weight: 3.04
  effort: 0.85
  capability: push
- id: p4
  position: [12.55, 18.54]
  radius: 1.05
  weight: 7.99
  effort: 1.46
  capability: push
- id: p5
  position: [22.6, 95.31]
  radius: 0.62
  weight: 0.43
  effort: 1.35
  capability: grip
- id: p6
  position: [82.47, 29.5]
  radius: 1.37
  weight: 0.72
  effort: 1.9
  capability: grip
- id: p7
  position: [30.79, 80.83]
  radius: 1.19
  weight: 2.13
  effort: 1.32
  capability: lift
- id: p8
  position: [22.39, 92.68]
  radius: 0.88
  weight: 7.11
  effort: 1.38
  capability: lift
- id: p9
  position: [3.65, 81.08]
  radius: 1.43
  weight: 3.26
  effort: 1.64
  capability: push
- id: p10
  position: [28.17, 5.14]
  radius: 1.9
  weight: 2.09
  effort: 1.59
  capability: grip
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
- [p9, p10]
