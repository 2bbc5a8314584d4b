name: test50c-32
description: 'generated: graph tree, 5 robots, 6 parts, 0 obstacles, 2 moving'
goal:
  position: [50.5, 40.35]
  radius: 7.0
dynamic_obstacles:
- id: d0
  position: [23.58, 65.19]
  radius: 2.33
  speed: 0.23
  heading: -0.34
- id: d1
  position: [93.82, 8.29]
  radius: 1.69
  speed: 0.51
  heading: 1.4
  motion: random_walk
robots:
- id: pusher-0
  position: [16.77, 49.22]
  heading: 1.28
  speed: 1.04
  turn_rate: 0.37
  capabilities: [push]
  capacity: 2.12
  operating_cost: 1.04
  detection_range: 10.48
- id: allround-1
  position: [96.09, 20.5]
  heading: 3.12
  speed: 1.11
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.96
  operating_cost: 2.6
  detection_range: 7.74
- id: pusher-2
  position: [1.61, 76.13]
  heading: -1.9
  speed: 1.04
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.53
  operating_cost: 0.96
  detection_range: 13.73
- id: gripper-3
  position: [67.69, 74.99]
  heading: -2.52
  speed: 1.02
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 1.01
  detection_range: 11.61
- id: lifter-4
  position: [27.57, 1.92]
  heading: 0.28
  speed: 0.75
  turn_rate: 0.49
  capabilities: [lift, push]
  capacity: 5.49
  operating_cost: 1.73
  detection_range: 9.0
parts:
- id: p0
  position: [9.39, 67.08]
  radius: 1.2
  weight: 4.08
  effort: 0.56
  capability: grip
- id: p1
  position: [14.13, 36.99]
  radius: 1.78
  weight: 2.52
  effort: 1.99
  capability: push
- id: p2
  position: [75.43, 28.97]
  radius: 1.9
  weight: 6.14
  effort: 2.05
  capability: lift
- id: p3
  position: [91.85, 89.23]
  radius: 0.75
  weight: 3.34
  effort: 1.15
  capability: grip
- id: p4
  position: [70.33, 80.99]
  radius: 1.68
  weight: 1.48
  effort: 1.17
  capability: grip
- id: p5
  position: [57.78, 7.36]
  radius: 0.88
  weight: 1.27
  effort: 1.99
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p2, p4]
- [p2, p5]
