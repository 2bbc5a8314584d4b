name: test50e-29
description: 'generated: graph none, 10 robots, 9 parts, 7 obstacles, 2 moving'
goal:
  position: [43.01, 69.94]
  radius: 6.97
obstacles:
- id: b0
  shape: rect
  min: [62.74, 66.37]
  max: [71.76, 72.59]
- id: c2
  shape: circle
  position: [52.83, 55.32]
  radius: 4.23
- id: c3
  shape: circle
  position: [58.15, 26.33]
  radius: 3.88
- id: b5
  shape: rect
  min: [27.65, 91.67]
  max: [37.43, 95.61]
- id: b6
  shape: rect
  min: [63.04, 87.99]
  max: [74.98, 99.96]
- id: c7
  shape: circle
  position: [18.91, 18.19]
  radius: 5.98
- id: c8
  shape: circle
  position: [66.0, 64.26]
  radius: 5.07
dynamic_obstacles:
- id: d0
  position: [23.25, 48.92]
  radius: 1.81
  speed: 0.27
  heading: 1.5
  motion: random_walk
- id: d1
  position: [79.35, 56.52]
  radius: 2.46
  speed: 0.69
  heading: -2.64
robots:
- id: gripper-0
  position: [64.78, 3.61]
  heading: 2.78
  speed: 1.59
  turn_rate: 0.4
  capabilities: [grip]
  capacity: 1.0
  operating_cost: 0.82
  detection_range: 7.6
- id: gripper-1
  position: [79.03, 61.96]
  heading: 0.47
  speed: 1.31
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 1.17
  detection_range: 11.13
- id: gripper-2
  position: [11.75, 91.62]
  heading: -0.2
  speed: 1.52
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.98
  operating_cost: 1.09
  detection_range: 12.63
- id: allround-3
  position: [10.43, 35.5]
  heading: 0.23
  speed: 0.82
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.56
  operating_cost: 2.78
  detection_range: 12.13
- id: lifter-4
  position: [83.22, 2.57]
  heading: -0.96
  speed: 0.75
  turn_rate: 0.39
  capabilities: [lift, push]
  capacity: 4.27
  operating_cost: 2.19
  detection_range: 8.41
- id: pusher-5
  position: [18.96, 64.16]
  heading: -0.65
  speed: 1.28
  turn_rate: 0.72
  capabilities: [push]
  capacity: 3.68
  operating_cost: 0.9
  detection_range: 6.03
- id: gripper-6
  position: [76.21, 5.22]
  heading: 2.61
  speed: 1.2
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.82
  detection_range: 11.68
- id: lifter-7
  position: [63.73, 13.6]
  heading: 0.12
  speed: 0.85
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 4.02
  operating_cost: 2.34
  detection_range: 8.02
- id: allround-8
  position: [79.21, 48.09]
  heading: -1.91
  speed: 0.96
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 3.12
  detection_range: 7.86
- id: allround-9
  position: [68.16, 13.35]
  heading: -0.74
  speed: 0.96
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.91
  operating_cost: 2.91
  detection_range: 13.83
parts:
- id: p0
  position: [37.3, 51.6]
  radius: 0.84
  weight: 3.64
  effort: 2.5
  capability: lift
- id: p1
  position: [19.73, 42.3]
  radius: 0.79
  weight: 2.92
  effort: 0.86
  capability: grip
- id: p2
  position: [74.77, 74.75]
  radius: 0.54
  weight: 2.01
  effort: 5.11
  capability: lift
- id: p3
  position: [40.2, 7.77]
  radius: 1.32
  weight: 0.78
  effort: 12.8
  capability: lift
- id: p4
  position: [19.23, 31.26]
  radius: 0.77
  weight: 1.7
  effort: 0.66
  capability: lift
- id: p5
  position: [46.11, 51.05]
  radius: 1.12
  weight: 3.94
  effort: 1.75
  capability: grip
- id: p6
  position: [55.94, 45.92]
  radius: 1.93
  weight: 4.17
  effort: 1.45
  capability: push
- id: p7
  position: [83.43, 89.02]
  radius: 1.43
  weight: 0.61
  effort: 0.82
  capability: lift
- id: p8
  position: [83.9, 27.75]
  radius: 0.9
  weight: 0.85
  effort: 1.16
  capability: push
