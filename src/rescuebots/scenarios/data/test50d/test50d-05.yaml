name: test50d-05
description: 'generated: graph none, 5 robots, 6 parts, 10 obstacles, 1 moving'
goal:
  position: [50.91, 44.91]
  radius: 7.31
obstacles:
- id: b0
  shape: rect
  min: [72.61, 31.94]
  max: [82.33, 37.89]
- id: c1
  shape: circle
  position: [63.22, 87.49]
  radius: 3.95
- id: c2
  shape: circle
  position: [30.05, 38.14]
  radius: 5.72
- id: b3
  shape: rect
  min: [2.26, 78.59]
  max: [10.05, 81.6]
- id: c4
  shape: circle
  position: [22.64, 39.02]
  radius: 5.81
- id: b5
  shape: rect
  min: [44.94, 72.91]
  max: [51.28, 78.99]
- id: b6
  shape: rect
  min: [84.33, 11.09]
  max: [96.23, 16.09]
- id: b7
  shape: rect
  min: [19.35, 5.37]
  max: [24.14, 15.46]
- id: b8
  shape: rect
  min: [67.71, 76.91]
  max: [79.13, 82.53]
- id: b9
  shape: rect
  min: [16.33, 72.32]
  max: [29.25, 79.68]
dynamic_obstacles:
- id: d0
  position: [82.02, 41.6]
  radius: 2.31
  speed: 0.28
  heading: 2.06
robots:
- id: gripper-0
  position: [78.13, 13.73]
  heading: 2.64
  speed: 1.29
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 1.19
  detection_range: 7.09
- id: lifter-1
  position: [93.66, 62.14]
  heading: -1.44
  speed: 0.91
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.85
  operating_cost: 1.74
  detection_range: 7.49
- id: allround-2
  position: [47.36, 62.7]
  heading: -1.9
  speed: 0.95
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.35
  operating_cost: 3.0
  detection_range: 9.3
- id: pusher-3
  position: [48.2, 29.45]
  heading: 0.84
  speed: 1.25
  turn_rate: 0.72
  capabilities: [push]
  capacity: 2.23
  operating_cost: 0.86
  detection_range: 13.39
- id: pusher-4
  position: [35.61, 53.98]
  heading: -1.41
  speed: 0.94
  turn_rate: 0.68
  capabilities: [push]
  capacity: 2.6
  operating_cost: 0.94
  detection_range: 7.03
parts:
- id: p0
  position: [43.11, 67.35]
  radius: 1.32
  weight: 0.55
  effort: 1.94
  capability: push
- id: p1
  position: [7.8, 73.38]
  radius: 0.57
  weight: 5.34
  effort: 1.17
  capability: push
- id: p2
  position: [40.54, 26.43]
  radius: 0.56
  effort: 0.79
  capability: push
- id: p3
  position: [15.22, 9.19]
  radius: 0.9
  weight: 0.53
  effort: 0.77
  capability: lift
- id: p4
  position: [39.68, 5.03]
  radius: 1.22
  weight: 1.72
  effort: 1.62
  capability: grip
- id: p5
  position: [57.9, 16.26]
  radius: 0.88
  weight: 0.82
  effort: 1.27
  capability: grip
