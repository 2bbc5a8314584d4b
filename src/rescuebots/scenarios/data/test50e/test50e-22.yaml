name: test50e-22
description: 'generated: graph random, 10 robots, 10 parts, 10 obstacles, 0 moving'
goal:
  position: [54.21, 44.92]
  radius: 7.74
obstacles:
- id: c0
  shape: circle
  position: [56.56, 26.63]
  radius: 3.09
- id: b1
  shape: rect
  min: [75.06, 22.8]
  max: [79.89, 32.16]
- id: b2
  shape: rect
  min: [95.14, 79.41]
  max: [98.17, 88.72]
- id: b3
  shape: rect
  min: [36.62, 59.78]
  max: [40.94, 71.04]
- id: b4
  shape: rect
  min: [16.11, 9.78]
  max: [21.09, 17.5]
- id: c5
  shape: circle
  position: [27.69, 35.2]
  radius: 5.31
- id: c6
  shape: circle
  position: [85.45, 9.85]
  radius: 2.14
- id: c8
  shape: circle
  position: [20.88, 7.73]
  radius: 4.87
- id: b9
  shape: rect
  min: [38.08, 75.29]
  max: [45.58, 84.07]
- id: b10
  shape: rect
  min: [33.3, 40.32]
  max: [37.55, 44.88]
robots:
- id: allround-0
  position: [93.94, 48.98]
  heading: -0.88
  speed: 0.89
  capabilities: [push, grip, lift]
  capacity: 3.32
  operating_cost: 3.01
  detection_range: 13.01
- id: lifter-1
  position: [52.51, 50.92]
  heading: 2.96
  speed: 0.95
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 4.29
  operating_cost: 1.65
  detection_range: 13.38
- id: pusher-2
  position: [6.97, 88.18]
  heading: 1.94
  speed: 1.19
  turn_rate: 0.64
  capabilities: [push]
  capacity: 2.24
  operating_cost: 1.17
  detection_range: 7.2
- id: pusher-3
  position: [59.31, 35.96]
  heading: -0.97
  speed: 1.15
  turn_rate: 0.79
  capabilities: [push]
  capacity: 2.37
  operating_cost: 1.05
  detection_range: 11.51
- id: allround-4
  position: [48.33, 77.05]
  heading: 1.71
  speed: 0.86
  turn_rate: 0.6
  capabilities: [push, grip, lift]
  capacity: 2.29
  operating_cost: 3.5
  detection_range: 13.13
- id: lifter-5
  position: [90.22, 21.06]
  heading: 1.2
  speed: 0.85
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 3.88
  operating_cost: 2.26
  detection_range: 11.3
- id: pusher-6
  position: [79.21, 50.37]
  heading: -1.59
  speed: 0.91
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.51
  operating_cost: 0.86
  detection_range: 11.46
- id: lifter-7
  position: [71.04, 46.13]
  heading: 0.45
  speed: 0.92
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 5.92
  operating_cost: 1.72
  detection_range: 10.98
- id: pusher-8
  position: [7.54, 39.69]
  heading: -1.7
  speed: 1.11
  turn_rate: 0.61
  capabilities: [push]
  capacity: 2.5
  operating_cost: 1.16
  detection_range: 7.21
- id: gripper-9
  position: [2.77, 36.08]
  heading: -2.94
  speed: 1.4
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.09
  operating_cost: 1.18
  detection_range: 7.45
parts:
- id: p0
  position: [27.38, 86.38]
  radius: 1.76
  weight: 0.66
  effort: 1.55
  capability: push
- id: p1
  position: [46.3, 63.81]
  radius: 1.93
  weight: 2.29
  effort: 1.21
  capability: push
- id: p2
  position: [75.75, 60.59]
  radius: 0.65
  weight: 0.37
  effort: 22.49
  capability: push
- id: p3
  position: [18.63, 70.03]
  radius: 0.79
  weight: 1.98
  effort: 1.45
  capability: lift
- id: p4
  position: [92.64, 60.91]
  radius: 1.86
  weight: 3.47
  effort: 3.5
  capability: push
- id: p5
  position: [80.79, 85.38]
  radius: 1.5
  weight: 0.67
  effort: 19.11
  capability: lift
- id: p6
  position: [6.65, 62.99]
  radius: 1.86
  weight: 9.98
  effort: 1.54
  capability: lift
- id: p7
  position: [52.7, 7.47]
  radius: 0.89
  weight: 1.38
  effort: 0.9
  capability: grip
- id: p8
  position: [68.98, 47.7]
  radius: 1.19
  weight: 1.16
  effort: 0.74
  capability: grip
- id: p9
  position: [11.19, 25.26]
  radius: 0.97
  weight: 4.64
  effort: 1.15
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p0, p5]
- [p0, p6]
- [p5, p7]
- [p5, p8]
- [p6, p9]
- [p3, p7]
- [p5, p4]
- [p7, p4]
