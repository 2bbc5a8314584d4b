name: test50-04
description: 'generated: graph random, 6 robots, 5 parts, 1 obstacles, 1 moving'
goal:
  position: [55.77, 31.31]
  radius: 6.19
obstacles:
- id: b0
  shape: rect
  min: [30.53, 82.9]
  max: [39.92, 85.16]
dynamic_obstacles:
- id: d0
  position: [77.06, 91.0]
  radius: 1.11
  speed: 0.76
  heading: 0.96
robots:
- id: gripper-0
  position: [45.09, 67.67]
  heading: -2.65
  speed: 1.56
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.49
  operating_cost: 1.05
  detection_range: 6.07
- id: gripper-1
  position: [45.46, 85.4]
  heading: -0.99
  speed: 1.29
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.77
  operating_cost: 1.11
  detection_range: 7.66
- id: pusher-2
  position: [74.32, 61.2]
  heading: 0.86
  speed: 0.8
  turn_rate: 0.79
  capabilities: [push]
  capacity: 2.16
  operating_cost: 1.11
  detection_range: 12.69
- id: lifter-3
  position: [68.54, 42.38]
  heading: -1.29
  speed: 0.88
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.27
  operating_cost: 2.32
  detection_range: 13.38
- id: gripper-4
  position: [81.58, 67.87]
  heading: 2.77
  speed: 1.08
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 1.19
  detection_range: 8.53
- id: allround-5
  position: [53.85, 4.71]
  heading: 0.71
  speed: 1.17
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 2.79
  operating_cost: 3.33
  detection_range: 6.62
parts:
- id: p0
  position: [92.62, 80.86]
  radius: 0.84
  weight: 1.21
  effort: 0.99
  capability: grip
- id: p1
  position: [81.96, 85.41]
  radius: 1.99
  weight: 3.13
  effort: 1.27
  capability: lift
- id: p2
  position: [15.87, 15.26]
  radius: 1.27
  weight: 2.34
  effort: 0.94
  capability: lift
- id: p3
  position: [77.25, 14.13]
  radius: 1.33
  weight: 1.31
  effort: 1.91
  capability: grip
- id: p4
  position: [72.88, 95.46]
  radius: 1.44
  weight: 3.36
  effort: 1.95
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p0, p4]
- [p1, p4]
