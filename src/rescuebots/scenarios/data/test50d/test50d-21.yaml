name: test50d-21
description: 'generated: graph star, 9 robots, 10 parts, 5 obstacles, 1 moving'
goal:
  position: [45.29, 53.44]
  radius: 5.85
obstacles:
- id: c0
  shape: circle
  position: [82.88, 46.01]
  radius: 2.43
- id: b1
  shape: rect
  min: [72.51, 5.62]
  max: [75.63, 17.32]
- id: c2
  shape: circle
  position: [89.53, 30.05]
  radius: 2.51
- id: c3
  shape: circle
  position: [54.03, 21.77]
  radius: 4.99
- id: b6
  shape: rect
  min: [58.45, 32.71]
  max: [68.82, 39.89]
dynamic_obstacles:
- id: d0
  position: [72.49, 78.61]
  radius: 1.99
  speed: 0.31
  heading: 2.58
  motion: random_walk
robots:
- id: lifter-0
  position: [14.6, 84.99]
  heading: 0.82
  speed: 0.89
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 3.92
  operating_cost: 2.35
  detection_range: 12.18
- id: lifter-1
  position: [20.76, 5.7]
  heading: -2.68
  speed: 0.6
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 4.26
  operating_cost: 1.84
  detection_range: 12.69
- id: lifter-2
  position: [16.35, 63.6]
  heading: -2.03
  speed: 0.92
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 3.1
  operating_cost: 2.01
  detection_range: 10.96
- id: gripper-3
  position: [52.51, 2.56]
  heading: -0.26
  speed: 1.1
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.09
  operating_cost: 0.96
  detection_range: 7.11
- id: allround-4
  position: [61.86, 56.02]
  heading: -0.73
  speed: 0.88
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.86
  detection_range: 11.76
- id: pusher-5
  position: [39.63, 24.06]
  heading: 1.69
  speed: 1.21
  turn_rate: 0.42
  capabilities: [push]
  capacity: 2.25
  operating_cost: 1.01
  detection_range: 12.24
- id: lifter-6
  position: [9.59, 61.0]
  heading: -0.6
  speed: 0.99
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 4.52
  operating_cost: 1.73
  detection_range: 8.94
- id: allround-7
  position: [13.76, 96.38]
  heading: -0.24
  speed: 1.09
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 3.38
  operating_cost: 2.62
  detection_range: 7.88
- id: pusher-8
  position: [42.33, 61.88]
  heading: 0.36
  speed: 0.94
  turn_rate: 0.66
  capabilities: [push]
  capacity: 3.15
  operating_cost: 0.95
  detection_range: 11.02
parts:
- id: p0
  position: [34.86, 10.63]
  radius: 1.53
  weight: 0.86
  effort: 1.18
  capability: lift
- id: p1
  position: [15.69, 67.85]
  radius: 1.75
  weight: 4.78
  effort: 1.5
  capability: lift
- id: p2
  position: [61.17, 45.41]
  radius: 0.85
  weight: 0.7
  effort: 1.79
  capability: lift
- id: p3
  position: [58.31, 9.71]
  radius: 1.1
  weight: 5.26
  effort: 0.66
  capability: grip
- id: p4
  position: [87.24, 67.6]
  radius: 1.54
  weight: 3.89
  effort: 3.23
  capability: push
- id: p5
  position: [24.73, 56.17]
  radius: 1.4
  weight: 3.51
  effort: 1.2
  capability: push
- id: p6
  position: [81.32, 92.27]
  radius: 1.98
  weight: 1.78
  effort: 0.95
  capability: lift
- id: p7
  position: [63.1, 70.26]
  radius: 0.83
  weight: 1.69
  effort: 0.61
  capability: lift
- id: p8
  position: [73.64, 37.07]
  radius: 1.69
  weight: 0.44
  effort: 1.14
  capability: push
- id: p9
  position: [9.64, 90.77]
  radius: 1.32
  weight: 2.07
  effort: 0.54
  capability: grip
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
