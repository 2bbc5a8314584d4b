name: test50b-15
description: 'generated: graph star, 7 robots, 3 parts, 3 obstacles, 0 moving'
goal:
  position: [38.43, 33.06]
  radius: 7.06
obstacles:
- id: c0
  shape: circle
  position: [59.3, 35.56]
  radius: 5.63
- id: b2
  shape: rect
  min: [26.31, 14.09]
  max: [38.36, 21.1]
- id: b3
  shape: rect
  min: [33.02, 2.24]
  max: [39.96, 15.38]
robots:
- id: lifter-0
  position: [61.74, 71.65]
  heading: 2.69
  speed: 0.94
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 3.72
  operating_cost: 2.12
  detection_range: 6.03
- id: allround-1
  position: [13.23, 75.25]
  heading: 2.31
  speed: 0.98
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.27
  operating_cost: 2.51
  detection_range: 12.69
- id: allround-2
  position: [62.1, 58.82]
  heading: -1.81
  speed: 0.88
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 3.34
  operating_cost: 3.58
  detection_range: 11.94
- id: pusher-3
  position: [43.62, 47.5]
  heading: -1.59
  speed: 0.92
  turn_rate: 0.44
  capabilities: [push]
  capacity: 2.43
  operating_cost: 1.02
  detection_range: 9.03
- id: lifter-4
  position: [68.07, 97.12]
  heading: -1.7
  speed: 0.86
  turn_rate: 0.44
  capabilities: [lift, push]
  capacity: 4.99
  operating_cost: 2.38
  detection_range: 11.79
- id: pusher-5
  position: [93.86, 26.47]
  heading: -2.38
  speed: 1.24
  turn_rate: 0.36
  capabilities: [push]
  capacity: 2.76
  operating_cost: 1.04
  detection_range: 9.46
- id: gripper-6
  position: [88.69, 77.75]
  heading: -0.19
  speed: 1.36
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 0.9
  detection_range: 8.92
parts:
- id: p0
  position: [70.77, 23.67]
  radius: 1.13
  weight: 6.58
  effort: 0.65
  capability: lift
- id: p1
  position: [15.98, 10.29]
  radius: 0.85
  weight: 2.26
  effort: 0.68
  capability: push
- id: p2
  position: [22.28, 53.58]
  radius: 1.76
  weight: 8.29
  effort: 1.23
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
