name: paper50-32
description: 'generated: graph tree, 6 robots, 9 parts, 5 obstacles, 3 moving'
goal:
  position: [38.76, 60.21]
  radius: 7.81
obstacles:
- id: b0
  shape: rect
  min: [74.24, 35.29]
  max: [85.19, 43.83]
- id: b1
  shape: rect
  min: [4.75, 81.68]
  max: [14.57, 90.19]
- id: c3
  shape: circle
  position: [56.57, 77.57]
  radius: 3.02
- id: c4
  shape: circle
  position: [94.65, 37.43]
  radius: 3.81
- id: c5
  shape: circle
  position: [74.1, 9.85]
  radius: 2.51
dynamic_obstacles:
- id: d0
  position: [7.06, 39.13]
  radius: 1.27
  speed: 0.7
  heading: -0.77
- id: d1
  position: [84.55, 32.19]
  radius: 1.46
  speed: 0.49
  heading: -1.1
- id: d2
  position: [49.45, 37.42]
  radius: 2.43
  speed: 0.74
  heading: 2.41
robots:
- id: pusher-0
  position: [24.78, 16.67]
  heading: -0.12
  speed: 0.88
  turn_rate: 0.6
  capabilities: [push]
  capacity: 2.15
  operating_cost: 1.19
  detection_range: 13.07
- id: gripper-1
  position: [15.15, 67.73]
  heading: -0.21
  speed: 1.59
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.13
  operating_cost: 1.2
  detection_range: 11.84
- id: pusher-2
  position: [94.4, 5.71]
  heading: 2.91
  speed: 1.19
  turn_rate: 0.35
  capabilities: [push]
  capacity: 2.92
  operating_cost: 1.19
  detection_range: 10.07
- id: lifter-3
  position: [81.44, 61.82]
  heading: -1.12
  speed: 0.77
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 4.68
  operating_cost: 2.2
  detection_range: 6.48
- id: lifter-4
  position: [14.54, 55.51]
  heading: 0.26
  speed: 0.75
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 4.32
  operating_cost: 2.35
  detection_range: 10.8
- id: allround-5
  position: [45.27, 33.4]
  heading: 2.9
  speed: 1.07
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 2.6
  detection_range: 11.85
parts:
- id: p0
  position: [82.77, 26.57]
  radius: 1.49
  weight: 1.27
  effort: 1.82
  capability: grip
- id: p1
  position: [73.31, 55.88]
  radius: 1.81
  weight: 2.88
  effort: 1.22
  capability: grip
- id: p2
  position: [40.13, 88.24]
  radius: 1.77
  weight: 6.71
  effort: 1.62
  capability: lift
- id: p3
  position: [68.8, 52.22]
  radius: 1.61
  weight: 4.18
  effort: 1.17
  capability: lift
- id: p4
  position: [66.72, 14.01]
  radius: 1.48
  weight: 0.81
  capability: grip
- id: p5
  position: [88.51, 21.81]
  radius: 1.91
  weight: 5.91
  effort: 1.88
  capability: lift
- id: p6
  position: [47.0, 47.16]
  radius: 1.38
  weight: 4.05
  effort: 0.67
  capability: push
- id: p7
  position: [66.0, 30.56]
  radius: 0.82
  weight: 1.79
  effort: 1.46
  capability: push
- id: p8
  position: [60.87, 5.54]
  radius: 1.3
  weight: 0.6
  effort: 0.83
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p0, p4]
- [p1, p5]
- [p1, p6]
- [p0, p7]
- [p2, p8]
