name: test50-00
description: 'generated: graph cart, 6 robots, 10 parts, 7 obstacles, 3 moving'
goal:
  position: [63.1, 45.79]
  radius: 6.83
obstacles:
- id: b0
  shape: rect
  min: [90.75, 78.56]
  max: [97.95, 83.57]
- id: b1
  shape: rect
  min: [69.35, 58.51]
  max: [72.57, 68.09]
- id: b3
  shape: rect
  min: [10.69, 51.08]
  max: [22.93, 59.97]
- id: b4
  shape: rect
  min: [81.52, 31.17]
  max: [89.58, 34.34]
- id: c5
  shape: circle
  position: [34.43, 67.95]
  radius: 5.35
- id: c6
  shape: circle
  position: [14.41, 86.87]
  radius: 2.49
- id: b7
  shape: rect
  min: [18.44, 7.96]
  max: [29.78, 14.16]
dynamic_obstacles:
- id: d0
  position: [61.65, 60.69]
  radius: 2.32
  speed: 0.67
  heading: 2.68
  motion: random_walk
- id: d1
  position: [79.7, 95.22]
  radius: 1.6
  speed: 0.35
  heading: -1.85
- id: d2
  position: [42.47, 5.49]
  radius: 2.16
  speed: 0.37
  heading: 2.86
  motion: random_walk
robots:
- id: pusher-0
  position: [25.15, 31.69]
  heading: 3.09
  speed: 1.17
  turn_rate: 0.47
  capabilities: [push]
  capacity: 3.43
  operating_cost: 1.19
  detection_range: 8.84
- id: lifter-1
  position: [18.39, 26.46]
  heading: 2.07
  speed: 0.79
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 4.35
  operating_cost: 1.97
  detection_range: 11.98
- id: allround-2
  position: [28.99, 87.1]
  heading: -2.96
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 3.33
  operating_cost: 3.02
  detection_range: 10.27
- id: gripper-3
  position: [97.72, 35.41]
  heading: 0.51
  speed: 1.58
  turn_rate: 0.76
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 0.94
  detection_range: 11.97
- id: pusher-4
  position: [92.83, 52.51]
  heading: -0.93
  speed: 0.91
  turn_rate: 0.59
  capabilities: [push]
  capacity: 2.35
  operating_cost: 1.05
  detection_range: 13.65
- id: allround-5
  position: [38.91, 47.99]
  heading: 2.64
  speed: 1.08
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 3.22
  operating_cost: 2.95
  detection_range: 6.1
parts:
- id: wheel-1
  position: [10.6, 23.94]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [63.41, 13.15]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [45.79, 16.15]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [24.45, 71.16]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [81.55, 77.78]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [38.22, 27.82]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [22.29, 45.77]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [94.87, 14.52]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [52.85, 81.24]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [43.99, 36.72]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
edges:
- [wheel-1, shaft-1]
- [wheel-2, shaft-1]
- [wheel-3, shaft-2]
- [wheel-4, shaft-2]
- [shaft-1, screw-1]
- [shaft-2, screw-2]
- [screw-1, bed]
- [screw-2, bed]
- [bed, handle]
