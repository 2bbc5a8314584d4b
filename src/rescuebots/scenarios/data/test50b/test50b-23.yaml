name: test50b-23
description: 'generated: graph none, 9 robots, 6 parts, 7 obstacles, 2 moving'
goal:
  position: [34.27, 32.65]
  radius: 7.67
obstacles:
- id: u-base
  shape: rect
  min: [59.08, 29.58]
  max: [85.4, 31.08]
- id: u-left
  shape: rect
  min: [57.58, 3.26]
  max: [59.08, 31.08]
- id: u-right
  shape: rect
  min: [85.4, 3.26]
  max: [86.9, 31.08]
- id: c0
  shape: circle
  position: [19.54, 82.14]
  radius: 5.04
- id: b2
  shape: rect
  min: [50.06, 63.83]
  max: [55.59, 67.25]
- id: b3
  shape: rect
  min: [79.38, 30.69]
  max: [81.49, 37.12]
- id: c4
  shape: circle
  position: [16.01, 39.88]
  radius: 4.5
dynamic_obstacles:
- id: d0
  position: [23.1, 68.27]
  radius: 2.47
  speed: 0.59
  heading: -0.86
- id: d1
  position: [10.6, 61.2]
  radius: 1.54
  speed: 0.25
  heading: -0.37
robots:
- id: pusher-0
  position: [76.51, 81.99]
  heading: 0.5
  speed: 1.15
  turn_rate: 0.53
  capabilities: [push]
  capacity: 2.66
  operating_cost: 1.18
  detection_range: 9.37
- id: gripper-1
  position: [42.31, 96.62]
  heading: -2.4
  speed: 1.59
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.46
  operating_cost: 1.16
  detection_range: 8.46
- id: allround-2
  position: [73.81, 95.45]
  heading: -2.26
  speed: 0.99
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 3.29
  operating_cost: 2.42
  detection_range: 9.94
- id: pusher-3
  position: [19.14, 23.67]
  heading: 2.09
  speed: 1.12
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.32
  operating_cost: 1.16
  detection_range: 8.92
- id: pusher-4
  position: [9.7, 80.09]
  heading: 1.94
  speed: 1.2
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.81
  operating_cost: 0.82
  detection_range: 13.13
- id: lifter-5
  position: [78.63, 65.77]
  heading: 1.12
  speed: 0.72
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 3.5
  operating_cost: 2.06
  detection_range: 7.43
- id: pusher-6
  position: [94.22, 61.88]
  heading: -2.14
  speed: 0.9
  turn_rate: 0.32
  capabilities: [push]
  capacity: 2.56
  operating_cost: 1.1
  detection_range: 8.5
- id: gripper-7
  position: [7.51, 39.32]
  heading: 1.94
  speed: 1.44
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.05
  operating_cost: 1.01
  detection_range: 10.78
- id: lifter-8
  position: [27.88, 34.02]
  heading: 0.91
  speed: 0.73
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 3.84
  operating_cost: 2.4
  detection_range: 12.92
parts:
- id: p0
  position: [18.36, 67.87]
  radius: 1.12
  weight: 2.48
  effort: 4.04
  capability: lift
- id: p1
  position: [72.09, 61.02]
  radius: 1.98
  weight: 0.71
  effort: 1.74
  capability: grip
- id: p2
  position: [29.03, 56.25]
  radius: 0.76
  weight: 0.42
  effort: 0.87
  capability: lift
- id: p3
  position: [49.78, 87.54]
  radius: 1.05
  weight: 7.3
  effort: 1.41
  capability: push
- id: p4
  position: [74.32, 52.76]
  radius: 1.1
  weight: 4.65
  effort: 1.38
  capability: lift
- id: p5
  position: [81.27, 82.42]
  radius: 0.93
  weight: 1.85
  effort: 2.85
  capability: grip
