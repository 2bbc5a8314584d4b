name: test50c-45
description: 'generated: graph star, 9 robots, 12 parts, 4 obstacles, 3 moving'
goal:
  position: [55.6, 58.99]
  radius: 6.82
obstacles:
- id: c0
  shape: circle
  position: [24.45, 85.07]
  radius: 5.58
- id: c1
  shape: circle
  position: [50.22, 83.1]
  radius: 2.61
- id: c2
  shape: circle
  position: [88.55, 89.93]
  radius: 2.88
- id: b3
  shape: rect
  min: [24.09, 88.34]
  max: [29.61, 91.84]
dynamic_obstacles:
- id: d0
  position: [25.66, 52.38]
  radius: 1.92
  speed: 0.31
  heading: -3.06
  motion: random_walk
- id: d1
  position: [72.77, 59.33]
  radius: 1.08
  speed: 0.24
  heading: 0.14
  motion: random_walk
- id: d2
  position: [64.89, 11.16]
  radius: 1.47
  speed: 0.35
  heading: -1.32
robots:
- id: gripper-0
  position: [44.21, 78.92]
  heading: 1.34
  speed: 1.6
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.0
  detection_range: 13.34
- id: lifter-1
  position: [75.3, 9.72]
  heading: -3.09
  speed: 0.63
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.43
  operating_cost: 1.67
  detection_range: 6.27
- id: pusher-2
  position: [36.48, 23.34]
  heading: 1.65
  speed: 1.06
  turn_rate: 0.65
  capabilities: [push]
  capacity: 3.96
  operating_cost: 0.87
  detection_range: 12.33
- id: gripper-3
  position: [4.71, 7.67]
  heading: -2.8
  speed: 1.42
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 1.05
  detection_range: 11.82
- id: gripper-4
  position: [95.53, 33.16]
  heading: -0.25
  speed: 1.58
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 0.94
  detection_range: 8.95
- id: pusher-5
  position: [63.04, 34.54]
  heading: -0.37
  speed: 1.28
  turn_rate: 0.52
  capabilities: [push]
  capacity: 2.72
  operating_cost: 0.89
  detection_range: 9.23
- id: lifter-6
  position: [11.63, 67.23]
  heading: -0.38
  speed: 0.61
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 4.02
  operating_cost: 2.27
  detection_range: 13.01
- id: allround-7
  position: [71.07, 95.49]
  heading: -3.11
  speed: 0.99
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.74
  operating_cost: 2.92
  detection_range: 10.64
- id: allround-8
  position: [64.26, 84.32]
  heading: -0.55
  speed: 0.81
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.38
  operating_cost: 2.86
  detection_range: 7.32
parts:
- id: p0
  position: [70.0, 50.47]
  radius: 0.83
  weight: 4.34
  effort: 1.98
  capability: grip
- id: p1
  position: [40.39, 64.96]
  radius: 1.74
  weight: 3.81
  effort: 0.56
  capability: lift
- id: p2
  position: [36.93, 56.82]
  radius: 0.72
  weight: 4.69
  effort: 1.68
  capability: grip
- id: p3
  position: [87.23, 6.81]
  radius: 0.74
  weight: 4.27
  effort: 1.65
  capability: push
- id: p4
  position: [69.64, 61.81]
  radius: 0.76
  weight: 3.82
  effort: 0.96
  capability: grip
- id: p5
  position: [84.97, 4.33]
  radius: 1.8
  weight: 1.09
  effort: 1.59
  capability: grip
- id: p6
  position: [59.77, 72.77]
  radius: 1.93
  weight: 2.21
  effort: 0.66
  capability: push
- id: p7
  position: [8.49, 40.51]
  radius: 1.74
  weight: 1.65
  effort: 1.7
  capability: lift
- id: p8
  position: [64.58, 40.49]
  radius: 1.09
  weight: 0.75
  effort: 1.74
  capability: grip
- id: p9
  position: [67.43, 74.45]
  radius: 1.53
  weight: 6.91
  effort: 1.6
  capability: push
- id: p10
  position: [39.91, 32.32]
  radius: 1.63
  weight: 1.67
  effort: 1.82
  capability: push
- id: p11
  position: [22.59, 96.05]
  radius: 1.66
  weight: 3.15
  effort: 1.85
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
- [p0, p11]
