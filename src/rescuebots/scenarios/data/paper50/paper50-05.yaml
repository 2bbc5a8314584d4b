name: paper50-05
description: 'generated: graph none, 8 robots, 10 parts, 8 obstacles, 0 moving'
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
  position: [88.3, 65.1]
  radius: 0.63
  weight: 0.69
  effort: 14.33
  capability: lift
- id: p1
  position: [97.31, 88.44]
  radius: 1.66
  weight: 0.48
  effort: 17.96
  capability: push
- id: p2
  position: [66.52, 14.86]
  radius: 1.51
  weight: 2.34
  effort: 1.01
  capability: lift
- id: p3
  position: [94.38, 61.91]
  radius: 1.3
  weight: 3.19
  effort: 1.13
  capability: grip
- id: p4
  position: [18.09, 32.07]
  radius: 1.8
  weight: 0.52
  effort: 1.7
  capability: push
- id: p5
  position: [7.28, 3.26]
  radius: 1.48
  weight: 0.82
  effort: 1.63
  capability: push
- id: p6
  position: [36.59, 61.53]
  radius: 1.37
  weight: 1.16
  effort: 1.52
  capability: grip
- id: p7
  position: [81.82, 23.5]
  radius: 1.76
  weight: 2.62
  effort: 1.44
  capability: grip
- id: p8
  position: [21.37, 82.95]
  radius: 1.54
  weight: 2.24
  effort: 1.69
  capability: push
- id: p9
  position: [49.46, 61.66]
  radius: 0.66
  weight: 0.71
  effort: 16.16
  capability: grip
