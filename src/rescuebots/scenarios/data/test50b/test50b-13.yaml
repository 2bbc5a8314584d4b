name: test50b-13
description: 'generated: graph chain, 4 robots, 8 parts, 0 obstacles, 2 moving'
goal:
  position: [60.39, 33.01]
  radius: 5.25
dynamic_obstacles:
- id: d0
  position: [47.23, 82.07]
  radius: 2.07
  speed: 0.28
  heading: -2.62
- id: d1
  position: [21.6, 78.21]
  radius: 1.95
  speed: 0.33
  heading: -2.1
  motion: random_walk
robots:
- id: pusher-0
  position: [69.78, 62.66]
  heading: 2.13
  speed: 0.97
  turn_rate: 0.64
  capabilities: [push]
  capacity: 2.71
  operating_cost: 0.91
  detection_range: 10.3
- id: lifter-1
  position: [94.23, 3.46]
  heading: -1.77
  speed: 0.85
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 5.69
  operating_cost: 1.93
  detection_range: 10.38
- id: gripper-2
  position: [87.11, 15.48]
  heading: 2.38
  speed: 1.08
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 0.93
  detection_range: 13.96
- id: allround-3
  position: [18.88, 11.5]
  heading: 1.19
  speed: 0.95
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 3.11
  operating_cost: 2.41
  detection_range: 12.22
parts:
- id: p0
  position: [36.95, 11.16]
  radius: 1.58
  weight: 0.48
  effort: 0.55
  capability: push
- id: p1
  position: [16.18, 41.3]
  radius: 1.89
  weight: 4.97
  effort: 1.57
  capability: push
- id: p2
  position: [64.4, 13.4]
  radius: 1.89
  weight: 2.54
  effort: 1.79
  capability: grip
- id: p3
  position: [21.98, 67.49]
  radius: 0.86
  weight: 1.52
  effort: 4.56
  capability: grip
- id: p4
  position: [67.45, 8.21]
  radius: 1.77
  weight: 4.58
  effort: 1.66
  capability: lift
- id: p5
  position: [72.99, 5.84]
  radius: 1.9
  weight: 3.42
  effort: 1.86
  capability: grip
- id: p6
  position: [38.22, 63.75]
  radius: 0.73
  weight: 0.54
  effort: 29.23
  capability: lift
- id: p7
  position: [39.84, 87.03]
  radius: 1.84
  weight: 2.34
  effort: 1.82
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
