name: test50-14
description: 'generated: graph tree, 6 robots, 7 parts, 8 obstacles, 2 moving'
goal:
  position: [32.67, 41.94]
  radius: 7.99
obstacles:
- id: c0
  shape: circle
  position: [18.51, 51.57]
  radius: 3.5
- id: b1
  shape: rect
  min: [59.67, 71.01]
  max: [70.87, 83.93]
- id: b2
  shape: rect
  min: [79.53, 15.89]
  max: [93.49, 25.59]
- id: c3
  shape: circle
  position: [49.12, 21.53]
  radius: 5.62
- id: b4
  shape: rect
  min: [25.57, 81.12]
  max: [34.7, 88.22]
- id: c5
  shape: circle
  position: [52.46, 4.26]
  radius: 2.83
- id: b6
  shape: rect
  min: [91.74, 70.64]
  max: [95.98, 79.73]
- id: c7
  shape: circle
  position: [85.7, 15.06]
  radius: 4.92
dynamic_obstacles:
- id: d0
  position: [47.32, 55.15]
  radius: 1.4
  speed: 0.23
  heading: -2.99
  motion: random_walk
- id: d1
  position: [79.14, 42.63]
  radius: 1.69
  speed: 0.21
  heading: 2.17
  motion: random_walk
robots:
- id: lifter-0
  position: [87.88, 83.37]
  heading: -2.99
  speed: 0.83
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 4.21
  operating_cost: 2.05
  detection_range: 12.59
- id: allround-1
  position: [46.65, 37.15]
  heading: -2.4
  speed: 0.97
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 2.59
  detection_range: 7.75
- id: gripper-2
  position: [95.26, 43.72]
  heading: 2.38
  speed: 1.26
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.82
  operating_cost: 0.87
  detection_range: 8.84
- id: pusher-3
  position: [19.93, 39.93]
  heading: -0.75
  speed: 1.05
  turn_rate: 0.7
  capabilities: [push]
  capacity: 2.49
  operating_cost: 0.99
  detection_range: 8.91
- id: pusher-4
  position: [28.66, 14.93]
  heading: 2.23
  speed: 0.87
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.55
  operating_cost: 1.07
  detection_range: 12.39
- id: gripper-5
  position: [53.03, 86.4]
  heading: 2.7
  speed: 1.47
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.24
  operating_cost: 0.92
  detection_range: 7.26
parts:
- id: p0
  position: [83.97, 82.13]
  radius: 1.32
  weight: 1.4
  effort: 1.59
  capability: lift
- id: p1
  position: [19.43, 34.75]
  radius: 0.95
  weight: 1.82
  effort: 5.7
  capability: push
- id: p2
  position: [32.5, 72.56]
  radius: 1.05
  weight: 3.38
  effort: 1.58
  capability: grip
- id: p3
  position: [12.06, 21.53]
  radius: 2.0
  weight: 1.48
  effort: 1.64
  capability: lift
- id: p4
  position: [11.77, 72.07]
  radius: 0.6
  weight: 1.34
  effort: 1.23
  capability: push
- id: p5
  position: [26.82, 70.3]
  radius: 1.59
  weight: 2.96
  effort: 2.37
  capability: grip
- id: p6
  position: [65.43, 59.42]
  radius: 1.1
  weight: 4.23
  effort: 0.53
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p1, p5]
- [p1, p6]
