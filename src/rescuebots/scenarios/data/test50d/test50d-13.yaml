name: test50d-13
description: 'generated: graph chain, 6 robots, 9 parts, 9 obstacles, 3 moving'
goal:
  position: [47.3, 42.5]
  radius: 6.96
obstacles:
- id: b0
  shape: rect
  min: [22.72, 73.73]
  max: [36.09, 80.08]
- id: c1
  shape: circle
  position: [11.03, 70.75]
  radius: 5.85
- id: b2
  shape: rect
  min: [69.84, 89.02]
  max: [79.69, 97.41]
- id: c3
  shape: circle
  position: [34.26, 87.86]
  radius: 4.69
- id: b4
  shape: rect
  min: [14.84, 73.31]
  max: [28.43, 80.99]
- id: b5
  shape: rect
  min: [24.25, 61.71]
  max: [32.83, 64.84]
- id: c6
  shape: circle
  position: [49.48, 67.39]
  radius: 5.57
- id: b7
  shape: rect
  min: [19.33, 52.8]
  max: [23.21, 56.14]
- id: b8
  shape: rect
  min: [55.82, 7.93]
  max: [68.56, 10.07]
dynamic_obstacles:
- id: d0
  position: [21.41, 59.38]
  radius: 2.18
  speed: 0.67
  heading: -1.19
  motion: random_walk
- id: d1
  position: [88.02, 69.51]
  radius: 2.32
  speed: 0.42
  heading: 2.25
  motion: random_walk
- id: d2
  position: [76.98, 63.27]
  radius: 2.18
  speed: 0.31
  heading: 2.53
robots:
- id: lifter-0
  position: [13.06, 23.12]
  heading: -1.75
  speed: 0.62
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 4.07
  operating_cost: 2.32
  detection_range: 10.08
- id: lifter-1
  position: [82.33, 41.85]
  heading: 0.32
  speed: 0.93
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 3.53
  operating_cost: 2.12
  detection_range: 7.76
- id: allround-2
  position: [67.19, 21.24]
  heading: 3.0
  speed: 1.07
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.26
  operating_cost: 3.21
  detection_range: 13.39
- id: gripper-3
  position: [83.26, 22.99]
  heading: 1.27
  speed: 1.4
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.7
  operating_cost: 0.81
  detection_range: 9.83
- id: pusher-4
  position: [44.81, 24.26]
  heading: 2.07
  speed: 1.12
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.32
  operating_cost: 0.94
  detection_range: 9.88
- id: allround-5
  position: [25.47, 7.75]
  heading: -2.16
  speed: 0.87
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.83
  operating_cost: 2.45
  detection_range: 6.85
parts:
- id: p0
  position: [84.79, 25.36]
  radius: 1.19
  weight: 0.49
  effort: 0.65
  capability: grip
- id: p1
  position: [26.4, 44.88]
  radius: 1.51
  weight: 1.86
  effort: 1.88
  capability: push
- id: p2
  position: [70.23, 37.28]
  radius: 1.07
  weight: 0.93
  effort: 1.59
  capability: push
- id: p3
  position: [46.88, 85.92]
  radius: 1.78
  weight: 2.02
  effort: 0.77
  capability: lift
- id: p4
  position: [73.98, 45.45]
  radius: 1.43
  weight: 5.52
  effort: 1.41
  capability: push
- id: p5
  position: [45.82, 91.65]
  radius: 1.75
  weight: 2.29
  effort: 1.93
  capability: grip
- id: p6
  position: [41.76, 60.17]
  radius: 1.3
  weight: 6.89
  effort: 1.8
  capability: push
- id: p7
  position: [70.88, 63.95]
  radius: 1.75
  weight: 3.76
  effort: 1.89
  capability: lift
- id: p8
  position: [94.92, 83.04]
  radius: 1.88
  weight: 0.67
  effort: 1.78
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
