name: test50-22
description: 'generated: graph random, 10 robots, 5 parts, 0 obstacles, 1 moving'
goal:
  position: [35.98, 62.35]
  radius: 5.75
dynamic_obstacles:
- id: d0
  position: [69.17, 26.95]
  radius: 1.4
  speed: 0.52
  heading: -2.63
  motion: random_walk
robots:
- id: allround-0
  position: [97.17, 37.11]
  heading: -0.25
  speed: 1.11
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 3.09
  detection_range: 11.82
- id: pusher-1
  position: [62.56, 23.3]
  heading: -1.19
  speed: 1.08
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.21
  operating_cost: 0.89
  detection_range: 6.72
- id: pusher-2
  position: [26.89, 90.08]
  heading: -1.16
  speed: 1.02
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.64
  operating_cost: 1.14
  detection_range: 6.76
- id: gripper-3
  position: [67.57, 78.79]
  heading: 1.55
  speed: 1.21
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.39
  operating_cost: 0.83
  detection_range: 13.93
- id: lifter-4
  position: [41.16, 39.76]
  heading: -1.24
  speed: 0.69
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 3.49
  operating_cost: 2.01
  detection_range: 8.55
- id: gripper-5
  position: [54.49, 14.7]
  heading: 0.93
  speed: 1.18
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.11
  operating_cost: 1.07
  detection_range: 6.03
- id: allround-6
  position: [5.3, 89.31]
  heading: 0.28
  speed: 0.8
  turn_rate: 0.42
  capabilities: [push, grip, lift]
  capacity: 2.26
  operating_cost: 3.23
  detection_range: 7.06
- id: gripper-7
  position: [64.52, 86.42]
  heading: 0.21
  speed: 1.12
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 0.94
  detection_range: 8.25
- id: allround-8
  position: [15.71, 1.67]
  heading: -1.69
  speed: 0.96
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 2.14
  operating_cost: 2.58
  detection_range: 11.95
- id: lifter-9
  position: [70.51, 97.93]
  heading: -1.3
  speed: 0.73
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 4.68
  operating_cost: 2.01
  detection_range: 12.56
parts:
- id: p0
  position: [96.8, 6.18]
  radius: 1.18
  weight: 2.48
  effort: 2.67
  capability: grip
- id: p1
  position: [18.63, 46.58]
  radius: 0.58
  weight: 2.75
  effort: 0.78
  capability: lift
- id: p2
  position: [41.08, 49.37]
  radius: 1.42
  weight: 2.84
  effort: 0.65
  capability: grip
- id: p3
  position: [80.24, 50.2]
  radius: 1.95
  weight: 2.55
  effort: 3.97
  capability: lift
- id: p4
  position: [50.07, 82.59]
  radius: 0.79
  weight: 3.04
  effort: 2.66
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p0, p4]
- [p3, p2]
