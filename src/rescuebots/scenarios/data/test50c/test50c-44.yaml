name: test50c-44
description: 'generated: graph tree, 10 robots, 5 parts, 7 obstacles, 1 moving'
goal:
  position: [69.98, 68.55]
  radius: 5.48
obstacles:
- id: b0
  shape: rect
  min: [58.17, 14.27]
  max: [62.52, 18.97]
- id: c1
  shape: circle
  position: [44.74, 85.86]
  radius: 5.53
- id: b3
  shape: rect
  min: [41.7, 86.47]
  max: [47.09, 89.01]
- id: c4
  shape: circle
  position: [77.55, 82.27]
  radius: 5.99
- id: c5
  shape: circle
  position: [44.11, 89.78]
  radius: 2.96
- id: c6
  shape: circle
  position: [54.11, 40.23]
  radius: 2.27
- id: c7
  shape: circle
  position: [78.2, 93.87]
  radius: 4.08
dynamic_obstacles:
- id: d0
  position: [6.86, 6.12]
  radius: 2.09
  speed: 0.38
  heading: 1.61
robots:
- id: lifter-0
  position: [41.66, 12.74]
  heading: -2.01
  speed: 0.68
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 3.32
  operating_cost: 2.18
  detection_range: 11.58
- id: lifter-1
  position: [42.59, 65.82]
  heading: -2.2
  speed: 0.89
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 3.16
  operating_cost: 2.24
  detection_range: 12.46
- id: allround-2
  position: [5.8, 39.74]
  heading: 0.09
  speed: 0.88
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 2.77
  detection_range: 12.8
- id: gripper-3
  position: [68.62, 3.81]
  heading: 0.74
  speed: 1.11
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.81
  operating_cost: 0.89
  detection_range: 13.98
- id: allround-4
  position: [36.73, 76.79]
  heading: -1.14
  speed: 0.81
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.68
  operating_cost: 2.96
  detection_range: 7.44
- id: allround-5
  position: [17.89, 67.8]
  heading: -2.89
  speed: 1.09
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 3.16
  operating_cost: 2.56
  detection_range: 13.84
- id: lifter-6
  position: [17.65, 28.93]
  heading: 2.88
  speed: 0.72
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.34
  operating_cost: 1.64
  detection_range: 12.21
- id: gripper-7
  position: [79.34, 70.4]
  heading: 0.45
  speed: 1.48
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.21
  operating_cost: 1.07
  detection_range: 13.68
- id: pusher-8
  position: [2.87, 91.97]
  heading: -0.35
  speed: 1.18
  turn_rate: 0.69
  capabilities: [push]
  capacity: 3.02
  operating_cost: 1.14
  detection_range: 7.37
- id: pusher-9
  position: [45.21, 42.5]
  heading: 2.5
  turn_rate: 0.76
  capabilities: [push]
  capacity: 2.51
  operating_cost: 0.95
  detection_range: 10.26
parts:
- id: p0
  position: [89.44, 70.77]
  radius: 0.51
  weight: 2.25
  effort: 1.79
  capability: grip
- id: p1
  position: [4.48, 73.19]
  radius: 1.61
  weight: 0.66
  effort: 17.69
  capability: push
- id: p2
  position: [17.78, 63.18]
  radius: 0.96
  weight: 2.32
  effort: 0.97
  capability: lift
- id: p3
  position: [16.08, 22.03]
  radius: 0.86
  weight: 3.29
  effort: 1.49
  capability: grip
- id: p4
  position: [35.75, 6.78]
  radius: 1.3
  weight: 6.12
  effort: 0.54
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p0, p4]
