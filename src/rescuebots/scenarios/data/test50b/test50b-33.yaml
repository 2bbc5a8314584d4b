name: test50b-33
description: 'generated: graph star, 3 robots, 9 parts, 8 obstacles, 3 moving'
goal:
  position: [51.31, 52.95]
  radius: 5.1
obstacles:
- id: b0
  shape: rect
  min: [14.43, 74.64]
  max: [28.04, 82.55]
- id: b1
  shape: rect
  min: [5.79, 33.57]
  max: [10.36, 42.51]
- id: b3
  shape: rect
  min: [69.03, 58.22]
  max: [71.83, 70.66]
- id: c4
  shape: circle
  position: [38.78, 75.77]
  radius: 3.03
- id: c5
  shape: circle
  position: [56.14, 86.31]
  radius: 4.95
- id: c6
  shape: circle
  position: [23.4, 30.31]
  radius: 2.82
- id: c7
  shape: circle
  position: [92.28, 82.69]
  radius: 3.2
- id: b8
  shape: rect
  min: [31.46, 24.62]
  max: [44.61, 33.67]
dynamic_obstacles:
- id: d0
  position: [34.54, 66.2]
  radius: 2.47
  speed: 0.37
  heading: -0.44
  motion: random_walk
- id: d1
  position: [59.07, 34.49]
  radius: 2.13
  speed: 0.45
  heading: 2.73
  motion: random_walk
- id: d2
  position: [93.45, 42.53]
  radius: 2.5
  speed: 0.4
  heading: -0.45
robots:
- id: gripper-0
  position: [79.23, 49.56]
  heading: -1.09
  speed: 1.22
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.88
  operating_cost: 0.9
  detection_range: 7.57
- id: pusher-1
  position: [67.53, 6.22]
  heading: 0.08
  speed: 1.11
  turn_rate: 0.47
  capabilities: [push]
  capacity: 2.47
  operating_cost: 1.06
  detection_range: 9.12
- id: lifter-2
  position: [15.27, 51.1]
  heading: -0.21
  speed: 0.97
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 5.39
  operating_cost: 1.71
  detection_range: 10.58
parts:
- id: p0
  position: [31.41, 21.77]
  radius: 0.84
  weight: 0.49
  effort: 1.33
  capability: push
- id: p1
  position: [90.19, 55.78]
  radius: 1.66
  weight: 4.14
  effort: 4.97
  capability: lift
- id: p2
  position: [78.4, 13.2]
  radius: 1.34
  weight: 0.92
  effort: 5.46
  capability: grip
- id: p3
  position: [67.26, 74.21]
  radius: 1.41
  weight: 2.68
  effort: 0.87
  capability: push
- id: p4
  position: [88.32, 70.66]
  radius: 1.54
  weight: 0.92
  effort: 1.14
  capability: lift
- id: p5
  position: [84.1, 22.12]
  radius: 1.85
  weight: 1.16
  effort: 1.06
  capability: lift
- id: p6
  position: [41.72, 59.08]
  radius: 1.98
  weight: 1.62
  effort: 1.18
  capability: lift
- id: p7
  position: [32.37, 3.55]
  radius: 1.58
  weight: 1.27
  effort: 1.11
  capability: lift
- id: p8
  position: [95.83, 89.2]
  radius: 0.81
  weight: 1.29
  effort: 1.3
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
