name: paper50-28
description: 'generated: graph random, 6 robots, 9 parts, 4 obstacles, 3 moving'
goal:
  position: [36.14, 42.18]
  radius: 7.47
obstacles:
- id: b0
  shape: rect
  min: [51.75, 77.26]
  max: [57.03, 79.84]
- id: c1
  shape: circle
  position: [42.83, 80.36]
  radius: 5.85
- id: c3
  shape: circle
  position: [69.42, 72.81]
  radius: 3.56
- id: b4
  shape: rect
  min: [11.71, 37.04]
  max: [22.48, 48.37]
dynamic_obstacles:
- id: d0
  position: [39.02, 92.39]
  radius: 2.0
  speed: 0.2
  heading: 2.79
  motion: random_walk
- id: d1
  position: [71.63, 96.66]
  radius: 1.01
  speed: 0.69
  heading: -0.72
  motion: random_walk
- id: d2
  position: [48.38, 58.89]
  radius: 1.24
  speed: 0.35
  heading: 1.81
robots:
- id: lifter-0
  position: [26.82, 69.33]
  heading: -2.47
  speed: 0.75
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 4.45
  operating_cost: 2.08
  detection_range: 6.99
- id: allround-1
  position: [30.98, 26.3]
  heading: -1.33
  speed: 0.82
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 2.13
  operating_cost: 3.27
  detection_range: 13.8
- id: pusher-2
  position: [11.05, 29.46]
  heading: -0.43
  speed: 0.97
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.46
  operating_cost: 1.08
  detection_range: 7.76
- id: gripper-3
  position: [42.91, 92.09]
  heading: -2.88
  speed: 1.48
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.88
  detection_range: 6.24
- id: allround-4
  position: [48.97, 41.76]
  heading: 1.0
  speed: 1.1
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.22
  operating_cost: 3.16
  detection_range: 11.93
- id: lifter-5
  position: [93.76, 13.22]
  heading: -1.97
  speed: 0.9
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 5.31
  operating_cost: 1.92
  detection_range: 6.74
parts:
- id: p0
  position: [22.71, 81.63]
  radius: 1.15
  weight: 3.99
  effort: 1.91
  capability: lift
- id: p1
  position: [93.57, 61.09]
  radius: 1.85
  weight: 5.68
  effort: 1.41
  capability: push
- id: p2
  position: [87.1, 41.36]
  radius: 1.06
  weight: 7.85
  effort: 0.6
  capability: push
- id: p3
  position: [58.58, 68.4]
  radius: 0.7
  weight: 1.48
  effort: 1.96
  capability: lift
- id: p4
  position: [8.35, 85.61]
  radius: 0.92
  weight: 1.16
  effort: 1.53
  capability: push
- id: p5
  position: [66.53, 93.17]
  radius: 0.75
  weight: 8.5
  effort: 0.61
  capability: lift
- id: p6
  position: [66.44, 23.11]
  radius: 1.25
  weight: 0.99
  effort: 1.31
  capability: lift
- id: p7
  position: [10.26, 79.75]
  radius: 1.46
  weight: 2.1
  effort: 1.06
  capability: grip
- id: p8
  position: [22.15, 60.09]
  radius: 1.93
  weight: 1.12
  effort: 0.96
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
- [p3, p5]
- [p4, p6]
- [p6, p7]
- [p7, p8]
- [p6, p5]
- [p8, p5]
- [p7, p5]
