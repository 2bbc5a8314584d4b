name: test50b-37
description: 'generated: graph chain, 5 robots, 12 parts, 1 obstacles, 2 moving'
goal:
  position: [45.07, 61.85]
  radius: 5.24
obstacles:
- id: c0
  shape: circle
  position: [96.32, 34.83]
  radius: 3.33
dynamic_obstacles:
- id: d0
  position: [40.67, 80.35]
  radius: 1.05
  speed: 0.53
  heading: 2.99
- id: d1
  position: [15.67, 33.19]
  radius: 1.42
  speed: 0.66
  heading: -2.81
robots:
- id: gripper-0
  position: [96.83, 72.11]
  heading: -1.3
  speed: 1.5
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.38
  operating_cost: 0.88
  detection_range: 8.65
- id: lifter-1
  position: [30.89, 66.0]
  heading: -0.15
  speed: 0.8
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 5.65
  operating_cost: 1.67
  detection_range: 9.62
- id: pusher-2
  position: [26.03, 7.8]
  heading: -2.86
  speed: 1.29
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.2
  operating_cost: 0.97
  detection_range: 9.03
- id: allround-3
  position: [83.82, 28.18]
  heading: -2.85
  speed: 0.93
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 2.72
  detection_range: 10.87
- id: gripper-4
  position: [6.54, 53.02]
  heading: -2.1
  speed: 1.21
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.46
  operating_cost: 1.02
  detection_range: 8.68
parts:
- id: p0
  position: [66.49, 87.81]
  radius: 1.31
  weight: 2.65
  effort: 1.13
  capability: grip
- id: p1
  position: [91.31, 77.45]
  radius: 0.83
  weight: 1.84
  effort: 1.53
  capability: push
- id: p2
  position: [70.4, 84.38]
  radius: 0.67
  weight: 1.24
  effort: 1.7
  capability: grip
- id: p3
  position: [11.78, 63.92]
  radius: 1.35
  weight: 1.42
  effort: 1.69
  capability: grip
- id: p4
  position: [17.63, 4.4]
  radius: 1.64
  weight: 0.61
  effort: 1.23
  capability: grip
- id: p5
  position: [62.27, 24.27]
  radius: 1.49
  weight: 7.29
  effort: 1.68
  capability: lift
- id: p6
  position: [59.11, 56.56]
  radius: 1.14
  weight: 2.1
  effort: 0.52
  capability: grip
- id: p7
  position: [9.4, 95.51]
  radius: 1.04
  weight: 4.51
  effort: 0.81
  capability: lift
- id: p8
  position: [15.07, 63.66]
  radius: 1.22
  weight: 1.97
  effort: 1.81
  capability: push
- id: p9
  position: [76.05, 58.17]
  radius: 1.58
  weight: 4.54
  effort: 1.16
  capability: grip
- id: p10
  position: [83.09, 9.75]
  radius: 1.03
  weight: 1.06
  effort: 0.88
  capability: lift
- id: p11
  position: [68.0, 62.89]
  radius: 0.52
  weight: 1.9
  effort: 0.75
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
- [p9, p10]
- [p10, p11]
