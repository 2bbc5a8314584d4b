name: test50b-14
description: 'generated: graph tree, 5 robots, 8 parts, 0 obstacles, 1 moving'
goal:
  position: [40.52, 67.34]
  radius: 7.75
dynamic_obstacles:
- id: d0
  position: [88.77, 76.63]
  radius: 2.44
  speed: 0.44
  heading: -2.86
  motion: random_walk
robots:
- id: allround-0
  position: [49.24, 50.54]
  heading: 0.51
  speed: 0.99
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.67
  operating_cost: 2.67
  detection_range: 6.41
- id: pusher-1
  position: [95.71, 24.18]
  heading: 0.8
  speed: 1.14
  turn_rate: 0.68
  capabilities: [push]
  capacity: 3.47
  operating_cost: 0.88
  detection_range: 9.69
- id: lifter-2
  position: [51.34, 83.38]
  heading: -2.65
  speed: 0.74
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 5.52
  operating_cost: 1.7
  detection_range: 9.3
- id: gripper-3
  position: [79.59, 73.84]
  heading: 0.25
  speed: 1.02
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.01
  operating_cost: 0.87
- id: pusher-4
  position: [8.73, 90.53]
  heading: 1.19
  speed: 1.18
  turn_rate: 0.76
  capabilities: [push]
  capacity: 2.38
  operating_cost: 1.1
  detection_range: 12.18
parts:
- id: p0
  position: [80.34, 40.92]
  radius: 1.39
  weight: 0.31
  effort: 1.93
  capability: lift
- id: p1
  position: [8.84, 60.21]
  radius: 1.11
  weight: 0.58
  effort: 1.71
  capability: grip
- id: p2
  position: [19.05, 37.67]
  radius: 1.42
  weight: 5.48
  effort: 1.62
  capability: lift
- id: p3
  position: [73.1, 80.45]
  radius: 1.96
  weight: 1.09
  effort: 0.99
  capability: push
- id: p4
  position: [47.37, 46.55]
  radius: 1.47
  effort: 0.6
  capability: lift
- id: p5
  position: [33.27, 84.54]
  radius: 0.55
  weight: 0.5
  effort: 1.52
  capability: grip
- id: p6
  position: [31.65, 49.98]
  radius: 0.6
  weight: 7.6
  effort: 0.97
  capability: lift
- id: p7
  position: [8.94, 41.5]
  radius: 1.74
  weight: 1.11
  effort: 1.63
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p0, p4]
- [p1, p5]
- [p3, p6]
- [p2, p7]
