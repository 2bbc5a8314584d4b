name: test50b-45
description: 'generated: graph star, 4 robots, 11 parts, 8 obstacles, 1 moving'
goal:
  position: [55.2, 53.57]
  radius: 6.54
obstacles:
- id: c0
  shape: circle
  position: [85.91, 35.61]
  radius: 5.73
- id: c2
  shape: circle
  position: [10.37, 57.22]
  radius: 2.36
- id: b4
  shape: rect
  min: [45.62, 18.76]
  max: [53.27, 27.76]
- id: b5
  shape: rect
  min: [10.6, 5.6]
  max: [13.71, 12.27]
- id: b6
  shape: rect
  min: [85.53, 66.02]
  max: [92.72, 69.45]
- id: c7
  shape: circle
  position: [8.15, 46.6]
  radius: 5.27
- id: b8
  shape: rect
  min: [27.88, 94.21]
  max: [37.59, 98.01]
- id: c9
  shape: circle
  position: [36.52, 62.85]
  radius: 2.4
dynamic_obstacles:
- id: d0
  position: [96.0, 77.96]
  radius: 2.03
  speed: 0.48
  heading: 0.2
robots:
- id: allround-0
  position: [79.84, 68.72]
  heading: 0.93
  speed: 0.82
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 3.49
  detection_range: 9.32
- id: lifter-1
  position: [57.76, 19.87]
  heading: 1.84
  speed: 0.97
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 5.58
  operating_cost: 1.84
  detection_range: 8.83
- id: pusher-2
  position: [19.54, 25.11]
  heading: 3.1
  speed: 0.85
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.81
  operating_cost: 0.9
  detection_range: 7.19
- id: gripper-3
  position: [47.84, 68.3]
  heading: -2.3
  speed: 1.55
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.25
  operating_cost: 1.12
  detection_range: 9.38
parts:
- id: p0
  position: [22.13, 45.77]
  radius: 0.58
  weight: 0.44
  effort: 1.95
  capability: push
- id: p1
  position: [39.11, 12.98]
  radius: 1.58
  weight: 2.76
  effort: 1.45
  capability: lift
- id: p2
  position: [65.2, 22.21]
  radius: 1.02
  weight: 1.23
  effort: 1.25
  capability: push
- id: p3
  position: [95.25, 44.07]
  radius: 0.63
  weight: 5.58
  effort: 0.92
  capability: push
- id: p4
  position: [19.13, 96.33]
  radius: 1.98
  weight: 2.12
  effort: 0.76
  capability: grip
- id: p5
  position: [54.44, 95.73]
  radius: 0.82
  weight: 2.86
  effort: 1.32
  capability: push
- id: p6
  position: [26.65, 31.53]
  radius: 0.9
  weight: 4.67
  effort: 2.71
  capability: lift
- id: p7
  position: [44.06, 64.26]
  radius: 1.41
  weight: 4.41
  effort: 0.61
  capability: grip
- id: p8
  position: [92.51, 93.62]
  radius: 1.08
  weight: 7.52
  effort: 0.9
  capability: lift
- id: p9
  position: [58.81, 90.3]
  radius: 1.67
  weight: 2.08
  effort: 1.69
  capability: push
- id: p10
  position: [18.73, 7.63]
  radius: 0.6
  effort: 0.71
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
