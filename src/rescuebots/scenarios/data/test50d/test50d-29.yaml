name: test50d-29
description: 'generated: graph none, 6 robots, 10 parts, 7 obstacles, 0 moving'
goal:
  position: [44.77, 45.47]
  radius: 7.05
obstacles:
- id: b1
  shape: rect
  min: [68.56, 39.13]
  max: [74.93, 52.61]
- id: c2
  shape: circle
  position: [28.39, 6.3]
  radius: 3.6
- id: b3
  shape: rect
  min: [68.17, 62.73]
  max: [79.0, 65.36]
- id: c4
  shape: circle
  position: [37.95, 5.3]
  radius: 3.25
- id: b5
  shape: rect
  min: [80.37, 36.71]
  max: [85.42, 43.06]
- id: c6
  shape: circle
  position: [21.81, 22.69]
  radius: 2.64
- id: b7
  shape: rect
  min: [81.93, 82.5]
  max: [91.56, 91.73]
robots:
- id: lifter-0
  position: [16.95, 30.89]
  heading: 1.34
  speed: 0.88
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.26
  operating_cost: 1.94
  detection_range: 12.25
- id: pusher-1
  position: [49.22, 65.12]
  heading: 1.29
  speed: 1.16
  turn_rate: 0.65
  capabilities: [push]
  capacity: 3.75
  operating_cost: 0.86
  detection_range: 10.42
- id: allround-2
  position: [64.09, 43.97]
  heading: -0.09
  turn_rate: 0.79
  capabilities: [push, grip, lift]
  capacity: 3.48
  operating_cost: 3.33
  detection_range: 13.64
- id: gripper-3
  position: [91.15, 53.97]
  heading: 2.76
  speed: 1.59
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 0.82
  detection_range: 7.41
- id: gripper-4
  position: [42.43, 38.29]
  heading: 1.2
  speed: 1.35
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.7
  operating_cost: 1.13
  detection_range: 10.3
- id: pusher-5
  position: [36.43, 82.77]
  heading: 2.99
  speed: 0.85
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.44
  operating_cost: 0.9
  detection_range: 11.87
parts:
- id: p0
  position: [95.61, 3.69]
  radius: 0.81
  weight: 1.18
  effort: 1.95
  capability: grip
- id: p1
  position: [58.53, 20.48]
  radius: 1.48
  weight: 1.4
  effort: 6.79
  capability: push
- id: p2
  position: [90.36, 11.78]
  radius: 1.91
  weight: 3.9
  effort: 1.73
  capability: push
- id: p3
  position: [22.32, 36.45]
  radius: 0.58
  weight: 5.85
  effort: 1.53
  capability: push
- id: p4
  position: [93.69, 39.13]
  radius: 1.92
  weight: 1.08
  effort: 5.1
  capability: grip
- id: p5
  position: [91.35, 28.16]
  radius: 1.2
  weight: 1.69
  effort: 1.71
  capability: grip
- id: p6
  position: [17.82, 68.03]
  radius: 0.91
  weight: 0.93
  effort: 4.76
  capability: grip
- id: p7
  position: [40.09, 59.77]
  radius: 1.95
  weight: 5.47
  effort: 1.45
  capability: push
- id: p8
  position: [66.03, 69.57]
  radius: 1.39
  weight: 1.73
  effort: 6.05
  capability: push
- id: p9
  position: [66.82, 88.82]
  radius: 1.5
  weight: 1.58
  effort: 0.58
  capability: lift
