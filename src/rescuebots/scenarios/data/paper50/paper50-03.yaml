name: paper50-03
description: 'generated: graph star, 9 robots, 6 parts, 8 obstacles, 1 moving'
goal:
  position: [63.8, 35.98]
  radius: 7.6
obstacles:
- id: b0
  shape: rect
  min: [23.25, 7.25]
  max: [25.38, 20.91]
- id: c1
  shape: circle
  position: [39.75, 5.88]
  radius: 3.6
- id: b2
  shape: rect
  min: [29.65, 52.89]
  max: [37.15, 55.9]
- id: b3
  shape: rect
  min: [54.37, 50.7]
  max: [67.64, 56.68]
- id: b4
  shape: rect
  min: [33.97, 61.79]
  max: [47.56, 64.8]
- id: c5
  shape: circle
  position: [88.46, 37.39]
  radius: 5.88
- id: b6
  shape: rect
  min: [25.95, 9.37]
  max: [39.75, 13.59]
- id: c7
  shape: circle
  position: [47.42, 82.78]
  radius: 3.09
dynamic_obstacles:
- id: d0
  position: [3.3, 56.82]
  radius: 2.29
  speed: 0.38
  heading: -2.6
  motion: random_walk
robots:
- id: gripper-0
  position: [24.8, 31.37]
  heading: -0.49
  speed: 1.3
  turn_rate: 0.46
  capabilities: [grip]
  capacity: 1.61
  operating_cost: 1.13
  detection_range: 13.69
- id: lifter-1
  position: [80.51, 76.77]
  heading: 0.31
  speed: 0.98
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 4.79
  operating_cost: 2.39
  detection_range: 8.3
- id: gripper-2
  position: [37.15, 48.92]
  heading: -2.44
  speed: 1.56
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.99
  operating_cost: 1.05
  detection_range: 11.79
- id: lifter-3
  position: [68.96, 28.98]
  heading: -1.26
  speed: 0.71
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 4.27
  operating_cost: 2.19
- id: pusher-4
  position: [59.71, 64.96]
  heading: -1.96
  speed: 1.03
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.83
  operating_cost: 1.08
  detection_range: 8.9
- id: pusher-5
  position: [1.54, 39.29]
  heading: -1.43
  speed: 0.98
  turn_rate: 0.7
  capabilities: [push]
  capacity: 2.92
  operating_cost: 0.94
  detection_range: 9.65
- id: pusher-6
  position: [84.48, 2.87]
  heading: -2.31
  speed: 0.9
  turn_rate: 0.73
  capabilities: [push]
  capacity: 3.8
  operating_cost: 1.05
  detection_range: 10.18
- id: allround-7
  position: [2.97, 6.22]
  heading: 1.35
  speed: 1.13
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.71
  operating_cost: 2.97
  detection_range: 13.29
- id: allround-8
  position: [52.62, 43.09]
  heading: 2.22
  speed: 1.15
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.42
  operating_cost: 2.72
  detection_range: 13.61
parts:
- id: p0
  position: [87.46, 61.31]
  radius: 1.73
  weight: 3.79
  effort: 3.98
  capability: push
- id: p1
  position: [96.6, 77.76]
  radius: 1.16
  weight: 2.12
  effort: 1.17
  capability: push
- id: p2
  position: [6.74, 90.61]
  radius: 0.9
  weight: 2.16
  effort: 1.91
  capability: grip
- id: p3
  position: [19.9, 9.78]
  radius: 1.02
  weight: 3.41
  effort: 1.95
  capability: grip
- id: p4
  position: [19.79, 67.32]
  radius: 0.84
  weight: 7.71
  effort: 1.85
  capability: push
- id: p5
  position: [46.54, 32.51]
  radius: 1.98
  weight: 1.01
  effort: 9.58
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
