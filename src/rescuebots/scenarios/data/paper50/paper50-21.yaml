name: paper50-21
description: 'generated: graph star, 7 robots, 6 parts, 10 obstacles, 3 moving'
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
  position: [67.86, 51.16]
  radius: 2.33
  speed: 0.72
  heading: -1.0
  motion: random_walk
- id: d1
  position: [70.46, 82.47]
  radius: 1.64
  speed: 0.69
  heading: 2.37
  motion: random_walk
- id: d2
  position: [80.92, 26.53]
  radius: 1.49
  speed: 0.52
  heading: 1.17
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
  position: [88.01, 75.04]
  radius: 0.99
  weight: 2.25
  effort: 2.84
  capability: grip
- id: p1
  position: [77.66, 34.97]
  radius: 1.79
  weight: 5.57
  effort: 1.78
  capability: lift
- id: p2
  position: [72.92, 17.74]
  radius: 1.57
  weight: 3.31
  effort: 1.31
  capability: push
- id: p3
  position: [47.95, 63.93]
  radius: 1.38
  weight: 0.45
  effort: 1.93
  capability: lift
- id: p4
  position: [6.14, 63.45]
  radius: 0.99
  weight: 3.85
  effort: 1.59
  capability: lift
- id: p5
  position: [96.43, 30.95]
  radius: 1.65
  weight: 6.14
  effort: 1.77
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
