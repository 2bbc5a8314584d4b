name: test50b-38
description: 'generated: graph tree, 4 robots, 6 parts, 12 obstacles, 3 moving'
goal:
  position: [36.83, 66.03]
  radius: 5.39
obstacles:
- id: b0
  shape: rect
  min: [72.05, 16.91]
  max: [75.55, 21.35]
- id: b1
  shape: rect
  min: [55.82, 93.0]
  max: [62.5, 97.33]
- id: c2
  shape: circle
  position: [35.03, 25.56]
  radius: 3.83
- id: b3
  shape: rect
  min: [63.8, 10.85]
  max: [75.64, 20.36]
- id: b4
  shape: rect
  min: [43.5, 53.84]
  max: [46.62, 56.46]
- id: b5
  shape: rect
  min: [79.59, 50.72]
  max: [91.65, 64.07]
- id: b6
  shape: rect
  min: [30.64, 35.32]
  max: [33.06, 39.84]
- id: b7
  shape: rect
  min: [55.8, 9.96]
  max: [59.59, 20.11]
- id: b8
  shape: rect
  min: [81.16, 89.18]
  max: [94.99, 95.74]
- id: c9
  shape: circle
  position: [57.17, 72.37]
  radius: 3.97
- id: b10
  shape: rect
  min: [36.78, 36.52]
  max: [43.06, 45.43]
- id: c11
  shape: circle
  position: [5.97, 45.89]
  radius: 5.95
dynamic_obstacles:
- id: d0
  position: [9.18, 74.15]
  radius: 1.82
  speed: 0.47
  heading: 1.89
  motion: random_walk
- id: d1
  position: [74.03, 54.01]
  radius: 1.32
  speed: 0.51
  heading: -2.16
  motion: random_walk
- id: d2
  position: [31.16, 62.09]
  radius: 2.3
  speed: 0.57
  heading: 1.33
  motion: random_walk
robots:
- id: gripper-0
  position: [12.12, 63.46]
  heading: -1.89
  speed: 1.52
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 1.15
  detection_range: 11.61
- id: lifter-1
  position: [72.15, 48.45]
  heading: 1.18
  speed: 0.81
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 4.48
  operating_cost: 2.02
  detection_range: 13.04
- id: allround-2
  position: [12.2, 24.75]
  heading: -1.32
  speed: 1.15
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 2.9
  operating_cost: 2.84
  detection_range: 12.47
- id: pusher-3
  position: [26.39, 56.92]
  heading: 1.93
  speed: 0.84
  turn_rate: 0.43
  capabilities: [push]
  capacity: 2.05
  operating_cost: 1.07
  detection_range: 8.45
parts:
- id: p0
  position: [20.42, 43.24]
  radius: 0.57
  weight: 5.82
  effort: 1.81
  capability: push
- id: p1
  position: [17.3, 50.62]
  radius: 1.51
  weight: 2.86
  effort: 4.04
  capability: push
- id: p2
  position: [87.71, 18.73]
  radius: 1.99
  weight: 1.44
  effort: 1.07
  capability: grip
- id: p3
  position: [96.33, 66.64]
  radius: 1.78
  weight: 0.93
  effort: 0.81
  capability: grip
- id: p4
  position: [84.21, 16.65]
  radius: 0.86
  weight: 5.09
  effort: 0.95
  capability: push
- id: p5
  position: [58.35, 27.1]
  radius: 0.85
  weight: 4.71
  effort: 0.66
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p3, p4]
- [p2, p5]
