name: test50c-11
description: 'generated: graph none, 8 robots, 10 parts, 3 obstacles, 3 moving'
goal:
  position: [66.5, 33.84]
  radius: 5.12
obstacles:
- id: u-base
  shape: rect
  min: [38.39, 58.34]
  max: [55.23, 59.84]
- id: u-left
  shape: rect
  min: [36.89, 59.84]
  max: [38.39, 78.18]
- id: u-right
  shape: rect
  min: [55.23, 59.84]
  max: [56.73, 78.18]
dynamic_obstacles:
- id: d0
  position: [48.17, 28.87]
  radius: 1.52
  speed: 0.42
  heading: 0.68
- id: d1
  position: [42.38, 52.19]
  radius: 1.92
  speed: 0.52
  heading: 1.43
  motion: random_walk
- id: d2
  position: [9.04, 18.0]
  radius: 1.95
  speed: 0.67
  heading: 2.82
robots:
- id: lifter-0
  position: [80.66, 18.55]
  heading: 2.02
  speed: 0.72
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 4.22
  operating_cost: 2.0
  detection_range: 13.52
- id: pusher-1
  position: [40.89, 7.38]
  heading: -0.47
  speed: 1.18
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.59
  operating_cost: 1.01
  detection_range: 8.98
- id: allround-2
  position: [6.16, 46.57]
  heading: 1.74
  speed: 0.99
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 2.4
  operating_cost: 3.4
  detection_range: 12.45
- id: allround-3
  position: [24.49, 57.49]
  heading: -2.02
  speed: 0.91
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 2.18
  operating_cost: 2.64
  detection_range: 9.12
- id: pusher-4
  position: [6.14, 64.3]
  heading: 0.47
  speed: 1.09
  turn_rate: 0.57
  capabilities: [push]
  capacity: 2.27
  operating_cost: 1.16
  detection_range: 8.34
- id: lifter-5
  position: [85.84, 93.74]
  heading: -2.81
  speed: 0.98
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.57
  operating_cost: 1.9
  detection_range: 8.99
- id: gripper-6
  position: [57.2, 84.71]
  heading: -2.57
  speed: 1.47
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 0.94
  detection_range: 7.49
- id: lifter-7
  position: [40.09, 92.07]
  heading: 2.39
  speed: 0.71
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 4.87
  operating_cost: 1.67
  detection_range: 11.98
parts:
- id: p0
  position: [74.48, 61.6]
  radius: 0.61
  weight: 1.8
  effort: 1.44
  capability: grip
- id: p1
  position: [43.47, 10.19]
  radius: 1.47
  weight: 3.4
  effort: 1.87
  capability: grip
- id: p2
  position: [18.37, 6.09]
  radius: 0.81
  weight: 5.36
  effort: 2.31
  capability: push
- id: p3
  position: [79.33, 59.05]
  radius: 1.46
  weight: 0.54
  effort: 23.32
  capability: push
- id: p4
  position: [93.93, 59.27]
  radius: 1.5
  weight: 9.6
  effort: 1.08
  capability: lift
- id: p5
  position: [8.8, 60.44]
  radius: 0.9
  weight: 2.61
  effort: 5.33
  capability: push
- id: p6
  position: [12.93, 20.37]
  radius: 1.53
  weight: 1.88
  effort: 1.27
  capability: grip
- id: p7
  position: [5.56, 77.17]
  radius: 1.1
  weight: 7.44
  effort: 1.72
  capability: push
- id: p8
  position: [15.01, 60.11]
  radius: 1.28
  weight: 8.46
  effort: 1.04
  capability: lift
- id: p9
  position: [74.2, 43.18]
  radius: 1.09
  weight: 3.44
  effort: 1.14
  capability: grip
