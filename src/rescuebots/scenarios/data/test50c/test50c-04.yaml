name: test50c-04
description: 'generated: graph random, 6 robots, 10 parts, 10 obstacles, 2 moving'
goal:
  position: [54.04, 47.19]
  radius: 7.1
obstacles:
- id: b0
  shape: rect
  min: [41.78, 22.97]
  max: [53.92, 31.96]
- id: b1
  shape: rect
  min: [7.69, 55.59]
  max: [12.91, 60.5]
- id: b2
  shape: rect
  min: [73.14, 13.84]
  max: [86.19, 21.29]
- id: b3
  shape: rect
  min: [56.39, 15.13]
  max: [63.74, 29.12]
- id: c4
  shape: circle
  position: [87.12, 91.08]
  radius: 3.03
- id: b5
  shape: rect
  min: [30.7, 33.93]
  max: [34.74, 39.29]
- id: c6
  shape: circle
  position: [89.78, 54.0]
  radius: 5.75
- id: b7
  shape: rect
  min: [21.64, 16.8]
  max: [26.38, 22.76]
- id: b8
  shape: rect
  min: [62.25, 73.05]
  max: [69.54, 83.44]
- id: c9
  shape: circle
  position: [76.75, 27.17]
  radius: 4.13
dynamic_obstacles:
- id: d0
  position: [18.15, 49.02]
  radius: 1.46
  speed: 0.3
  heading: -1.6
  motion: random_walk
- id: d1
  position: [32.93, 50.9]
  radius: 1.61
  speed: 0.28
  heading: -1.42
  motion: random_walk
robots:
- id: lifter-0
  position: [52.07, 75.84]
  heading: -1.42
  speed: 0.61
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 5.98
  operating_cost: 2.0
  detection_range: 8.46
- id: lifter-1
  position: [7.39, 71.64]
  heading: -2.57
  speed: 0.88
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 3.99
  operating_cost: 2.03
  detection_range: 13.65
- id: pusher-2
  position: [12.96, 96.32]
  heading: 1.32
  speed: 0.84
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.99
  operating_cost: 1.09
  detection_range: 9.05
- id: gripper-3
  position: [80.69, 45.3]
  heading: 0.23
  speed: 1.23
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.0
  operating_cost: 1.09
  detection_range: 6.34
- id: allround-4
  position: [21.49, 83.38]
  heading: -2.59
  speed: 1.09
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.73
  operating_cost: 3.24
  detection_range: 11.17
- id: allround-5
  position: [47.31, 56.67]
  heading: 1.33
  speed: 1.02
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.08
  operating_cost: 3.4
  detection_range: 13.52
parts:
- id: p0
  position: [48.67, 73.87]
  radius: 0.62
  weight: 7.45
  effort: 0.89
  capability: push
- id: p1
  position: [37.55, 69.26]
  radius: 1.6
  weight: 5.47
  effort: 1.62
  capability: grip
- id: p2
  position: [94.28, 30.56]
  radius: 1.48
  weight: 0.97
  effort: 1.98
  capability: lift
- id: p3
  position: [32.54, 54.91]
  radius: 0.87
  weight: 0.35
  effort: 1.3
  capability: lift
- id: p4
  position: [26.88, 79.75]
  radius: 0.55
  weight: 4.42
  effort: 0.54
  capability: lift
- id: p5
  position: [14.04, 26.65]
  radius: 1.5
  weight: 9.85
  effort: 1.46
  capability: push
- id: p6
  position: [37.87, 95.77]
  radius: 1.4
  weight: 2.31
  effort: 0.72
  capability: lift
- id: p7
  position: [70.78, 45.08]
  radius: 1.67
  weight: 2.74
  effort: 1.85
  capability: push
- id: p8
  position: [72.59, 48.99]
  radius: 1.56
  weight: 3.83
  effort: 1.3
  capability: lift
- id: p9
  position: [93.36, 34.12]
  radius: 0.59
  weight: 4.71
  effort: 1.76
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p1, p4]
- [p0, p5]
- [p5, p6]
- [p6, p7]
- [p1, p8]
- [p8, p9]
- [p1, p5]
- [p9, p1]
- [p8, p5]
- [p2, p8]
