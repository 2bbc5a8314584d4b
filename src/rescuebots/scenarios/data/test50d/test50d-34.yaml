name: test50d-34
description: 'generated: graph random, 8 robots, 4 parts, 1 obstacles, 0 moving'
goal:
  position: [57.76, 33.06]
  radius: 5.92
obstacles:
- id: c0
  shape: circle
  position: [53.73, 85.29]
  radius: 3.1
robots:
- id: pusher-0
  position: [39.6, 66.23]
  heading: -3.1
  speed: 0.86
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.51
  operating_cost: 1.11
  detection_range: 10.25
- id: lifter-1
  position: [44.01, 97.53]
  heading: 0.54
  speed: 0.93
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 3.7
  operating_cost: 1.72
  detection_range: 8.88
- id: gripper-2
  position: [68.58, 57.55]
  heading: 2.3
  speed: 1.26
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.82
  operating_cost: 1.14
  detection_range: 6.84
- id: lifter-3
  position: [56.33, 35.1]
  heading: -0.32
  speed: 0.71
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 5.57
  operating_cost: 1.97
  detection_range: 13.25
- id: allround-4
  position: [33.19, 79.79]
  heading: 0.86
  speed: 0.95
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 2.97
  operating_cost: 2.57
  detection_range: 12.84
- id: allround-5
  position: [46.57, 42.74]
  heading: -0.84
  speed: 1.09
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 3.43
  operating_cost: 2.62
  detection_range: 10.42
- id: allround-6
  position: [27.55, 86.76]
  heading: -2.81
  speed: 0.93
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.45
  operating_cost: 2.98
  detection_range: 13.82
- id: lifter-7
  position: [16.09, 5.0]
  heading: 0.02
  speed: 0.9
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 5.75
  operating_cost: 2.3
  detection_range: 13.28
parts:
- id: p0
  position: [6.09, 20.84]
  radius: 1.25
  weight: 3.49
  effort: 2.95
  capability: lift
- id: p1
  position: [42.62, 33.71]
  radius: 1.73
  weight: 3.89
  effort: 0.88
  capability: push
- id: p2
  position: [8.29, 15.15]
  radius: 1.66
  weight: 2.38
  effort: 5.63
  capability: push
- id: p3
  position: [89.36, 62.44]
  radius: 1.94
  weight: 11.31
  effort: 1.93
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p0, p2]
- [p3, p0]
