name: test50-15
description: 'generated: graph star, 5 robots, 7 parts, 6 obstacles, 0 moving'
goal:
  position: [56.11, 56.14]
  radius: 5.76
obstacles:
- id: b0
  shape: rect
  min: [30.23, 49.4]
  max: [35.12, 57.14]
- id: c1
  shape: circle
  position: [18.64, 29.71]
  radius: 5.83
- id: b2
  shape: rect
  min: [24.01, 23.99]
  max: [34.5, 34.28]
- id: c4
  shape: circle
  position: [33.91, 31.64]
  radius: 5.69
- id: b5
  shape: rect
  min: [32.7, 59.73]
  max: [40.63, 70.94]
- id: c7
  shape: circle
  position: [47.7, 25.02]
  radius: 2.43
robots:
- id: gripper-0
  position: [5.43, 51.18]
  heading: -1.08
  speed: 1.41
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 0.81
  detection_range: 10.47
- id: lifter-1
  position: [83.86, 80.12]
  heading: -1.47
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 5.95
  operating_cost: 1.83
  detection_range: 10.14
- id: pusher-2
  position: [72.57, 34.86]
  heading: -1.57
  speed: 1.17
  turn_rate: 0.33
  capabilities: [push]
  capacity: 3.8
  operating_cost: 0.98
  detection_range: 10.8
- id: allround-3
  position: [8.6, 27.25]
  heading: 2.38
  speed: 0.84
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.07
  operating_cost: 2.41
  detection_range: 9.43
- id: allround-4
  position: [4.02, 96.32]
  heading: 0.26
  speed: 1.12
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 3.36
  operating_cost: 2.51
  detection_range: 11.76
parts:
- id: p0
  position: [3.96, 10.74]
  radius: 1.7
  weight: 2.49
  effort: 0.81
  capability: lift
- id: p1
  position: [82.74, 60.28]
  radius: 1.95
  weight: 1.12
  effort: 1.99
  capability: lift
- id: p2
  position: [20.04, 75.9]
  radius: 0.75
  weight: 5.48
  effort: 0.56
  capability: push
- id: p3
  position: [50.69, 88.7]
  radius: 1.12
  weight: 6.66
  effort: 0.82
  capability: push
- id: p4
  position: [29.69, 74.92]
  radius: 1.46
  weight: 4.99
  effort: 1.84
  capability: lift
- id: p5
  position: [96.42, 50.4]
  radius: 0.53
  weight: 1.97
  effort: 5.8
  capability: push
- id: p6
  position: [71.44, 8.42]
  radius: 0.85
  weight: 1.15
  effort: 1.22
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
