name: paper50-41
description: 'generated: graph none, 9 robots, 12 parts, 1 obstacles, 0 moving'
goal:
  position: [47.18, 30.53]
  radius: 6.14
obstacles:
- id: b0
  shape: rect
  min: [33.24, 17.59]
  max: [37.77, 24.59]
robots:
- id: allround-0
  position: [71.3, 59.45]
  heading: 0.63
  speed: 1.12
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 2.24
  operating_cost: 2.47
  detection_range: 8.45
- id: pusher-1
  position: [21.94, 5.64]
  heading: 0.28
  speed: 0.95
  turn_rate: 0.72
  capabilities: [push]
  capacity: 3.72
  operating_cost: 0.88
  detection_range: 6.91
- id: pusher-2
  position: [64.05, 14.57]
  heading: 0.69
  speed: 1.15
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.65
  operating_cost: 1.1
  detection_range: 6.34
- id: gripper-3
  position: [21.04, 3.51]
  heading: 1.38
  speed: 1.06
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 1.06
  detection_range: 7.04
- id: gripper-4
  position: [66.23, 42.91]
  heading: 0.98
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.18
  operating_cost: 0.89
  detection_range: 10.03
- id: lifter-5
  position: [15.34, 6.23]
  heading: -2.18
  speed: 0.78
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 5.59
  operating_cost: 1.83
  detection_range: 13.32
- id: lifter-6
  position: [76.36, 21.59]
  heading: -0.22
  speed: 0.95
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 4.55
  operating_cost: 2.33
  detection_range: 9.28
- id: lifter-7
  position: [35.27, 81.47]
  heading: 1.4
  speed: 0.83
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 4.13
  operating_cost: 1.97
  detection_range: 12.6
- id: gripper-8
  position: [84.79, 15.89]
  heading: -1.79
  speed: 1.58
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 0.82
  detection_range: 8.03
parts:
- id: p0
  position: [27.21, 40.57]
  radius: 1.31
  weight: 0.45
  effort: 0.9
  capability: push
- id: p1
  position: [21.26, 10.52]
  radius: 0.82
  weight: 2.65
  effort: 1.62
  capability: lift
- id: p2
  position: [5.97, 23.67]
  radius: 1.03
  weight: 8.21
  effort: 1.16
  capability: push
- id: p3
  position: [33.07, 86.73]
  radius: 0.58
  weight: 3.73
  effort: 1.29
  capability: push
- id: p4
  position: [65.91, 64.72]
  radius: 1.87
  weight: 1.95
  effort: 0.72
  capability: push
- id: p5
  position: [11.27, 82.08]
  weight: 1.03
  effort: 1.82
  capability: lift
- id: p6
  position: [96.05, 54.24]
  radius: 0.72
  weight: 4.1
  effort: 0.95
  capability: lift
- id: p7
  position: [72.97, 33.14]
  radius: 1.04
  weight: 1.14
  effort: 1.08
  capability: lift
- id: p8
  position: [55.41, 5.94]
  radius: 1.35
  weight: 3.95
  effort: 0.63
  capability: lift
- id: p9
  position: [78.55, 78.8]
  radius: 0.71
  weight: 8.88
  effort: 1.61
  capability: push
- id: p10
  position: [63.88, 96.94]
  radius: 1.94
  weight: 1.51
  effort: 1.13
  capability: lift
- id: p11
  position: [53.68, 50.62]
  radius: 2.0
  weight: 2.44
  effort: 1.8
  capability: push
