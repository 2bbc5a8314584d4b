name: test50d-47
description: 'generated: graph none, 9 robots, 12 parts, 1 obstacles, 3 moving'
goal:
  position: [44.51, 39.77]
  radius: 6.54
obstacles:
- id: c1
  shape: circle
  position: [33.73, 72.64]
  radius: 4.32
dynamic_obstacles:
- id: d0
  position: [88.13, 68.99]
  radius: 1.6
  speed: 0.2
  heading: 2.3
  motion: random_walk
- id: d1
  position: [69.75, 65.72]
  radius: 2.28
  speed: 0.52
  heading: -1.45
- id: d2
  position: [45.9, 64.97]
  radius: 2.37
  speed: 0.48
  heading: -0.1
robots:
- id: pusher-0
  position: [29.95, 3.42]
  heading: -1.97
  speed: 1.22
  turn_rate: 0.41
  capabilities: [push]
  capacity: 3.14
  operating_cost: 0.96
  detection_range: 11.3
- id: allround-1
  position: [32.81, 28.45]
  heading: -2.42
  speed: 1.08
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.66
  operating_cost: 3.1
  detection_range: 9.38
- id: lifter-2
  position: [51.23, 12.84]
  heading: -2.96
  speed: 0.89
  capabilities: [lift, push]
  capacity: 5.54
  operating_cost: 1.82
  detection_range: 6.94
- id: pusher-3
  position: [6.08, 5.32]
  heading: 1.96
  speed: 1.2
  turn_rate: 0.65
  capabilities: [push]
  capacity: 2.29
  operating_cost: 1.13
  detection_range: 10.9
- id: lifter-4
  position: [6.76, 62.21]
  heading: 1.72
  speed: 0.79
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 3.61
  operating_cost: 1.78
  detection_range: 8.09
- id: gripper-5
  position: [47.65, 60.84]
  heading: -1.22
  speed: 1.17
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.95
  detection_range: 8.4
- id: lifter-6
  position: [96.94, 53.72]
  heading: 0.83
  speed: 0.72
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 4.42
  operating_cost: 1.84
  detection_range: 11.31
- id: allround-7
  position: [71.73, 43.62]
  heading: 2.12
  speed: 0.87
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.4
  operating_cost: 2.41
  detection_range: 11.62
- id: gripper-8
  position: [12.78, 12.05]
  heading: 1.03
  speed: 1.34
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.76
  operating_cost: 1.11
  detection_range: 6.27
parts:
- id: p0
  position: [25.01, 71.12]
  radius: 1.13
  weight: 8.47
  effort: 1.79
  capability: lift
- id: p1
  position: [41.2, 55.77]
  radius: 1.61
  weight: 0.5
  effort: 1.89
  capability: grip
- id: p2
  position: [10.37, 9.15]
  radius: 1.13
  weight: 0.52
  effort: 1.87
  capability: lift
- id: p3
  position: [26.12, 89.72]
  radius: 1.16
  weight: 1.78
  effort: 1.19
  capability: push
- id: p4
  position: [15.09, 65.77]
  radius: 0.51
  weight: 7.61
  effort: 1.97
  capability: push
- id: p5
  position: [44.32, 14.63]
  radius: 0.51
  weight: 0.61
  effort: 1.68
  capability: grip
- id: p6
  position: [72.22, 55.65]
  radius: 1.27
  weight: 3.03
  effort: 3.48
  capability: push
- id: p7
  position: [78.39, 87.85]
  radius: 1.26
  weight: 4.59
  effort: 0.89
  capability: grip
- id: p8
  position: [8.96, 66.88]
  radius: 1.96
  weight: 4.66
  effort: 1.66
  capability: push
- id: p9
  position: [21.86, 17.16]
  radius: 1.01
  weight: 4.19
  effort: 0.95
  capability: push
- id: p10
  position: [20.5, 28.8]
  radius: 0.83
  weight: 8.69
  effort: 0.68
  capability: lift
- id: p11
  position: [82.82, 17.8]
  radius: 1.75
  weight: 4.96
  effort: 1.44
  capability: grip
