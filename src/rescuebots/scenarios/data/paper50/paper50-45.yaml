name: paper50-45
description: 'generated: graph star, 7 robots, 7 parts, 2 obstacles, 1 moving'
goal:
  position: [61.74, 57.84]
  radius: 5.56
obstacles:
- id: b0
  shape: rect
  min: [16.96, 87.86]
  max: [27.93, 93.88]
- id: b1
  shape: rect
  min: [23.2, 31.91]
  max: [31.3, 43.2]
dynamic_obstacles:
- id: d0
  position: [82.16, 34.25]
  radius: 1.36
  speed: 0.44
  heading: 3.11
robots:
- id: gripper-0
  position: [8.62, 59.62]
  heading: -0.8
  speed: 1.46
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.68
  operating_cost: 1.19
  detection_range: 6.72
- id: pusher-1
  position: [75.68, 86.09]
  heading: 1.32
  speed: 1.12
  turn_rate: 0.68
  capabilities: [push]
  capacity: 2.39
  operating_cost: 1.03
  detection_range: 10.89
- id: allround-2
  position: [46.88, 59.62]
  heading: 2.41
  speed: 0.94
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 3.19
  detection_range: 7.31
- id: allround-3
  position: [49.95, 10.1]
  heading: 0.25
  speed: 0.85
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.81
  operating_cost: 2.87
  detection_range: 9.07
- id: allround-4
  position: [70.25, 77.33]
  heading: -1.07
  speed: 0.82
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 2.17
  operating_cost: 3.48
  detection_range: 6.62
- id: pusher-5
  position: [61.95, 53.56]
  heading: 2.89
  speed: 1.27
  turn_rate: 0.62
  capabilities: [push]
  capacity: 2.35
  operating_cost: 1.0
  detection_range: 8.1
- id: lifter-6
  position: [35.28, 16.62]
  heading: -1.54
  speed: 0.85
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 5.65
  operating_cost: 1.88
  detection_range: 7.02
parts:
- id: p0
  position: [56.15, 37.92]
  radius: 0.78
  weight: 2.77
  effort: 0.74
  capability: push
- id: p1
  position: [56.38, 84.48]
  radius: 1.57
  weight: 1.2
  effort: 5.02
  capability: grip
- id: p2
  position: [68.91, 84.85]
  radius: 1.86
  weight: 5.22
  effort: 0.83
  capability: grip
- id: p3
  position: [74.66, 51.42]
  radius: 0.9
  weight: 4.04
  effort: 1.92
  capability: push
- id: p4
  position: [42.37, 83.34]
  radius: 0.99
  weight: 1.29
  effort: 1.27
  capability: grip
- id: p5
  position: [8.41, 49.16]
  radius: 0.96
  weight: 0.86
  effort: 0.93
  capability: push
- id: p6
  position: [49.37, 74.89]
  radius: 1.59
  weight: 3.9
  effort: 2.0
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
