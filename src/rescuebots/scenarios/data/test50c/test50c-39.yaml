name: test50c-39
description: 'generated: graph star, 7 robots, 8 parts, 1 obstacles, 2 moving'
goal:
  position: [32.14, 38.0]
  radius: 8.0
obstacles:
- id: b1
  shape: rect
  min: [27.27, 57.22]
  max: [35.76, 59.74]
dynamic_obstacles:
- id: d0
  position: [49.85, 34.89]
  radius: 1.77
  speed: 0.37
  heading: -2.64
- id: d1
  position: [13.25, 53.65]
  radius: 1.03
  speed: 0.58
  heading: -1.69
robots:
- id: lifter-0
  position: [70.55, 21.46]
  heading: 2.2
  speed: 0.76
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 5.78
  operating_cost: 1.79
  detection_range: 10.94
- id: gripper-1
  position: [82.97, 33.94]
  heading: 0.03
  speed: 1.08
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.75
  operating_cost: 1.14
  detection_range: 12.55
- id: allround-2
  position: [29.44, 94.37]
  heading: 3.04
  speed: 0.96
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.24
  operating_cost: 2.53
  detection_range: 8.5
- id: pusher-3
  position: [19.14, 64.19]
  heading: -0.54
  speed: 0.81
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.63
  operating_cost: 1.14
  detection_range: 9.43
- id: pusher-4
  position: [20.24, 86.4]
  heading: 0.17
  speed: 0.95
  turn_rate: 0.47
  capabilities: [push]
  capacity: 2.22
  operating_cost: 1.18
  detection_range: 6.96
- id: gripper-5
  position: [18.59, 25.78]
  heading: 0.06
  speed: 1.53
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.07
  operating_cost: 0.91
  detection_range: 7.07
- id: gripper-6
  position: [18.18, 88.35]
  heading: 2.92
  speed: 1.54
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 0.84
  detection_range: 8.64
parts:
- id: p0
  position: [26.71, 15.27]
  radius: 1.63
  weight: 3.11
  effort: 0.55
  capability: grip
- id: p1
  position: [13.57, 6.2]
  radius: 1.03
  weight: 3.23
  effort: 4.83
  capability: lift
- id: p2
  position: [43.65, 60.79]
  radius: 0.88
  weight: 2.44
  effort: 1.49
  capability: push
- id: p3
  position: [62.28, 13.15]
  radius: 0.79
  weight: 2.69
  effort: 5.09
  capability: lift
- id: p4
  position: [71.76, 39.88]
  radius: 1.67
  weight: 3.75
  effort: 0.63
  capability: lift
- id: p5
  position: [82.09, 47.33]
  radius: 0.71
  weight: 1.7
  effort: 6.14
  capability: push
- id: p6
  position: [21.38, 76.77]
  radius: 0.66
  weight: 1.39
  effort: 1.97
  capability: lift
- id: p7
  position: [60.94, 58.25]
  radius: 0.79
  weight: 0.72
  effort: 1.49
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
