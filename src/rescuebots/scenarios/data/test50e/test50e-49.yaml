name: test50e-49
description: 'generated: graph chain, 7 robots, 6 parts, 0 obstacles, 0 moving'
goal:
  position: [45.7, 55.53]
  radius: 6.26
robots:
- id: lifter-0
  position: [64.99, 34.84]
  heading: 2.65
  speed: 0.6
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 3.33
  operating_cost: 2.33
- id: gripper-1
  position: [33.24, 72.54]
  heading: -3.03
  speed: 1.57
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 0.81
  detection_range: 8.16
- id: gripper-2
  position: [73.69, 95.33]
  heading: 0.53
  speed: 1.44
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.77
  operating_cost: 0.92
  detection_range: 9.66
- id: pusher-3
  position: [65.66, 48.76]
  heading: -0.49
  speed: 0.91
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.14
  operating_cost: 0.93
  detection_range: 10.97
- id: allround-4
  position: [58.29, 28.16]
  heading: 1.11
  speed: 1.07
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.79
  operating_cost: 2.56
  detection_range: 9.34
- id: gripper-5
  position: [13.44, 74.71]
  heading: -1.01
  speed: 1.47
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.3
  operating_cost: 0.88
  detection_range: 6.56
- id: gripper-6
  position: [12.97, 27.7]
  heading: -1.5
  speed: 1.29
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 1.01
  detection_range: 8.09
parts:
- id: p0
  position: [5.83, 81.27]
  radius: 0.54
  weight: 5.68
  effort: 1.91
  capability: push
- id: p1
  position: [73.94, 16.32]
  radius: 1.3
  weight: 1.15
  effort: 3.98
  capability: grip
- id: p2
  position: [15.88, 46.26]
  radius: 1.68
  weight: 5.72
  effort: 1.66
  capability: lift
- id: p3
  position: [89.49, 69.98]
  radius: 1.95
  weight: 2.95
  effort: 1.46
  capability: grip
- id: p4
  position: [20.65, 81.92]
  radius: 0.86
  weight: 4.1
  effort: 1.88
  capability: grip
- id: p5
  position: [25.31, 92.5]
  radius: 1.2
  weight: 1.58
  effort: 1.31
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
