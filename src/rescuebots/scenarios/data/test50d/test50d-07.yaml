name: test50d-07
description: 'generated: graph chain, 8 robots, 5 parts, 7 obstacles, 2 moving'
goal:
  position: [57.28, 48.31]
  radius: 6.24
obstacles:
- id: b0
  shape: rect
  min: [54.41, 18.71]
  max: [66.24, 21.08]
- id: c2
  shape: circle
  position: [30.58, 25.99]
  radius: 5.61
- id: b3
  shape: rect
  min: [76.45, 37.73]
  max: [83.01, 45.98]
- id: c4
  shape: circle
  position: [86.16, 50.21]
  radius: 2.37
- id: c5
  shape: circle
  position: [54.03, 87.46]
  radius: 4.16
- id: b6
  shape: rect
  min: [83.8, 28.81]
  max: [86.9, 31.6]
- id: c7
  shape: circle
  position: [62.67, 65.71]
  radius: 5.04
dynamic_obstacles:
- id: d0
  position: [13.35, 45.41]
  radius: 1.77
  speed: 0.65
  heading: -2.42
  motion: random_walk
- id: d1
  position: [30.1, 59.11]
  radius: 1.53
  speed: 0.28
  heading: -0.96
robots:
- id: pusher-0
  position: [13.33, 80.34]
  heading: -2.42
  speed: 1.15
  turn_rate: 0.78
  capabilities: [push]
  capacity: 3.08
  operating_cost: 1.07
  detection_range: 8.18
- id: lifter-1
  position: [86.95, 87.56]
  heading: -0.62
  speed: 0.88
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 4.0
  operating_cost: 2.34
  detection_range: 9.15
- id: lifter-2
  position: [28.7, 2.92]
  heading: -1.8
  speed: 0.81
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 4.89
  operating_cost: 2.18
  detection_range: 8.13
- id: gripper-3
  position: [27.93, 40.75]
  heading: 2.9
  speed: 1.03
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 0.89
  detection_range: 13.49
- id: allround-4
  position: [87.5, 13.54]
  heading: -2.9
  speed: 0.95
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.16
  operating_cost: 2.96
  detection_range: 6.89
- id: lifter-5
  position: [3.57, 30.87]
  heading: -2.68
  speed: 0.68
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 3.89
  operating_cost: 2.0
  detection_range: 13.69
- id: allround-6
  position: [31.88, 97.5]
  heading: 1.06
  speed: 0.82
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 2.71
  operating_cost: 3.21
  detection_range: 6.86
- id: gripper-7
  position: [20.98, 37.45]
  heading: 1.11
  speed: 1.21
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 0.82
  detection_range: 12.82
parts:
- id: p0
  position: [92.47, 25.81]
  radius: 0.7
  weight: 3.5
  effort: 1.41
  capability: lift
- id: p1
  position: [95.46, 66.64]
  radius: 0.58
  weight: 1.64
  effort: 3.94
  capability: grip
- id: p2
  position: [44.25, 97.57]
  radius: 1.3
  weight: 0.64
  effort: 1.51
  capability: grip
- id: p3
  position: [96.57, 94.87]
  radius: 0.58
  weight: 8.67
  effort: 1.33
  capability: push
- id: p4
  position: [28.43, 73.69]
  radius: 1.97
  weight: 8.21
  effort: 1.14
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
