name: test50c-08
description: 'generated: graph tree, 10 robots, 11 parts, 7 obstacles, 1 moving'
goal:
  position: [50.02, 42.27]
  radius: 7.39
obstacles:
- id: b0
  shape: rect
  min: [81.16, 7.64]
  max: [87.36, 20.8]
- id: c2
  shape: circle
  position: [29.5, 35.63]
  radius: 5.91
- id: c3
  shape: circle
  position: [44.56, 11.32]
  radius: 3.59
- id: b4
  shape: rect
  min: [71.8, 17.33]
  max: [74.22, 31.04]
- id: c5
  shape: circle
  position: [62.74, 76.9]
  radius: 3.38
- id: c6
  shape: circle
  position: [49.38, 12.86]
  radius: 5.89
- id: c7
  shape: circle
  position: [22.64, 89.12]
  radius: 3.28
dynamic_obstacles:
- id: d0
  position: [68.61, 81.03]
  radius: 2.28
  speed: 0.66
  heading: -1.24
  motion: random_walk
robots:
- id: allround-0
  position: [11.62, 90.99]
  heading: 1.64
  speed: 0.88
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 2.91
  detection_range: 9.05
- id: lifter-1
  position: [73.03, 51.85]
  heading: 1.69
  speed: 0.65
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 5.27
  operating_cost: 2.1
  detection_range: 10.58
- id: allround-2
  position: [9.32, 31.87]
  heading: -0.65
  speed: 0.84
  turn_rate: 0.56
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 2.96
  detection_range: 6.21
- id: allround-3
  position: [15.35, 28.46]
  heading: 1.47
  speed: 0.95
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.8
  operating_cost: 2.47
  detection_range: 9.36
- id: gripper-4
  position: [46.26, 32.94]
  heading: 1.35
  speed: 1.34
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.95
  detection_range: 7.71
- id: pusher-5
  position: [64.64, 16.94]
  heading: -0.15
  speed: 1.21
  turn_rate: 0.42
  capabilities: [push]
  capacity: 2.79
  operating_cost: 0.9
  detection_range: 7.38
- id: allround-6
  position: [78.36, 56.02]
  heading: -2.03
  speed: 0.98
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 2.95
  operating_cost: 3.5
  detection_range: 9.24
- id: gripper-7
  position: [7.1, 21.12]
  heading: -0.5
  speed: 1.47
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.55
  operating_cost: 1.09
  detection_range: 13.5
- id: pusher-8
  position: [9.95, 23.54]
  heading: -2.93
  speed: 1.17
  turn_rate: 0.53
  capabilities: [push]
  capacity: 2.79
  operating_cost: 0.98
  detection_range: 8.41
- id: lifter-9
  position: [64.16, 29.0]
  heading: 2.47
  speed: 0.91
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 4.7
  operating_cost: 2.32
  detection_range: 13.95
parts:
- id: p0
  position: [82.02, 76.22]
  radius: 1.88
  effort: 1.81
  capability: push
- id: p1
  position: [85.67, 53.78]
  radius: 0.76
  weight: 5.7
  effort: 1.6
  capability: push
- id: p2
  position: [61.52, 27.77]
  radius: 1.84
  weight: 4.67
  effort: 1.32
  capability: push
- id: p3
  position: [44.81, 29.54]
  radius: 0.62
  weight: 3.06
  effort: 0.86
  capability: push
- id: p4
  position: [54.41, 20.48]
  radius: 1.58
  weight: 8.07
  effort: 0.9
  capability: lift
- id: p5
  position: [23.9, 98.13]
  radius: 0.66
  weight: 1.73
  effort: 6.34
  capability: push
- id: p6
  position: [17.09, 94.91]
  radius: 0.91
  weight: 2.52
  effort: 1.71
  capability: push
- id: p7
  position: [22.38, 56.79]
  radius: 1.68
  weight: 2.54
  effort: 0.55
  capability: push
- id: p8
  position: [20.18, 74.98]
  radius: 1.61
  weight: 1.12
  effort: 1.44
  capability: push
- id: p9
  position: [19.97, 15.71]
  radius: 1.13
  weight: 6.09
  effort: 1.56
  capability: lift
- id: p10
  position: [75.81, 82.99]
  radius: 1.48
  weight: 1.68
  effort: 5.35
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p3, p5]
- [p4, p6]
- [p4, p7]
- [p6, p8]
- [p5, p9]
- [p7, p10]
