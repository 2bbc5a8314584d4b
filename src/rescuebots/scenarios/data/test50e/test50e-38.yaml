name: test50e-38
description: 'generated: graph tree, 8 robots, 11 parts, 4 obstacles, 0 moving'
goal:
  position: [62.84, 35.33]
  radius: 7.15
obstacles:
- id: c1
  shape: circle
  position: [81.55, 89.86]
  radius: 5.46
- id: c2
  shape: circle
  position: [88.87, 52.76]
  radius: 5.98
- id: c3
  shape: circle
  position: [49.7, 50.04]
  radius: 3.3
- id: b4
  shape: rect
  min: [83.71, 80.76]
  max: [96.15, 84.3]
robots:
- id: pusher-0
  position: [34.75, 60.06]
  heading: 1.8
  speed: 1.11
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.48
  operating_cost: 1.03
  detection_range: 7.74
- id: lifter-1
  position: [22.37, 38.53]
  heading: -2.98
  speed: 0.81
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.28
  operating_cost: 2.14
  detection_range: 7.12
- id: gripper-2
  position: [57.58, 10.49]
  heading: 2.15
  speed: 1.51
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 1.02
  detection_range: 8.2
- id: lifter-3
  position: [53.94, 89.53]
  heading: -1.74
  speed: 0.91
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.27
  operating_cost: 1.71
  detection_range: 7.58
- id: gripper-4
  position: [32.1, 4.43]
  heading: 1.58
  speed: 1.43
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.57
  operating_cost: 1.12
  detection_range: 10.35
- id: allround-5
  position: [77.94, 10.25]
  heading: 2.31
  speed: 0.9
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 3.01
  operating_cost: 3.6
  detection_range: 13.98
- id: pusher-6
  position: [12.05, 84.97]
  heading: 1.75
  speed: 1.23
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.57
  operating_cost: 0.88
  detection_range: 10.09
- id: gripper-7
  position: [36.08, 85.75]
  heading: 2.33
  speed: 1.06
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 1.16
  detection_range: 11.78
parts:
- id: p0
  position: [32.15, 55.89]
  radius: 1.72
  weight: 3.9
  effort: 2.0
  capability: grip
- id: p1
  position: [3.89, 33.62]
  radius: 0.64
  weight: 2.02
  effort: 0.56
  capability: grip
- id: p2
  position: [65.67, 90.19]
  radius: 0.91
  weight: 3.44
  effort: 0.57
  capability: lift
- id: p3
  position: [1.74, 79.01]
  radius: 0.67
  weight: 8.75
  effort: 1.16
  capability: push
- id: p4
  position: [62.07, 76.23]
  radius: 1.7
  weight: 7.99
  effort: 1.47
  capability: lift
- id: p5
  position: [44.22, 44.3]
  radius: 1.06
  weight: 2.16
  effort: 6.52
  capability: push
- id: p6
  position: [66.95, 63.6]
  radius: 1.22
  weight: 4.03
  effort: 1.69
  capability: lift
- id: p7
  position: [76.85, 55.73]
  radius: 1.9
  weight: 1.63
  effort: 1.34
  capability: lift
- id: p8
  position: [72.31, 87.88]
  radius: 0.83
  weight: 9.19
  effort: 1.98
  capability: push
- id: p9
  position: [25.3, 14.47]
  radius: 0.69
  weight: 0.4
  effort: 1.66
  capability: grip
- id: p10
  position: [79.92, 17.23]
  radius: 1.75
  weight: 6.09
  effort: 0.54
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p2, p4]
- [p3, p5]
- [p2, p6]
- [p5, p7]
- [p5, p8]
- [p8, p9]
- [p3, p10]
