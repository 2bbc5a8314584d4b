name: test50b-03
description: 'generated: graph star, 6 robots, 8 parts, 0 obstacles, 1 moving'
goal:
  position: [40.52, 61.23]
  radius: 5.65
dynamic_obstacles:
- id: d0
  position: [25.22, 65.23]
  radius: 2.43
  speed: 0.4
  heading: -2.17
robots:
- id: allround-0
  position: [13.13, 59.87]
  heading: -0.84
  speed: 1.08
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.35
  operating_cost: 3.29
  detection_range: 7.75
- id: lifter-1
  position: [75.22, 19.07]
  heading: 2.46
  speed: 0.95
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 4.96
  operating_cost: 1.94
  detection_range: 9.22
- id: allround-2
  position: [50.57, 56.81]
  heading: 0.94
  speed: 1.07
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 2.42
  operating_cost: 3.02
  detection_range: 7.78
- id: pusher-3
  position: [13.59, 5.58]
  heading: 0.01
  speed: 0.91
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.15
  operating_cost: 1.12
  detection_range: 6.7
- id: pusher-4
  position: [23.02, 14.54]
  heading: -1.12
  speed: 1.21
  turn_rate: 0.6
  capabilities: [push]
  capacity: 2.18
  operating_cost: 1.01
  detection_range: 8.12
- id: gripper-5
  position: [38.68, 56.01]
  heading: 0.64
  speed: 1.32
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.4
  operating_cost: 0.85
  detection_range: 8.99
parts:
- id: p0
  position: [73.44, 42.63]
  radius: 1.32
  weight: 4.41
  effort: 1.18
  capability: lift
- id: p1
  position: [10.02, 75.63]
  radius: 1.88
  weight: 2.94
  effort: 4.29
  capability: lift
- id: p2
  position: [68.65, 70.37]
  radius: 0.99
  weight: 2.06
  effort: 4.4
  capability: push
- id: p3
  position: [25.31, 53.88]
  radius: 1.33
  weight: 0.73
  effort: 1.36
  capability: lift
- id: p4
  position: [69.09, 11.41]
  radius: 1.35
  weight: 2.77
  effort: 1.96
  capability: lift
- id: p5
  position: [25.67, 48.81]
  radius: 1.66
  weight: 3.17
  effort: 0.63
  capability: grip
- id: p6
  position: [69.07, 20.45]
  radius: 0.75
  weight: 2.52
  effort: 3.1
  capability: grip
- id: p7
  position: [81.35, 97.6]
  radius: 1.32
  weight: 2.52
  effort: 1.46
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
