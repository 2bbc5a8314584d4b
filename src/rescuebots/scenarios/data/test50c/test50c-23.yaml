name: test50c-23
description: 'generated: graph none, 4 robots, 12 parts, 11 obstacles, 1 moving'
goal:
  position: [57.66, 59.66]
  radius: 7.3
obstacles:
- id: c0
  shape: circle
  position: [79.51, 13.22]
  radius: 2.45
- id: c1
  shape: circle
  position: [78.58, 68.81]
  radius: 3.25
- id: c2
  shape: circle
  position: [23.33, 72.47]
  radius: 4.58
- id: c3
  shape: circle
  position: [95.93, 78.99]
  radius: 3.13
- id: c4
  shape: circle
  position: [90.64, 73.81]
  radius: 5.39
- id: c5
  shape: circle
  position: [54.15, 95.5]
  radius: 3.5
- id: b6
  shape: rect
  min: [53.96, 80.58]
  max: [63.59, 84.99]
- id: b8
  shape: rect
  min: [1.03, 43.45]
  max: [9.8, 53.12]
- id: c9
  shape: circle
  position: [10.23, 15.71]
  radius: 3.43
- id: c10
  shape: circle
  position: [19.94, 17.47]
  radius: 4.87
- id: b11
  shape: rect
  min: [75.95, 75.3]
  max: [83.23, 81.61]
dynamic_obstacles:
- id: d0
  position: [74.74, 23.94]
  radius: 2.02
  speed: 0.28
  heading: 1.48
robots:
- id: pusher-0
  position: [14.54, 50.21]
  heading: 1.05
  speed: 1.13
  turn_rate: 0.42
  capabilities: [push]
  capacity: 3.07
  operating_cost: 1.06
  detection_range: 9.69
- id: allround-1
  position: [25.83, 91.42]
  heading: -1.71
  speed: 1.2
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 3.18
  operating_cost: 3.3
  detection_range: 11.54
- id: gripper-2
  position: [39.03, 57.49]
  heading: 0.97
  speed: 1.12
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.66
  operating_cost: 1.02
  detection_range: 12.9
- id: lifter-3
  position: [46.61, 3.45]
  heading: 2.8
  speed: 0.76
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 3.89
  operating_cost: 2.02
  detection_range: 7.01
parts:
- id: p0
  position: [7.35, 66.38]
  radius: 1.58
  weight: 2.2
  effort: 0.91
  capability: grip
- id: p1
  position: [32.73, 34.48]
  radius: 1.81
  weight: 1.21
  effort: 1.81
  capability: grip
- id: p2
  position: [71.27, 54.39]
  radius: 1.25
  weight: 4.87
  effort: 1.68
  capability: push
- id: p3
  position: [51.07, 18.44]
  radius: 0.5
  weight: 4.66
  effort: 1.94
  capability: grip
- id: p4
  position: [52.68, 9.38]
  radius: 1.64
  weight: 1.11
  effort: 0.92
  capability: grip
- id: p5
  position: [41.9, 73.22]
  radius: 0.58
  weight: 4.54
  effort: 1.59
  capability: lift
- id: p6
  position: [34.25, 59.24]
  radius: 1.72
  weight: 3.16
  effort: 0.56
  capability: push
- id: p7
  position: [89.83, 16.09]
  radius: 0.56
  weight: 2.35
  effort: 2.84
  capability: grip
- id: p8
  position: [86.2, 89.49]
  radius: 1.13
  weight: 1.87
  effort: 1.49
  capability: lift
- id: p9
  position: [7.83, 85.05]
  radius: 1.15
  weight: 1.19
  effort: 6.82
  capability: grip
- id: p10
  position: [55.43, 72.93]
  radius: 1.19
  weight: 5.19
  effort: 1.69
  capability: lift
- id: p11
  position: [39.91, 82.34]
  radius: 0.6
  weight: 4.84
  effort: 1.85
  capability: push
