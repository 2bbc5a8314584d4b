name: test50e-23
description: 'generated: graph none, 6 robots, 11 parts, 9 obstacles, 2 moving'
goal:
  position: [58.4, 38.29]
  radius: 5.48
obstacles:
- id: c0
  shape: circle
  position: [17.22, 56.79]
  radius: 2.48
- id: c1
  shape: circle
  position: [93.42, 74.36]
  radius: 5.53
- id: b2
  shape: rect
  min: [27.83, 92.18]
  max: [37.86, 94.97]
- id: b3
  shape: rect
  min: [59.85, 62.01]
  max: [65.88, 67.26]
- id: c4
  shape: circle
  position: [44.63, 74.49]
  radius: 3.39
- id: b5
  shape: rect
  min: [22.47, 24.39]
  max: [27.17, 29.37]
- id: b6
  shape: rect
  min: [82.33, 7.55]
  max: [94.27, 14.51]
- id: b7
  shape: rect
  min: [38.38, 66.25]
  max: [41.28, 75.58]
- id: b8
  shape: rect
  min: [24.06, 65.08]
  max: [35.99, 69.53]
dynamic_obstacles:
- id: d0
  position: [68.81, 10.86]
  radius: 2.39
  speed: 0.41
  heading: 2.23
  motion: random_walk
- id: d1
  position: [24.59, 60.94]
  radius: 1.93
  speed: 0.35
  heading: -2.15
robots:
- id: lifter-0
  position: [98.25, 17.5]
  heading: -2.35
  speed: 0.63
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 4.63
  operating_cost: 1.9
  detection_range: 11.33
- id: pusher-1
  position: [75.58, 75.43]
  heading: -1.96
  speed: 0.84
  capabilities: [push]
  capacity: 2.85
  operating_cost: 0.98
  detection_range: 8.68
- id: pusher-2
  position: [53.03, 45.21]
  heading: 2.17
  speed: 1.2
  turn_rate: 0.61
  capabilities: [push]
  capacity: 2.6
  operating_cost: 0.88
  detection_range: 6.3
- id: allround-3
  position: [62.4, 38.4]
  heading: 0.74
  speed: 0.98
  turn_rate: 0.42
  capabilities: [push, grip, lift]
  capacity: 2.82
  operating_cost: 2.72
  detection_range: 6.37
- id: gripper-4
  position: [7.88, 9.66]
  heading: -1.61
  speed: 1.39
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.59
  operating_cost: 1.19
  detection_range: 13.56
- id: pusher-5
  position: [80.72, 92.99]
  heading: 1.54
  speed: 1.22
  turn_rate: 0.73
  capabilities: [push]
  capacity: 2.98
  operating_cost: 1.01
  detection_range: 13.03
parts:
- id: p0
  position: [78.38, 87.62]
  radius: 0.84
  weight: 2.75
  effort: 3.66
  capability: push
- id: p1
  position: [3.54, 77.86]
  radius: 1.46
  weight: 1.88
  effort: 1.48
  capability: lift
- id: p2
  position: [26.6, 12.73]
  radius: 0.78
  weight: 2.11
  effort: 0.74
  capability: grip
- id: p3
  position: [91.59, 56.19]
  radius: 0.85
  weight: 1.73
  effort: 1.7
  capability: push
- id: p4
  position: [48.11, 94.62]
  radius: 1.54
  weight: 5.39
  effort: 1.6
  capability: push
- id: p5
  position: [25.17, 35.38]
  radius: 1.94
  weight: 1.39
  effort: 7.34
  capability: push
- id: p6
  position: [76.8, 13.71]
  radius: 1.44
  weight: 4.55
  effort: 0.51
  capability: push
- id: p7
  position: [28.62, 76.85]
  radius: 1.11
  weight: 1.4
  effort: 1.83
  capability: push
- id: p8
  position: [44.69, 59.48]
  radius: 1.98
  weight: 5.71
  effort: 1.72
  capability: lift
- id: p9
  position: [8.81, 39.46]
  radius: 1.24
  weight: 3.78
  effort: 3.6
  capability: lift
- id: p10
  position: [9.16, 62.03]
  radius: 1.83
  weight: 6.31
  effort: 1.81
  capability: lift
