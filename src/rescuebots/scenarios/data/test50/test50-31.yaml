name: test50-31
description: 'generated: graph chain, 8 robots, 12 parts, 4 obstacles, 3 moving'
goal:
  position: [57.56, 51.68]
  radius: 7.52
obstacles:
- id: u-base
  shape: rect
  min: [10.87, 37.22]
  max: [31.03, 38.72]
- id: u-left
  shape: rect
  min: [9.37, 17.06]
  max: [10.87, 38.72]
- id: u-right
  shape: rect
  min: [31.03, 17.06]
  max: [32.53, 38.72]
- id: c0
  shape: circle
  position: [57.2, 87.48]
  radius: 4.33
dynamic_obstacles:
- id: d0
  position: [73.72, 60.41]
  radius: 1.63
  speed: 0.53
  heading: -0.3
  motion: random_walk
- id: d1
  position: [67.09, 97.25]
  radius: 1.34
  speed: 0.31
  heading: -2.69
  motion: random_walk
- id: d2
  position: [81.76, 22.5]
  radius: 1.56
  speed: 0.37
  heading: -0.23
  motion: random_walk
robots:
- id: lifter-0
  position: [28.99, 85.67]
  heading: -2.74
  speed: 0.95
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 3.98
  operating_cost: 2.23
  detection_range: 7.68
- id: pusher-1
  position: [46.75, 23.35]
  heading: 1.88
  speed: 1.17
  turn_rate: 0.39
  capabilities: [push]
  capacity: 2.45
  operating_cost: 0.99
  detection_range: 13.99
- id: allround-2
  position: [24.39, 27.36]
  heading: -1.47
  speed: 0.94
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 2.52
  operating_cost: 2.93
  detection_range: 11.09
- id: allround-3
  position: [57.61, 75.13]
  heading: -3.04
  speed: 0.8
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.39
  operating_cost: 2.48
  detection_range: 6.02
- id: lifter-4
  position: [63.11, 27.29]
  heading: 1.12
  speed: 0.78
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 5.78
  operating_cost: 1.92
  detection_range: 7.33
- id: pusher-5
  position: [33.7, 79.68]
  heading: 2.99
  speed: 1.26
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.35
  operating_cost: 1.03
  detection_range: 11.84
- id: pusher-6
  position: [55.04, 28.98]
  heading: -0.23
  speed: 1.21
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.04
  operating_cost: 1.08
  detection_range: 10.58
- id: gripper-7
  position: [93.88, 88.67]
  heading: -2.3
  speed: 1.48
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.88
  operating_cost: 0.83
  detection_range: 10.55
parts:
- id: p0
  position: [35.02, 13.99]
  radius: 1.04
  weight: 1.11
  effort: 0.59
  capability: grip
- id: p1
  position: [74.01, 27.13]
  radius: 1.67
  weight: 5.42
  effort: 1.96
  capability: lift
- id: p2
  position: [82.57, 17.37]
  radius: 1.94
  weight: 0.47
  effort: 1.19
  capability: push
- id: p3
  position: [50.81, 13.79]
  radius: 1.17
  weight: 4.52
  effort: 0.66
  capability: lift
- id: p4
  position: [9.07, 67.67]
  radius: 0.7
  weight: 5.55
  effort: 1.63
  capability: grip
- id: p5
  position: [7.9, 3.92]
  radius: 1.58
  weight: 3.22
  effort: 1.62
  capability: lift
- id: p6
  position: [33.44, 66.84]
  radius: 1.21
  weight: 1.21
  effort: 0.53
  capability: lift
- id: p7
  position: [73.5, 41.93]
  radius: 1.59
  weight: 2.43
  effort: 5.33
  capability: push
- id: p8
  position: [79.84, 61.47]
  radius: 1.7
  weight: 6.38
  effort: 0.77
  capability: lift
- id: p9
  position: [67.46, 24.22]
  radius: 1.07
  weight: 7.3
  effort: 1.49
  capability: lift
- id: p10
  position: [32.62, 10.67]
  radius: 1.35
  weight: 3.94
  effort: 0.71
  capability: lift
- id: p11
  position: [17.92, 46.7]
  radius: 1.37
  weight: 0.99
  effort: 0.93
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
