name: test50-39
description: 'generated: graph star, 8 robots, 5 parts, 3 obstacles, 2 moving'
goal:
  position: [31.29, 56.77]
  radius: 7.55
obstacles:
- id: b0
  shape: rect
  min: [26.36, 73.79]
  max: [32.12, 77.37]
- id: c1
  shape: circle
  position: [65.2, 14.55]
  radius: 2.88
- id: c2
  shape: circle
  position: [32.34, 23.17]
  radius: 4.23
dynamic_obstacles:
- id: d0
  position: [87.2, 27.59]
  radius: 1.26
  speed: 0.23
  heading: 1.05
- id: d1
  position: [29.4, 92.86]
  radius: 1.72
  speed: 0.46
  heading: 1.58
  motion: random_walk
robots:
- id: allround-0
  position: [2.73, 59.09]
  heading: 1.68
  speed: 0.81
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.72
  operating_cost: 3.09
  detection_range: 12.14
- id: lifter-1
  position: [61.33, 8.69]
  heading: -2.7
  speed: 0.61
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 4.36
  operating_cost: 2.21
  detection_range: 13.89
- id: pusher-2
  position: [21.11, 59.23]
  heading: 0.3
  speed: 1.14
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.26
  operating_cost: 1.1
  detection_range: 10.93
- id: pusher-3
  position: [56.43, 80.25]
  heading: -2.79
  speed: 1.21
  turn_rate: 0.43
  capabilities: [push]
  capacity: 3.96
  operating_cost: 1.2
  detection_range: 13.8
- id: gripper-4
  position: [48.76, 17.82]
  heading: -1.38
  speed: 1.51
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 0.86
  detection_range: 12.32
- id: pusher-5
  position: [43.44, 16.53]
  heading: -0.11
  speed: 1.13
  turn_rate: 0.45
  capabilities: [push]
  capacity: 3.27
  operating_cost: 1.17
  detection_range: 8.29
- id: gripper-6
  position: [13.93, 79.26]
  heading: -0.26
  speed: 1.11
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 1.97
  operating_cost: 0.86
  detection_range: 10.15
- id: pusher-7
  position: [55.86, 67.71]
  heading: -0.67
  speed: 1.15
  turn_rate: 0.49
  capabilities: [push]
  capacity: 2.08
  operating_cost: 0.98
  detection_range: 13.78
parts:
- id: p0
  position: [61.76, 26.38]
  radius: 1.3
  weight: 2.72
  effort: 1.65
  capability: lift
- id: p1
  position: [43.91, 93.24]
  radius: 0.77
  weight: 2.89
  effort: 1.71
  capability: grip
- id: p2
  position: [82.24, 87.84]
  radius: 1.14
  weight: 4.53
  effort: 1.21
  capability: grip
- id: p3
  position: [51.49, 15.62]
  radius: 1.96
  weight: 0.92
  effort: 0.82
  capability: grip
- id: p4
  position: [69.61, 68.51]
  radius: 1.28
  weight: 2.28
  effort: 0.91
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
