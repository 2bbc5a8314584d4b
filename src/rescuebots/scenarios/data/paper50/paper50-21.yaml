name: paper50-21
description: 'generated: graph star, 7 robots, 6 parts, 10 obstacles, 2 moving'
goal:
  position: [54.82, 51.78]
  radius: 7.3
obstacles:
- id: c0
  shape: circle
  position: [78.84, 48.21]
  radius: 4.81
- id: b1
  shape: rect
  min: [19.3, 80.15]
  max: [27.28, 85.72]
- id: b2
  shape: rect
  min: [84.37, 80.5]
  max: [97.7, 86.24]
- id: c3
  shape: circle
  position: [68.35, 37.26]
  radius: 5.99
- id: b4
  shape: rect
  min: [13.36, 63.1]
  max: [16.63, 65.77]
- id: c5
  shape: circle
  position: [21.88, 33.85]
  radius: 2.13
- id: c6
  shape: circle
  position: [43.01, 88.89]
  radius: 4.3
- id: b7
  shape: rect
  min: [42.53, 19.57]
  max: [56.3, 32.87]
- id: c8
  shape: circle
  position: [29.52, 27.03]
  radius: 5.05
- id: b9
  shape: rect
  min: [77.7, 41.05]
  max: [88.43, 48.61]
dynamic_obstacles:
- id: d0
  position: [44.38, 46.19]
  radius: 1.64
  speed: 0.68
  heading: -1.0
  motion: random_walk
- id: d1
  position: [47.94, 63.97]
  radius: 1.24
  speed: 0.23
  heading: 0.88
  motion: random_walk
robots:
- id: gripper-0
  position: [60.54, 3.89]
  heading: -2.87
  speed: 1.19
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.7
  operating_cost: 1.1
  detection_range: 9.63
- id: pusher-1
  position: [88.2, 18.71]
  heading: 1.16
  speed: 1.14
  turn_rate: 0.4
  capabilities: [push]
  capacity: 2.59
  operating_cost: 1.19
  detection_range: 10.6
- id: pusher-2
  position: [5.62, 2.92]
  heading: 0.09
  speed: 1.03
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.62
  operating_cost: 0.83
  detection_range: 12.66
- id: lifter-3
  position: [58.83, 61.39]
  heading: -1.1
  speed: 0.85
  turn_rate: 0.49
  capabilities: [lift, push]
  capacity: 5.99
  operating_cost: 2.02
  detection_range: 7.45
- id: allround-4
  position: [87.16, 10.41]
  heading: 3.13
  speed: 0.81
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 3.1
  operating_cost: 3.24
  detection_range: 6.7
- id: gripper-5
  position: [47.51, 6.03]
  heading: 2.17
  speed: 1.41
  turn_rate: 0.53
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.0
  detection_range: 6.55
- id: lifter-6
  position: [64.87, 72.36]
  heading: -3.0
  speed: 0.71
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 3.29
  operating_cost: 2.15
  detection_range: 13.8
parts:
- id: p0
  position: [76.98, 18.33]
  radius: 0.76
  weight: 2.25
  effort: 0.59
  capability: grip
- id: p1
  position: [4.25, 27.57]
  radius: 1.89
  weight: 2.03
  effort: 1.56
  capability: lift
- id: p2
  position: [13.61, 53.49]
  radius: 1.79
  weight: 0.31
  effort: 1.02
  capability: lift
- id: p3
  position: [75.18, 87.55]
  radius: 1.57
  weight: 3.36
  effort: 1.7
  capability: lift
- id: p4
  position: [74.55, 25.45]
  radius: 1.93
  weight: 4.07
  effort: 0.54
  capability: lift
- id: p5
  position: [31.83, 45.15]
  radius: 1.59
  weight: 2.31
  effort: 1.43
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
