name: test50d-10
description: 'generated: graph random, 7 robots, 4 parts, 2 obstacles, 1 moving'
goal:
  position: [34.26, 67.86]
  radius: 6.96
obstacles:
- id: c0
  shape: circle
  position: [85.9, 79.28]
  radius: 5.67
- id: c1
  shape: circle
  position: [20.18, 8.22]
  radius: 3.99
dynamic_obstacles:
- id: d0
  position: [27.08, 96.08]
  radius: 2.06
  speed: 0.71
  heading: -1.5
  motion: random_walk
robots:
- id: lifter-0
  position: [47.35, 72.53]
  heading: 0.89
  speed: 0.92
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 5.75
  operating_cost: 2.32
  detection_range: 11.37
- id: pusher-1
  position: [17.26, 83.18]
  heading: -0.11
  speed: 0.91
  turn_rate: 0.46
  capabilities: [push]
  capacity: 3.94
  operating_cost: 1.17
  detection_range: 7.8
- id: gripper-2
  position: [73.37, 90.2]
  heading: 0.35
  speed: 1.59
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 1.04
  detection_range: 6.46
- id: pusher-3
  position: [79.34, 32.4]
  heading: -1.63
  speed: 1.18
  turn_rate: 0.65
  capabilities: [push]
  capacity: 3.83
  operating_cost: 0.86
  detection_range: 12.03
- id: allround-4
  position: [13.88, 11.13]
  heading: 1.14
  speed: 0.93
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 3.38
  operating_cost: 3.17
  detection_range: 9.36
- id: allround-5
  position: [33.88, 41.8]
  heading: -0.97
  speed: 1.12
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.65
  operating_cost: 2.6
  detection_range: 9.58
- id: gripper-6
  position: [19.15, 33.76]
  heading: -0.71
  speed: 1.44
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.84
  operating_cost: 0.9
  detection_range: 7.06
parts:
- id: p0
  position: [39.47, 46.36]
  radius: 0.84
  weight: 2.78
  effort: 0.75
  capability: lift
- id: p1
  position: [30.91, 20.08]
  radius: 1.35
  weight: 2.3
  effort: 0.68
  capability: grip
- id: p2
  position: [69.15, 63.16]
  radius: 1.11
  weight: 5.23
  effort: 1.01
  capability: grip
- id: p3
  position: [19.85, 25.98]
  radius: 1.67
  weight: 2.0
  effort: 1.26
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
