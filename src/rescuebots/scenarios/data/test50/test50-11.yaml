name: test50-11
description: 'generated: graph none, 5 robots, 12 parts, 9 obstacles, 2 moving'
goal:
  position: [36.99, 60.91]
  radius: 6.44
obstacles:
- id: b0
  shape: rect
  min: [33.88, 21.75]
  max: [45.34, 31.1]
- id: c1
  shape: circle
  position: [47.95, 46.93]
  radius: 2.37
- id: b2
  shape: rect
  min: [11.62, 1.66]
  max: [24.65, 14.19]
- id: c3
  shape: circle
  position: [89.27, 31.38]
  radius: 2.24
- id: c4
  shape: circle
  position: [63.5, 61.31]
  radius: 3.97
- id: c5
  shape: circle
  position: [94.8, 93.27]
  radius: 2.31
- id: c6
  shape: circle
  position: [27.99, 76.09]
  radius: 5.04
- id: b7
  shape: rect
  min: [93.96, 20.18]
  max: [97.78, 32.8]
- id: b8
  shape: rect
  min: [87.75, 74.21]
  max: [97.16, 80.37]
dynamic_obstacles:
- id: d0
  position: [25.49, 53.98]
  radius: 2.08
  speed: 0.7
  heading: -2.35
- id: d1
  position: [74.83, 86.91]
  radius: 2.22
  speed: 0.21
  heading: -1.9
  motion: random_walk
robots:
- id: gripper-0
  position: [62.54, 7.59]
  heading: -1.79
  speed: 1.38
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 0.96
  detection_range: 6.43
- id: allround-1
  position: [65.64, 79.25]
  heading: -2.89
  speed: 0.86
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 2.07
  operating_cost: 2.66
  detection_range: 8.84
- id: lifter-2
  position: [20.52, 89.8]
  heading: -1.91
  speed: 0.91
  turn_rate: 0.48
  capabilities: [lift, push]
  capacity: 3.72
  operating_cost: 1.85
  detection_range: 6.93
- id: pusher-3
  position: [47.37, 95.57]
  heading: 1.47
  speed: 1.23
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.8
  operating_cost: 1.13
  detection_range: 12.48
- id: gripper-4
  position: [12.15, 78.83]
  heading: 1.99
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.31
  operating_cost: 0.89
  detection_range: 10.29
parts:
- id: p0
  position: [16.57, 53.28]
  radius: 0.97
  weight: 0.42
  effort: 0.64
  capability: grip
- id: p1
  position: [39.89, 92.3]
  radius: 1.87
  weight: 1.51
  effort: 1.48
  capability: lift
- id: p2
  position: [73.2, 49.73]
  radius: 1.95
  weight: 1.13
  effort: 1.85
  capability: lift
- id: p3
  position: [76.81, 15.82]
  radius: 1.84
  weight: 1.99
  effort: 1.4
  capability: grip
- id: p4
  position: [4.83, 25.86]
  radius: 0.65
  weight: 6.27
  effort: 1.6
  capability: push
- id: p5
  position: [45.46, 84.61]
  radius: 1.35
  weight: 1.83
  effort: 1.51
  capability: lift
- id: p6
  position: [17.05, 90.97]
  radius: 1.53
  weight: 3.3
  effort: 0.86
  capability: lift
- id: p7
  position: [42.42, 49.49]
  radius: 0.92
  weight: 2.26
  effort: 3.99
  capability: push
- id: p8
  position: [5.35, 82.5]
  radius: 1.16
  weight: 3.65
  effort: 2.68
  capability: push
- id: p9
  position: [57.03, 41.03]
  radius: 1.62
  weight: 5.57
  effort: 1.85
  capability: lift
- id: p10
  position: [74.6, 19.82]
  radius: 1.69
  weight: 3.49
  effort: 2.41
  capability: push
- id: p11
  position: [88.75, 64.61]
  radius: 1.03
  weight: 4.71
  effort: 1.29
  capability: push
