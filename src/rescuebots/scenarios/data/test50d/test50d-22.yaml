name: test50d-22
description: 'generated: graph random, 8 robots, 9 parts, 12 obstacles, 3 moving'
goal:
  position: [67.39, 44.51]
  radius: 6.69
obstacles:
- id: c0
  shape: circle
  position: [10.45, 26.89]
  radius: 3.62
- id: c1
  shape: circle
  position: [50.22, 39.77]
  radius: 3.33
- id: c2
  shape: circle
  position: [52.22, 21.64]
  radius: 4.64
- id: b3
  shape: rect
  min: [22.62, 20.86]
  max: [32.98, 25.03]
- id: c4
  shape: circle
  position: [69.69, 93.31]
  radius: 4.83
- id: c5
  shape: circle
  position: [61.59, 6.66]
  radius: 4.96
- id: b6
  shape: rect
  min: [60.04, 66.28]
  max: [66.79, 75.01]
- id: b7
  shape: rect
  min: [33.84, 83.36]
  max: [44.46, 87.62]
- id: b8
  shape: rect
  min: [79.41, 29.29]
  max: [85.23, 31.7]
- id: c9
  shape: circle
  position: [20.33, 50.62]
  radius: 5.13
- id: b10
  shape: rect
  min: [80.32, 32.79]
  max: [87.08, 36.04]
- id: b11
  shape: rect
  min: [1.99, 84.93]
  max: [6.71, 89.44]
dynamic_obstacles:
- id: d0
  position: [22.89, 2.83]
  radius: 1.39
  speed: 0.61
  heading: 2.98
  motion: random_walk
- id: d1
  position: [88.11, 48.34]
  radius: 2.46
  speed: 0.31
  heading: -2.48
  motion: random_walk
- id: d2
  position: [72.14, 50.17]
  radius: 2.04
  speed: 0.21
  heading: 1.08
robots:
- id: allround-0
  position: [64.94, 79.19]
  heading: 1.3
  speed: 1.03
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.51
  operating_cost: 3.41
  detection_range: 7.17
- id: gripper-1
  position: [32.84, 35.2]
  heading: 0.32
  speed: 1.39
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.81
  detection_range: 10.8
- id: gripper-2
  position: [18.11, 58.88]
  heading: 2.41
  speed: 1.34
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 0.94
  detection_range: 7.97
- id: pusher-3
  position: [71.64, 32.23]
  heading: -2.74
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.63
  operating_cost: 0.8
  detection_range: 7.86
- id: lifter-4
  position: [2.56, 7.58]
  heading: -2.25
  speed: 0.69
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 3.49
  operating_cost: 1.69
  detection_range: 13.71
- id: pusher-5
  position: [80.98, 60.33]
  heading: 0.82
  speed: 0.9
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.09
  operating_cost: 0.89
  detection_range: 11.62
- id: pusher-6
  position: [19.41, 85.16]
  heading: 0.22
  speed: 1.12
  turn_rate: 0.52
  capabilities: [push]
  capacity: 2.03
  operating_cost: 1.2
  detection_range: 11.65
- id: allround-7
  position: [60.82, 52.16]
  heading: -0.3
  speed: 0.93
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.01
  operating_cost: 3.57
  detection_range: 9.01
parts:
- id: p0
  position: [32.29, 2.59]
  radius: 0.94
  weight: 2.8
  effort: 3.47
  capability: lift
- id: p1
  position: [83.37, 75.25]
  radius: 0.68
  weight: 0.61
  effort: 10.8
  capability: push
- id: p2
  position: [58.31, 80.26]
  radius: 1.72
  weight: 5.03
  effort: 1.79
  capability: lift
- id: p3
  position: [88.78, 66.91]
  radius: 0.97
  weight: 1.86
  effort: 0.91
  capability: grip
- id: p4
  position: [16.94, 82.07]
  radius: 1.18
  weight: 2.88
  effort: 0.71
  capability: lift
- id: p5
  position: [36.83, 58.54]
  radius: 0.98
  weight: 4.71
  effort: 1.97
  capability: push
- id: p6
  position: [13.1, 66.43]
  radius: 1.4
  weight: 0.45
  effort: 1.48
  capability: grip
- id: p7
  position: [84.67, 4.23]
  radius: 1.08
  weight: 0.65
  effort: 0.68
  capability: push
- id: p8
  position: [18.25, 71.11]
  radius: 1.72
  weight: 2.79
  effort: 1.07
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p1, p5]
- [p3, p6]
- [p1, p7]
- [p4, p8]
- [p4, p6]
