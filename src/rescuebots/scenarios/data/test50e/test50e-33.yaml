name: test50e-33
description: 'generated: graph star, 7 robots, 5 parts, 6 obstacles, 3 moving'
goal:
  position: [33.55, 55.25]
  radius: 6.67
obstacles:
- id: u-base
  shape: rect
  min: [47.7, 63.71]
  max: [67.18, 65.21]
- id: u-left
  shape: rect
  min: [46.2, 65.21]
  max: [47.7, 86.19]
- id: u-right
  shape: rect
  min: [67.18, 65.21]
  max: [68.68, 86.19]
- id: b0
  shape: rect
  min: [51.16, 33.98]
  max: [60.8, 44.88]
- id: c1
  shape: circle
  position: [64.31, 38.04]
  radius: 5.29
- id: b2
  shape: rect
  min: [10.51, 86.67]
  max: [24.13, 91.38]
dynamic_obstacles:
- id: d0
  position: [45.1, 90.04]
  radius: 2.07
  speed: 0.47
  heading: 2.81
- id: d1
  position: [55.07, 59.12]
  radius: 2.18
  speed: 0.75
  heading: -2.35
  motion: random_walk
- id: d2
  position: [7.44, 6.17]
  radius: 1.2
  speed: 0.39
  heading: 2.81
robots:
- id: gripper-0
  position: [73.79, 7.1]
  heading: 1.19
  speed: 1.34
  turn_rate: 0.42
  capabilities: [grip]
  capacity: 1.38
  operating_cost: 1.13
  detection_range: 8.59
- id: lifter-1
  position: [17.94, 43.43]
  heading: 1.86
  speed: 0.85
  capabilities: [lift, push]
  capacity: 4.34
  operating_cost: 1.72
  detection_range: 13.78
- id: lifter-2
  position: [63.94, 91.06]
  heading: -0.95
  speed: 0.63
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 2.31
  detection_range: 9.9
- id: lifter-3
  position: [25.85, 43.78]
  heading: -0.08
  speed: 0.72
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 5.25
  operating_cost: 2.24
  detection_range: 10.3
- id: allround-4
  position: [93.02, 71.71]
  heading: 2.57
  speed: 1.13
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.85
  operating_cost: 2.85
  detection_range: 9.23
- id: gripper-5
  position: [12.71, 21.38]
  heading: 2.44
  speed: 1.11
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.81
  operating_cost: 1.12
  detection_range: 8.79
- id: pusher-6
  position: [42.71, 95.88]
  heading: 0.07
  speed: 0.92
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.81
  operating_cost: 1.07
  detection_range: 10.98
parts:
- id: p0
  position: [12.07, 61.7]
  radius: 1.36
  weight: 3.86
  effort: 1.58
  capability: grip
- id: p1
  position: [94.29, 10.99]
  radius: 1.18
  weight: 6.57
  effort: 0.62
  capability: push
- id: p2
  position: [66.88, 53.23]
  radius: 1.37
  weight: 3.05
  effort: 1.14
  capability: lift
- id: p3
  position: [76.38, 85.21]
  radius: 1.46
  weight: 9.11
  effort: 1.77
  capability: lift
- id: p4
  position: [52.81, 52.81]
  radius: 0.67
  weight: 0.58
  effort: 9.66
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
