name: test50-35
description: 'generated: graph none, 3 robots, 8 parts, 3 obstacles, 0 moving'
goal:
  position: [45.63, 38.76]
  radius: 6.06
obstacles:
- id: c0
  shape: circle
  position: [29.94, 28.67]
  radius: 3.29
- id: b1
  shape: rect
  min: [24.1, 63.49]
  max: [31.7, 71.18]
- id: b2
  shape: rect
  min: [5.23, 86.61]
  max: [18.93, 91.95]
robots:
- id: lifter-0
  position: [35.49, 33.11]
  heading: -0.3
  speed: 0.99
  turn_rate: 0.39
  capabilities: [lift, push]
  capacity: 3.3
  operating_cost: 1.79
  detection_range: 7.95
- id: gripper-1
  position: [23.22, 52.04]
  heading: 2.45
  speed: 1.5
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.59
  operating_cost: 1.17
  detection_range: 11.47
- id: pusher-2
  position: [13.92, 80.93]
  heading: -0.14
  speed: 0.95
  turn_rate: 0.72
  capabilities: [push]
  capacity: 2.83
  operating_cost: 1.13
  detection_range: 13.69
parts:
- id: p0
  position: [49.94, 71.67]
  radius: 1.91
  weight: 0.6
  effort: 0.89
  capability: grip
- id: p1
  position: [55.8, 17.44]
  radius: 1.48
  weight: 2.71
  effort: 3.31
  capability: lift
- id: p2
  position: [89.73, 82.66]
  radius: 1.35
  weight: 0.63
  effort: 1.02
  capability: grip
- id: p3
  position: [93.82, 46.33]
  radius: 1.6
  weight: 1.37
  effort: 1.19
  capability: grip
- id: p4
  position: [89.14, 64.83]
  radius: 1.28
  weight: 2.01
  effort: 1.3
  capability: lift
- id: p5
  position: [6.32, 67.94]
  radius: 1.16
  weight: 2.01
  effort: 1.78
  capability: lift
- id: p6
  position: [19.56, 54.36]
  radius: 1.82
  weight: 0.35
  effort: 1.24
  capability: grip
- id: p7
  position: [83.64, 7.83]
  radius: 0.99
  weight: 1.72
  effort: 1.81
  capability: push
