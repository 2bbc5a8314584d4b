name: test50b-32
description: 'generated: graph tree, 9 robots, 4 parts, 6 obstacles, 0 moving'
goal:
  position: [31.28, 41.07]
  radius: 6.71
obstacles:
- id: b0
  shape: rect
  min: [6.68, 18.07]
  max: [14.9, 31.69]
- id: c1
  shape: circle
  position: [52.08, 71.86]
  radius: 2.77
- id: c2
  shape: circle
  position: [18.71, 76.3]
  radius: 2.75
- id: c3
  shape: circle
  position: [91.68, 80.27]
  radius: 3.95
- id: b4
  shape: rect
  min: [20.53, 15.18]
  max: [23.1, 28.08]
- id: b5
  shape: rect
  min: [60.04, 6.26]
  max: [72.71, 10.64]
robots:
- id: allround-0
  position: [4.99, 3.9]
  heading: 1.18
  speed: 0.8
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.59
  operating_cost: 2.73
  detection_range: 11.1
- id: lifter-1
  position: [75.42, 74.55]
  heading: 2.49
  speed: 0.79
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 4.08
  operating_cost: 1.77
  detection_range: 9.95
- id: lifter-2
  position: [67.14, 93.81]
  heading: -1.45
  speed: 0.74
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.16
  operating_cost: 1.81
  detection_range: 6.43
- id: gripper-3
  position: [77.68, 83.48]
  heading: 1.87
  speed: 1.33
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 1.09
  detection_range: 6.73
- id: gripper-4
  position: [58.56, 52.09]
  heading: -1.53
  speed: 1.06
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.46
  operating_cost: 1.1
  detection_range: 11.29
- id: pusher-5
  position: [79.46, 34.42]
  heading: 0.87
  speed: 1.07
  turn_rate: 0.77
  capabilities: [push]
  capacity: 3.79
  operating_cost: 1.03
  detection_range: 6.41
- id: allround-6
  position: [82.39, 70.02]
  heading: -0.16
  speed: 0.99
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.1
  operating_cost: 3.42
  detection_range: 8.35
- id: gripper-7
  position: [60.25, 79.27]
  heading: 0.53
  speed: 1.49
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.93
  operating_cost: 1.07
  detection_range: 11.73
- id: pusher-8
  position: [73.88, 32.15]
  heading: 0.3
  speed: 0.98
  turn_rate: 0.52
  capabilities: [push]
  capacity: 3.2
  operating_cost: 0.99
  detection_range: 9.11
parts:
- id: p0
  position: [25.21, 91.9]
  radius: 1.66
  weight: 2.32
  effort: 1.79
  capability: push
- id: p1
  position: [21.94, 8.85]
  radius: 1.35
  weight: 0.44
  effort: 1.41
  capability: push
- id: p2
  position: [88.11, 8.19]
  radius: 0.62
  weight: 0.6
  effort: 10.53
  capability: grip
- id: p3
  position: [65.56, 20.04]
  radius: 0.67
  weight: 1.33
  effort: 1.97
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
