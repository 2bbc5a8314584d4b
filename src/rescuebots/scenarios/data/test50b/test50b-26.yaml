name: test50b-26
description: 'generated: graph tree, 4 robots, 6 parts, 7 obstacles, 0 moving'
goal:
  position: [44.49, 31.37]
  radius: 6.45
obstacles:
- id: c0
  shape: circle
  position: [93.76, 36.82]
  radius: 5.76
- id: c1
  shape: circle
  position: [56.25, 7.75]
  radius: 3.91
- id: b2
  shape: rect
  min: [24.81, 57.96]
  max: [31.46, 62.93]
- id: b3
  shape: rect
  min: [33.99, 44.11]
  max: [42.34, 53.13]
- id: c4
  shape: circle
  position: [27.92, 78.8]
  radius: 3.12
- id: c5
  shape: circle
  position: [31.07, 88.75]
  radius: 2.46
- id: c6
  shape: circle
  position: [41.35, 94.41]
  radius: 4.85
robots:
- id: pusher-0
  position: [45.52, 76.12]
  heading: -1.48
  speed: 1.2
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.28
  operating_cost: 0.97
  detection_range: 6.28
- id: gripper-1
  position: [4.26, 92.43]
  heading: -2.72
  speed: 1.5
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.99
  operating_cost: 1.07
  detection_range: 11.37
- id: lifter-2
  position: [37.75, 76.17]
  heading: -1.57
  speed: 0.97
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 5.18
  operating_cost: 2.06
  detection_range: 6.2
- id: allround-3
  position: [73.84, 54.62]
  heading: -2.8
  speed: 0.88
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.59
  operating_cost: 2.9
  detection_range: 8.5
parts:
- id: p0
  position: [52.31, 77.68]
  radius: 1.94
  weight: 0.66
  effort: 1.66
  capability: grip
- id: p1
  position: [88.14, 16.23]
  radius: 1.55
  weight: 4.21
  effort: 1.1
  capability: grip
- id: p2
  position: [81.47, 77.79]
  weight: 0.6
  effort: 0.88
  capability: push
- id: p3
  position: [26.31, 22.91]
  radius: 1.2
  weight: 1.91
  effort: 1.87
  capability: push
- id: p4
  position: [55.34, 24.79]
  radius: 0.73
  weight: 1.14
  effort: 6.47
  capability: grip
- id: p5
  position: [3.61, 19.1]
  radius: 0.63
  weight: 3.86
  effort: 1.64
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p1, p4]
- [p1, p5]
