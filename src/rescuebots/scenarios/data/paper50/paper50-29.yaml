name: paper50-29
description: 'generated: graph none, 8 robots, 10 parts, 0 obstacles, 2 moving'
goal:
  position: [38.27, 66.36]
  radius: 6.96
dynamic_obstacles:
- id: d0
  position: [18.92, 56.81]
  radius: 1.92
  speed: 0.79
  heading: 1.63
- id: d1
  position: [85.31, 36.09]
  radius: 1.13
  speed: 0.36
  heading: -0.74
  motion: random_walk
robots:
- id: allround-0
  position: [77.56, 24.02]
  heading: 1.51
  speed: 1.15
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.35
  operating_cost: 3.09
  detection_range: 12.04
- id: allround-1
  position: [10.29, 42.44]
  heading: -0.92
  speed: 0.82
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.77
  operating_cost: 2.67
  detection_range: 9.65
- id: pusher-2
  position: [30.22, 32.88]
  heading: -1.42
  speed: 1.03
  turn_rate: 0.43
  capabilities: [push]
  capacity: 3.55
  operating_cost: 0.92
  detection_range: 12.09
- id: allround-3
  position: [59.25, 41.04]
  heading: 2.77
  speed: 0.84
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.38
  operating_cost: 2.47
  detection_range: 9.73
- id: lifter-4
  position: [88.47, 56.8]
  heading: 2.41
  speed: 0.83
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 5.45
  operating_cost: 1.65
  detection_range: 11.86
- id: allround-5
  position: [61.57, 72.97]
  heading: 2.09
  speed: 1.03
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 3.23
  operating_cost: 3.35
  detection_range: 10.96
- id: gripper-6
  position: [60.03, 15.67]
  heading: 3.08
  speed: 1.01
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 0.92
  detection_range: 13.31
- id: gripper-7
  position: [21.96, 48.52]
  heading: -0.31
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 0.91
  detection_range: 6.84
parts:
- id: p0
  position: [8.49, 66.63]
  radius: 1.35
  weight: 2.53
  effort: 1.71
  capability: push
- id: p1
  position: [56.31, 64.81]
  radius: 1.44
  weight: 7.93
  effort: 0.75
  capability: push
- id: p2
  position: [57.4, 17.95]
  radius: 0.84
  weight: 3.58
  effort: 1.91
  capability: lift
- id: p3
  position: [48.68, 56.3]
  radius: 0.73
  weight: 4.15
  effort: 1.2
  capability: lift
- id: p4
  position: [75.3, 41.18]
  radius: 1.65
  weight: 4.68
  effort: 1.36
  capability: lift
- id: p5
  position: [4.22, 48.02]
  radius: 1.99
  weight: 3.46
  effort: 0.52
  capability: push
- id: p6
  position: [84.91, 69.11]
  radius: 1.97
  weight: 5.1
  effort: 0.77
  capability: lift
- id: p7
  position: [82.54, 94.99]
  radius: 0.96
  weight: 4.14
  effort: 1.78
  capability: lift
- id: p8
  position: [66.63, 43.34]
  radius: 1.47
  weight: 1.52
  effort: 1.59
  capability: lift
- id: p9
  position: [88.26, 14.93]
  radius: 1.41
  weight: 3.23
  effort: 3.15
  capability: lift
