name: test50d-25
description: 'generated: graph chain, 6 robots, 12 parts, 11 obstacles, 2 moving'
goal:
  position: [69.97, 36.62]
  radius: 6.33
obstacles:
- id: b0
  shape: rect
  min: [40.17, 61.88]
  max: [47.35, 70.42]
- id: b1
  shape: rect
  min: [57.86, 56.06]
  max: [62.21, 60.19]
- id: b2
  shape: rect
  min: [78.72, 82.19]
  max: [87.9, 88.65]
- id: b3
  shape: rect
  min: [53.41, 56.14]
  max: [60.38, 67.79]
- id: c4
  shape: circle
  position: [75.86, 6.22]
  radius: 3.65
- id: b5
  shape: rect
  min: [67.01, 13.76]
  max: [78.4, 17.06]
- id: c6
  shape: circle
  position: [81.64, 65.31]
  radius: 3.21
- id: b7
  shape: rect
  min: [17.64, 78.73]
  max: [22.66, 91.05]
- id: c8
  shape: circle
  position: [39.03, 61.33]
  radius: 2.6
- id: b9
  shape: rect
  min: [54.1, 67.3]
  max: [62.08, 71.91]
- id: b11
  shape: rect
  min: [36.33, 89.46]
  max: [45.78, 99.35]
dynamic_obstacles:
- id: d0
  position: [35.47, 71.29]
  radius: 1.22
  speed: 0.78
  heading: 2.69
- id: d1
  position: [37.24, 6.65]
  radius: 1.8
  speed: 0.31
  heading: -0.81
  motion: random_walk
robots:
- id: gripper-0
  position: [57.26, 28.57]
  heading: -0.29
  speed: 1.15
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 0.84
  detection_range: 10.33
- id: lifter-1
  position: [78.65, 23.69]
  heading: -1.95
  speed: 0.65
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 3.46
  operating_cost: 1.67
  detection_range: 12.41
- id: allround-2
  position: [9.71, 39.86]
  heading: 2.05
  speed: 0.95
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.56
  operating_cost: 3.5
  detection_range: 12.17
- id: pusher-3
  position: [7.33, 80.81]
  heading: 0.79
  speed: 0.87
  turn_rate: 0.66
  capabilities: [push]
  capacity: 3.08
  operating_cost: 1.1
  detection_range: 12.04
- id: pusher-4
  position: [8.4, 89.58]
  heading: 0.66
  speed: 0.8
  turn_rate: 0.69
  capabilities: [push]
  capacity: 3.22
  operating_cost: 1.02
  detection_range: 9.59
- id: pusher-5
  position: [29.67, 53.46]
  heading: -0.38
  speed: 0.89
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.73
  operating_cost: 1.02
  detection_range: 10.96
parts:
- id: p0
  position: [56.42, 89.57]
  radius: 1.06
  weight: 3.25
  effort: 0.99
  capability: push
- id: p1
  position: [67.18, 93.04]
  radius: 0.84
  weight: 2.5
  effort: 1.54
  capability: push
- id: p2
  position: [93.55, 15.15]
  radius: 1.36
  weight: 5.66
  effort: 1.74
  capability: lift
- id: p3
  position: [79.46, 92.49]
  radius: 1.42
  weight: 3.25
  effort: 0.83
  capability: lift
- id: p4
  position: [52.71, 82.41]
  radius: 0.87
  weight: 0.5
  effort: 1.71
  capability: lift
- id: p5
  position: [64.46, 49.28]
  radius: 1.65
  weight: 1.9
  effort: 1.41
  capability: lift
- id: p6
  position: [83.46, 52.8]
  radius: 1.43
  weight: 2.6
  effort: 1.95
  capability: lift
- id: p7
  position: [89.03, 7.73]
  radius: 1.93
  weight: 1.57
  effort: 0.6
  capability: grip
- id: p8
  position: [13.68, 63.88]
  radius: 1.7
  weight: 1.03
  effort: 0.98
  capability: grip
- id: p9
  position: [71.67, 83.95]
  radius: 0.79
  weight: 1.95
  effort: 4.65
  capability: lift
- id: p10
  position: [49.82, 89.45]
  radius: 1.84
  weight: 0.34
  effort: 1.91
  capability: grip
- id: p11
  position: [55.47, 20.02]
  radius: 1.86
  weight: 2.3
  effort: 0.6
  capability: push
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
- [p10, p11]
