name: paper50-05
description: 'generated: graph none, 8 robots, 10 parts, 8 obstacles, 1 moving'
goal:
  position: [45.37, 30.34]
  radius: 7.91
obstacles:
- id: c0
  shape: circle
  position: [8.72, 76.58]
  radius: 3.46
- id: c1
  shape: circle
  position: [15.0, 74.05]
  radius: 5.28
- id: c2
  shape: circle
  position: [6.94, 35.41]
  radius: 4.55
- id: c3
  shape: circle
  position: [23.82, 74.46]
  radius: 5.53
- id: c4
  shape: circle
  position: [50.75, 88.16]
  radius: 5.52
- id: b6
  shape: rect
  min: [52.06, 45.25]
  max: [65.97, 55.05]
- id: c7
  shape: circle
  position: [24.57, 4.91]
  radius: 2.74
- id: b8
  shape: rect
  min: [17.8, 42.67]
  max: [28.8, 53.63]
dynamic_obstacles:
- id: d0
  position: [61.63, 18.53]
  radius: 2.45
  speed: 0.39
  heading: -0.04
robots:
- id: gripper-0
  position: [68.65, 67.46]
  heading: -2.5
  speed: 1.35
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 0.82
  detection_range: 6.85
- id: allround-1
  position: [87.67, 97.26]
  heading: 2.75
  speed: 0.95
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 3.19
  operating_cost: 2.74
  detection_range: 7.34
- id: pusher-2
  position: [14.37, 56.14]
  heading: -0.67
  speed: 1.05
  capabilities: [push]
  capacity: 3.06
  operating_cost: 0.93
  detection_range: 10.78
- id: pusher-3
  position: [42.47, 71.55]
  heading: -0.13
  speed: 1.25
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.42
  operating_cost: 1.08
  detection_range: 11.44
- id: allround-4
  position: [50.7, 15.64]
  heading: -2.69
  speed: 1.09
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 2.46
  detection_range: 10.04
- id: lifter-5
  position: [96.39, 51.64]
  heading: -1.79
  speed: 0.82
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 3.46
  operating_cost: 1.9
  detection_range: 9.43
- id: pusher-6
  position: [36.78, 37.41]
  heading: -2.11
  speed: 0.99
  turn_rate: 0.73
  capabilities: [push]
  capacity: 2.3
  operating_cost: 1.03
  detection_range: 7.82
- id: allround-7
  position: [69.39, 74.66]
  heading: 0.23
  speed: 0.89
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 2.82
  detection_range: 9.17
parts:
- id: p0
  position: [82.53, 52.85]
  radius: 0.8
  weight: 0.69
  effort: 1.12
  capability: lift
- id: p1
  position: [70.17, 61.0]
  radius: 0.58
  weight: 0.58
  effort: 1.99
  capability: push
- id: p2
  position: [78.09, 65.23]
  radius: 1.14
  weight: 4.23
  effort: 1.66
  capability: push
- id: p3
  position: [68.08, 85.43]
  radius: 1.53
  weight: 2.34
  effort: 1.01
  capability: push
- id: p4
  position: [15.2, 82.49]
  radius: 0.88
  weight: 3.38
  effort: 1.13
  capability: push
- id: p5
  position: [12.2, 88.33]
  radius: 0.6
  weight: 0.81
  effort: 1.98
  capability: lift
- id: p6
  position: [65.06, 98.22]
  radius: 0.75
  weight: 2.88
  effort: 1.8
  capability: grip
- id: p7
  position: [88.88, 88.67]
  radius: 1.12
  weight: 0.97
  effort: 1.48
  capability: lift
- id: p8
  position: [95.1, 66.56]
  radius: 1.37
  weight: 2.46
  effort: 1.41
  capability: lift
- id: p9
  position: [14.43, 11.28]
  radius: 0.92
  weight: 2.77
  effort: 1.44
  capability: lift
