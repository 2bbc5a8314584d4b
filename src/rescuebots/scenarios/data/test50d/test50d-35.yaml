name: test50d-35
description: 'generated: graph none, 8 robots, 12 parts, 7 obstacles, 0 moving'
goal:
  position: [64.15, 61.14]
  radius: 6.04
obstacles:
- id: b0
  shape: rect
  min: [22.24, 34.47]
  max: [26.52, 47.39]
- id: c1
  shape: circle
  position: [7.01, 68.94]
  radius: 4.41
- id: c2
  shape: circle
  position: [16.97, 72.69]
  radius: 3.59
- id: c3
  shape: circle
  position: [66.69, 11.04]
  radius: 4.79
- id: b4
  shape: rect
  min: [64.81, 10.08]
  max: [68.4, 21.38]
- id: b5
  shape: rect
  min: [7.34, 13.95]
  max: [20.5, 17.44]
- id: c6
  shape: circle
  position: [30.0, 14.55]
  radius: 5.42
robots:
- id: allround-0
  position: [23.92, 3.94]
  heading: -0.62
  speed: 0.9
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.48
  operating_cost: 3.26
  detection_range: 8.34
- id: gripper-1
  position: [56.09, 74.57]
  heading: -0.68
  speed: 1.06
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.08
  operating_cost: 0.83
  detection_range: 6.59
- id: allround-2
  position: [96.02, 8.86]
  heading: 1.57
  speed: 1.12
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 3.34
  operating_cost: 3.3
  detection_range: 10.81
- id: gripper-3
  position: [94.68, 49.64]
  heading: -3.03
  speed: 1.34
  turn_rate: 0.3
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 1.15
  detection_range: 11.39
- id: allround-4
  position: [88.14, 80.76]
  heading: 0.68
  speed: 0.91
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.48
  operating_cost: 3.35
  detection_range: 8.31
- id: pusher-5
  position: [45.35, 20.32]
  heading: -0.8
  speed: 0.96
  turn_rate: 0.51
  capabilities: [push]
  capacity: 2.81
  operating_cost: 0.81
  detection_range: 10.42
- id: lifter-6
  position: [87.27, 68.94]
  heading: -0.81
  speed: 0.91
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 3.87
  operating_cost: 1.65
  detection_range: 11.63
- id: pusher-7
  position: [94.92, 40.23]
  heading: 2.79
  speed: 1.28
  turn_rate: 0.43
  capabilities: [push]
  capacity: 3.39
  operating_cost: 1.13
  detection_range: 11.3
parts:
- id: p0
  position: [93.26, 89.73]
  radius: 1.49
  weight: 4.07
  effort: 0.9
  capability: lift
- id: p1
  position: [34.03, 48.35]
  radius: 0.62
  weight: 3.69
  effort: 1.37
  capability: push
- id: p2
  position: [12.27, 2.7]
  radius: 1.36
  weight: 0.49
  effort: 1.69
  capability: grip
- id: p3
  position: [94.17, 18.34]
  radius: 0.71
  weight: 3.78
  effort: 1.2
  capability: push
- id: p4
  position: [7.69, 87.88]
  radius: 0.88
  weight: 3.42
  effort: 1.46
  capability: grip
- id: p5
  position: [25.68, 63.08]
  radius: 1.22
  weight: 4.41
  effort: 1.96
  capability: push
- id: p6
  position: [79.58, 16.66]
  radius: 1.62
  weight: 5.06
  effort: 1.05
  capability: grip
- id: p7
  position: [82.93, 9.22]
  radius: 1.98
  weight: 1.8
  effort: 1.61
  capability: lift
- id: p8
  position: [38.27, 58.2]
  radius: 1.8
  weight: 0.83
  effort: 1.13
  capability: push
- id: p9
  position: [17.04, 64.12]
  radius: 1.22
  weight: 1.76
  effort: 0.51
  capability: lift
- id: p10
  position: [28.35, 66.48]
  radius: 0.73
  weight: 5.34
  effort: 1.01
  capability: push
- id: p11
  position: [75.14, 22.4]
  radius: 1.61
  weight: 0.8
  effort: 0.91
  capability: push
