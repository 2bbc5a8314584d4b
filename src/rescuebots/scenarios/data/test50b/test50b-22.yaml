name: test50b-22
description: 'generated: graph random, 9 robots, 5 parts, 0 obstacles, 3 moving'
goal:
  position: [58.48, 69.81]
  radius: 7.19
dynamic_obstacles:
- id: d0
  position: [57.51, 76.71]
  radius: 1.67
  speed: 0.42
  heading: 1.03
  motion: random_walk
- id: d1
  position: [85.32, 69.3]
  radius: 2.17
  speed: 0.59
  heading: 1.77
- id: d2
  position: [38.43, 71.07]
  radius: 1.33
  speed: 0.39
  heading: 0.67
  motion: random_walk
robots:
- id: allround-0
  position: [39.7, 90.76]
  heading: -2.7
  speed: 1.17
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.62
  operating_cost: 2.5
  detection_range: 6.7
- id: pusher-1
  position: [10.98, 28.45]
  heading: -1.23
  speed: 0.88
  turn_rate: 0.71
  capabilities: [push]
  capacity: 3.7
  operating_cost: 0.92
  detection_range: 7.41
- id: gripper-2
  position: [6.32, 67.46]
  heading: -1.44
  speed: 1.43
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.6
  operating_cost: 0.91
  detection_range: 8.07
- id: gripper-3
  position: [62.42, 27.0]
  heading: 2.12
  speed: 1.08
  capabilities: [grip]
  capacity: 1.45
  operating_cost: 1.16
  detection_range: 7.16
- id: allround-4
  position: [94.5, 30.46]
  heading: 2.63
  speed: 0.9
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.39
  operating_cost: 3.08
  detection_range: 11.47
- id: allround-5
  position: [76.26, 88.85]
  heading: 2.48
  speed: 1.05
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.54
  operating_cost: 2.84
  detection_range: 12.5
- id: lifter-6
  position: [89.31, 2.92]
  heading: -0.92
  speed: 0.7
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 2.01
  detection_range: 13.17
- id: lifter-7
  position: [77.19, 38.25]
  heading: -2.59
  speed: 0.69
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 3.28
  operating_cost: 2.02
  detection_range: 13.93
- id: lifter-8
  position: [92.38, 36.66]
  heading: 0.22
  speed: 0.74
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 4.25
  operating_cost: 2.15
  detection_range: 12.59
parts:
- id: p0
  position: [10.38, 47.62]
  radius: 1.06
  weight: 3.19
  effort: 1.15
  capability: push
- id: p1
  position: [15.08, 67.83]
  radius: 1.26
  weight: 3.94
  effort: 0.6
  capability: push
- id: p2
  position: [52.96, 84.5]
  radius: 1.73
  weight: 1.97
  effort: 1.96
  capability: push
- id: p3
  position: [8.74, 25.17]
  radius: 0.74
  weight: 5.08
  effort: 1.51
  capability: grip
- id: p4
  position: [38.51, 87.53]
  radius: 0.82
  weight: 3.52
  effort: 1.34
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p1, p4]
