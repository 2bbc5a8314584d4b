name: paper50-04
description: 'generated: graph random, 8 robots, 6 parts, 6 obstacles, 0 moving'
goal:
  position: [54.34, 67.0]
  radius: 5.67
obstacles:
- id: c0
  shape: circle
  position: [12.6, 82.17]
  radius: 3.26
- id: c1
  shape: circle
  position: [15.35, 88.86]
  radius: 5.92
- id: c2
  shape: circle
  position: [78.15, 63.8]
  radius: 5.42
- id: c4
  shape: circle
  position: [66.24, 88.8]
  radius: 2.12
- id: c5
  shape: circle
  position: [23.93, 21.89]
  radius: 3.04
- id: b6
  shape: rect
  min: [85.25, 15.18]
  max: [88.02, 18.2]
robots:
- id: pusher-0
  position: [65.33, 8.77]
  heading: -3.07
  speed: 1.15
  turn_rate: 0.57
  capabilities: [push]
  capacity: 3.29
  operating_cost: 0.98
  detection_range: 6.16
- id: pusher-1
  position: [22.06, 70.01]
  heading: -1.35
  speed: 1.17
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.22
  operating_cost: 1.07
  detection_range: 7.91
- id: gripper-2
  position: [89.25, 59.05]
  heading: 1.28
  speed: 1.5
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 1.14
  detection_range: 13.4
- id: allround-3
  position: [36.0, 88.95]
  heading: -0.75
  speed: 1.1
  turn_rate: 0.53
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.75
  detection_range: 6.34
- id: pusher-4
  position: [81.07, 74.98]
  heading: 0.82
  speed: 0.88
  turn_rate: 0.32
  capabilities: [push]
  capacity: 2.9
  operating_cost: 1.0
  detection_range: 12.51
- id: allround-5
  position: [23.74, 58.09]
  heading: 0.14
  speed: 0.83
  turn_rate: 0.38
  capabilities: [push, grip, lift]
  capacity: 2.82
  operating_cost: 3.13
  detection_range: 10.71
- id: lifter-6
  position: [34.7, 29.41]
  heading: 3.06
  speed: 0.76
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 5.62
  operating_cost: 2.29
  detection_range: 8.3
- id: allround-7
  position: [93.59, 82.34]
  heading: 2.33
  speed: 1.02
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 2.21
  operating_cost: 3.42
  detection_range: 11.65
parts:
- id: p0
  position: [3.58, 27.74]
  radius: 0.82
  weight: 8.34
  effort: 1.78
  capability: push
- id: p1
  position: [4.47, 51.7]
  radius: 0.89
  weight: 3.97
  effort: 1.38
  capability: push
- id: p2
  position: [58.75, 5.94]
  radius: 1.29
  weight: 0.88
  effort: 0.88
  capability: push
- id: p3
  position: [85.8, 85.23]
  radius: 0.69
  weight: 3.03
  effort: 0.78
  capability: lift
- id: p4
  position: [34.09, 17.34]
  radius: 1.29
  weight: 4.56
  effort: 1.7
  capability: push
- id: p5
  position: [25.69, 77.87]
  radius: 1.72
  weight: 5.24
  effort: 1.98
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p2, p4]
- [p3, p5]
- [p4, p5]
- [p2, p1]
- [p4, p0]
