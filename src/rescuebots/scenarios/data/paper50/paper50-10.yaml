name: paper50-10
description: 'generated: graph random, 8 robots, 11 parts, 6 obstacles, 0 moving'
goal:
  position: [37.93, 64.99]
  radius: 5.88
obstacles:
- id: c0
  shape: circle
  position: [37.28, 50.71]
  radius: 3.5
- id: c1
  shape: circle
  position: [13.72, 83.25]
  radius: 5.82
- id: b2
  shape: rect
  min: [34.52, 7.5]
  max: [40.71, 18.13]
- id: b3
  shape: rect
  min: [2.13, 38.83]
  max: [7.55, 41.07]
- id: c4
  shape: circle
  position: [33.55, 4.33]
  radius: 3.81
- id: b5
  shape: rect
  min: [25.09, 21.8]
  max: [27.13, 25.86]
robots:
- id: pusher-0
  position: [55.91, 96.77]
  heading: 2.03
  speed: 0.95
  turn_rate: 0.78
  capabilities: [push]
  capacity: 2.18
  operating_cost: 1.14
  detection_range: 6.01
- id: allround-1
  position: [60.14, 15.17]
  heading: 1.97
  speed: 0.88
  turn_rate: 0.52
  capabilities: [push, grip, lift]
  capacity: 2.09
  operating_cost: 3.17
  detection_range: 6.78
- id: gripper-2
  position: [78.67, 47.43]
  heading: -1.03
  speed: 1.03
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 1.19
  detection_range: 12.79
- id: lifter-3
  position: [57.12, 72.89]
  heading: -0.87
  speed: 0.78
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 4.98
  operating_cost: 1.87
  detection_range: 11.5
- id: allround-4
  position: [28.77, 52.26]
  heading: -2.29
  speed: 1.07
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.65
  operating_cost: 3.4
  detection_range: 11.37
- id: lifter-5
  position: [98.05, 17.67]
  heading: 1.9
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 5.2
  operating_cost: 1.89
  detection_range: 13.62
- id: lifter-6
  position: [49.27, 15.7]
  heading: -0.21
  turn_rate: 0.8
  capabilities: [lift, push]
  capacity: 3.64
  operating_cost: 1.74
  detection_range: 7.5
- id: gripper-7
  position: [28.33, 15.76]
  heading: 0.04
  speed: 1.56
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 0.85
  detection_range: 6.12
parts:
- id: p0
  position: [33.96, 38.98]
  radius: 1.84
  weight: 4.78
  effort: 1.67
  capability: lift
- id: p1
  position: [9.72, 29.1]
  radius: 1.67
  weight: 6.87
  effort: 1.42
  capability: lift
- id: p2
  position: [58.41, 17.11]
  radius: 1.21
  weight: 1.67
  effort: 1.59
  capability: grip
- id: p3
  position: [75.99, 19.19]
  radius: 0.51
  weight: 5.95
  effort: 1.9
  capability: lift
- id: p4
  position: [68.81, 48.3]
  radius: 0.72
  weight: 1.95
  effort: 0.74
  capability: lift
- id: p5
  position: [46.81, 74.36]
  radius: 0.96
  weight: 7.07
  effort: 0.66
  capability: push
- id: p6
  position: [26.29, 38.15]
  radius: 1.82
  weight: 5.96
  effort: 0.79
  capability: lift
- id: p7
  position: [55.08, 25.99]
  radius: 1.18
  weight: 1.75
  effort: 1.88
  capability: lift
- id: p8
  position: [86.54, 38.72]
  radius: 1.6
  weight: 1.42
  effort: 0.94
  capability: grip
- id: p9
  position: [47.5, 49.48]
  radius: 1.04
  weight: 1.63
  effort: 1.54
  capability: lift
- id: p10
  position: [56.15, 45.2]
  radius: 1.46
  weight: 0.56
  effort: 1.91
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
- [p4, p5]
- [p5, p6]
- [p4, p7]
- [p6, p8]
- [p1, p9]
- [p5, p10]
- [p9, p4]
- [p4, p8]
- [p4, p6]
- [p10, p4]
- [p10, p7]
