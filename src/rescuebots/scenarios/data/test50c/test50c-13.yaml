name: test50c-13
description: 'generated: graph chain, 6 robots, 7 parts, 10 obstacles, 0 moving'
goal:
  position: [55.89, 69.35]
  radius: 5.03
obstacles:
- id: b0
  shape: rect
  min: [66.71, 69.0]
  max: [73.65, 80.14]
- id: b1
  shape: rect
  min: [60.46, 34.7]
  max: [62.85, 40.44]
- id: b2
  shape: rect
  min: [13.84, 34.95]
  max: [19.82, 40.32]
- id: c3
  shape: circle
  position: [11.74, 93.14]
  radius: 5.62
- id: c4
  shape: circle
  position: [38.18, 16.75]
  radius: 5.69
- id: c5
  shape: circle
  position: [22.28, 19.01]
  radius: 3.19
- id: b6
  shape: rect
  min: [44.53, 41.23]
  max: [53.73, 43.7]
- id: c7
  shape: circle
  position: [86.54, 94.71]
  radius: 2.96
- id: b8
  shape: rect
  min: [6.07, 60.74]
  max: [11.39, 66.36]
- id: b9
  shape: rect
  min: [45.16, 21.03]
  max: [58.13, 31.21]
robots:
- id: gripper-0
  position: [15.41, 80.94]
  heading: -0.44
  speed: 1.26
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.82
  detection_range: 7.57
- id: gripper-1
  position: [29.06, 67.14]
  heading: 0.04
  speed: 1.3
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.92
  operating_cost: 1.03
  detection_range: 8.27
- id: lifter-2
  position: [16.03, 52.52]
  heading: -2.81
  speed: 0.79
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 4.03
  operating_cost: 2.0
  detection_range: 9.92
- id: pusher-3
  position: [60.79, 7.06]
  heading: -3.08
  speed: 1.24
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.16
  operating_cost: 1.12
  detection_range: 10.31
- id: allround-4
  position: [70.57, 62.48]
  heading: 1.83
  speed: 1.06
  turn_rate: 0.8
  capabilities: [push, grip, lift]
  capacity: 3.32
  operating_cost: 3.39
  detection_range: 10.6
- id: gripper-5
  position: [29.25, 74.7]
  heading: -2.12
  speed: 1.49
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.95
  operating_cost: 1.19
  detection_range: 10.32
parts:
- id: p0
  position: [97.67, 39.82]
  radius: 0.89
  weight: 3.12
  effort: 1.96
  capability: push
- id: p1
  position: [39.65, 97.52]
  radius: 0.71
  weight: 4.49
  effort: 2.52
  capability: lift
- id: p2
  position: [89.86, 10.92]
  radius: 0.8
  weight: 5.82
  effort: 1.29
  capability: lift
- id: p3
  position: [82.5, 44.36]
  radius: 2.0
  weight: 2.32
  effort: 1.81
  capability: lift
- id: p4
  position: [65.82, 14.22]
  radius: 1.52
  weight: 0.97
  effort: 1.87
  capability: push
- id: p5
  position: [96.19, 66.08]
  radius: 0.59
  weight: 1.55
  effort: 4.6
  capability: grip
- id: p6
  position: [27.33, 57.0]
  radius: 1.56
  weight: 3.04
  effort: 1.38
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
