name: test50b-20
description: 'generated: graph tree, 4 robots, 11 parts, 0 obstacles, 3 moving'
goal:
  position: [52.07, 48.22]
  radius: 6.83
dynamic_obstacles:
- id: d0
  position: [25.79, 49.86]
  radius: 1.48
  speed: 0.37
  heading: 0.74
- id: d1
  position: [26.97, 33.13]
  radius: 1.0
  speed: 0.7
  heading: -0.31
  motion: random_walk
- id: d2
  position: [36.46, 87.78]
  radius: 2.43
  speed: 0.8
  heading: 3.01
  motion: random_walk
robots:
- id: gripper-0
  position: [20.04, 4.48]
  heading: -2.68
  speed: 1.03
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.58
  operating_cost: 1.14
  detection_range: 10.37
- id: lifter-1
  position: [60.7, 22.3]
  heading: 2.25
  speed: 0.7
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 5.11
  operating_cost: 1.72
  detection_range: 13.42
- id: pusher-2
  position: [94.64, 77.44]
  heading: -2.81
  speed: 1.24
  turn_rate: 0.45
  capabilities: [push]
  capacity: 3.36
  operating_cost: 1.04
  detection_range: 13.73
- id: allround-3
  position: [85.96, 93.71]
  heading: -1.71
  speed: 0.99
  turn_rate: 0.39
  capabilities: [push, grip, lift]
  capacity: 2.27
  operating_cost: 2.57
  detection_range: 10.52
parts:
- id: p0
  position: [97.88, 97.21]
  radius: 0.58
  weight: 1.25
  effort: 1.91
  capability: push
- id: p1
  position: [63.47, 57.27]
  radius: 1.31
  weight: 0.68
  effort: 1.49
  capability: push
- id: p2
  position: [62.73, 63.64]
  radius: 0.8
  weight: 1.45
  effort: 0.7
  capability: grip
- id: p3
  position: [15.46, 27.55]
  radius: 1.33
  weight: 3.75
  effort: 0.71
  capability: grip
- id: p4
  position: [86.6, 34.71]
  radius: 1.41
  weight: 0.99
  effort: 1.96
  capability: grip
- id: p5
  position: [11.04, 90.84]
  radius: 1.43
  weight: 2.47
  effort: 1.42
  capability: grip
- id: p6
  position: [31.12, 33.89]
  radius: 0.53
  weight: 0.39
  effort: 1.7
  capability: push
- id: p7
  position: [29.62, 73.91]
  radius: 1.38
  weight: 3.08
  effort: 1.84
  capability: grip
- id: p8
  position: [4.11, 17.99]
  radius: 1.72
  weight: 2.13
  effort: 3.52
  capability: grip
- id: p9
  position: [32.96, 72.61]
  radius: 1.68
  weight: 5.8
  effort: 2.2
  capability: lift
- id: p10
  position: [72.44, 54.31]
  radius: 0.7
  weight: 0.4
  effort: 29.49
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p1, p4]
- [p2, p5]
- [p1, p6]
- [p5, p7]
- [p7, p8]
- [p6, p9]
- [p5, p10]
