name: test50c-34
description: 'generated: graph random, 5 robots, 4 parts, 4 obstacles, 0 moving'
goal:
  position: [58.27, 37.99]
  radius: 7.03
obstacles:
- id: c1
  shape: circle
  position: [72.22, 54.6]
  radius: 5.69
- id: b2
  shape: rect
  min: [26.99, 59.9]
  max: [35.54, 73.09]
- id: b3
  shape: rect
  min: [21.89, 90.89]
  max: [32.18, 98.97]
- id: b4
  shape: rect
  min: [26.81, 74.16]
  max: [38.56, 78.35]
robots:
- id: allround-0
  position: [45.87, 44.47]
  heading: -2.98
  speed: 1.1
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.05
  operating_cost: 2.76
  detection_range: 9.5
- id: lifter-1
  position: [19.67, 21.69]
  heading: 1.08
  speed: 0.93
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 5.18
  operating_cost: 2.35
  detection_range: 9.17
- id: pusher-2
  position: [90.15, 95.92]
  heading: 1.17
  speed: 1.19
  turn_rate: 0.41
  capabilities: [push]
  capacity: 3.52
  operating_cost: 1.07
  detection_range: 8.15
- id: gripper-3
  position: [89.95, 72.36]
  heading: -1.89
  speed: 1.53
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.49
  operating_cost: 1.11
  detection_range: 8.43
- id: allround-4
  position: [30.59, 7.62]
  heading: 1.73
  speed: 0.98
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.63
  operating_cost: 3.25
  detection_range: 12.89
parts:
- id: p0
  position: [58.88, 65.86]
  radius: 1.06
  weight: 5.39
  effort: 1.84
  capability: push
- id: p1
  position: [14.85, 22.08]
  radius: 0.52
  weight: 5.54
  effort: 0.65
  capability: lift
- id: p2
  position: [77.05, 87.42]
  radius: 1.4
  weight: 4.73
  effort: 0.7
  capability: push
- id: p3
  position: [86.14, 40.16]
  radius: 0.58
  weight: 6.37
  effort: 1.1
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
