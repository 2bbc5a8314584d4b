name: test50c-09
description: 'generated: graph star, 8 robots, 8 parts, 8 obstacles, 3 moving'
goal:
  position: [67.26, 50.64]
  radius: 5.82
obstacles:
- id: b0
  shape: rect
  min: [93.37, 6.77]
  max: [97.88, 18.98]
- id: c1
  shape: circle
  position: [62.94, 7.2]
  radius: 5.08
- id: b3
  shape: rect
  min: [4.12, 49.99]
  max: [12.86, 55.94]
- id: c4
  shape: circle
  position: [46.25, 3.55]
  radius: 2.57
- id: c5
  shape: circle
  position: [38.0, 18.77]
  radius: 5.58
- id: b6
  shape: rect
  min: [43.61, 64.72]
  max: [50.62, 77.15]
- id: b8
  shape: rect
  min: [1.95, 7.67]
  max: [14.78, 15.88]
- id: b9
  shape: rect
  min: [27.46, 75.84]
  max: [37.97, 80.9]
dynamic_obstacles:
- id: d0
  position: [50.95, 22.83]
  radius: 1.45
  speed: 0.24
  heading: 2.58
- id: d1
  position: [30.61, 46.2]
  radius: 1.91
  speed: 0.22
  heading: 1.16
- id: d2
  position: [46.93, 24.98]
  radius: 2.46
  speed: 0.48
  heading: 0.14
robots:
- id: pusher-0
  position: [18.35, 45.91]
  heading: -0.13
  speed: 1.09
  turn_rate: 0.55
  capabilities: [push]
  capacity: 3.46
  operating_cost: 0.88
  detection_range: 11.34
- id: lifter-1
  position: [71.65, 44.0]
  heading: -3.06
  speed: 0.82
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 5.43
  operating_cost: 2.36
  detection_range: 9.91
- id: allround-2
  position: [51.57, 41.14]
  heading: 2.9
  speed: 0.92
  turn_rate: 0.39
  capabilities: [push, grip, lift]
  capacity: 2.19
  operating_cost: 3.37
  detection_range: 6.25
- id: allround-3
  position: [8.0, 68.12]
  heading: 2.01
  speed: 1.03
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 2.21
  operating_cost: 3.55
  detection_range: 10.16
- id: gripper-4
  position: [28.34, 89.02]
  heading: -2.64
  speed: 1.12
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 1.2
  detection_range: 11.37
- id: lifter-5
  position: [41.46, 30.65]
  heading: 1.63
  speed: 0.78
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 5.01
  operating_cost: 1.97
  detection_range: 13.34
- id: pusher-6
  position: [45.65, 39.21]
  heading: -0.18
  speed: 1.2
  turn_rate: 0.72
  capabilities: [push]
  capacity: 3.85
  operating_cost: 0.82
  detection_range: 9.72
- id: gripper-7
  position: [46.33, 98.1]
  heading: 2.18
  speed: 1.31
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.75
  operating_cost: 1.16
  detection_range: 7.3
parts:
- id: p0
  position: [41.75, 51.76]
  radius: 0.92
  weight: 4.8
  effort: 0.66
  capability: push
- id: p1
  position: [41.23, 57.49]
  radius: 1.73
  weight: 0.63
  effort: 0.67
  capability: push
- id: p2
  position: [82.62, 77.7]
  radius: 1.58
  weight: 2.37
  effort: 1.8
  capability: lift
- id: p3
  position: [57.34, 81.41]
  radius: 1.51
  weight: 4.1
  effort: 0.75
  capability: push
- id: p4
  position: [44.54, 33.46]
  radius: 1.4
  weight: 5.32
  effort: 2.17
  capability: push
- id: p5
  position: [68.71, 77.85]
  radius: 1.24
  weight: 0.99
  effort: 1.08
  capability: grip
- id: p6
  position: [93.0, 97.33]
  radius: 1.11
  weight: 2.15
  effort: 0.91
  capability: grip
- id: p7
  position: [31.28, 72.46]
  radius: 1.66
  weight: 7.22
  effort: 1.93
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
