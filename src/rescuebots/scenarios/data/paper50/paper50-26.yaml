name: paper50-26
description: 'generated: graph tree, 9 robots, 5 parts, 10 obstacles, 1 moving'
goal:
  position: [65.05, 50.22]
  radius: 6.28
obstacles:
- id: b0
  shape: rect
  min: [81.21, 57.35]
  max: [90.36, 70.38]
- id: c1
  shape: circle
  position: [96.11, 11.39]
  radius: 3.15
- id: c2
  shape: circle
  position: [89.58, 70.83]
  radius: 3.87
- id: c3
  shape: circle
  position: [87.99, 63.43]
  radius: 4.77
- id: c4
  shape: circle
  position: [46.58, 30.87]
  radius: 4.21
- id: c5
  shape: circle
  position: [86.02, 74.84]
  radius: 3.18
- id: c6
  shape: circle
  position: [96.42, 66.75]
  radius: 2.32
- id: c7
  shape: circle
  position: [87.48, 36.22]
  radius: 5.15
- id: b9
  shape: rect
  min: [19.13, 52.11]
  max: [30.25, 55.78]
- id: b10
  shape: rect
  min: [42.83, 69.74]
  max: [48.34, 77.94]
dynamic_obstacles:
- id: d0
  position: [41.88, 17.11]
  radius: 2.5
  speed: 0.34
  heading: -0.35
robots:
- id: allround-0
  position: [23.21, 17.43]
  heading: 1.39
  speed: 1.16
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 2.36
  operating_cost: 3.11
  detection_range: 12.89
- id: lifter-1
  position: [10.6, 64.29]
  heading: -0.01
  speed: 0.64
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 5.78
  operating_cost: 1.81
  detection_range: 6.97
- id: gripper-2
  position: [32.76, 73.73]
  heading: -0.58
  speed: 1.41
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.47
  operating_cost: 1.01
  detection_range: 9.57
- id: pusher-3
  position: [84.58, 92.16]
  heading: 1.7
  speed: 0.81
  turn_rate: 0.74
  capabilities: [push]
  capacity: 2.62
  operating_cost: 0.85
  detection_range: 11.72
- id: allround-4
  position: [2.41, 56.26]
  heading: 0.22
  speed: 1.12
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 3.4
  operating_cost: 3.08
  detection_range: 6.48
- id: gripper-5
  position: [73.41, 90.43]
  heading: -1.55
  speed: 1.1
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.81
  detection_range: 13.76
- id: gripper-6
  position: [90.21, 4.46]
  heading: 0.88
  speed: 1.16
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 0.99
  detection_range: 9.32
- id: gripper-7
  position: [84.61, 45.52]
  heading: -1.14
  speed: 1.26
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 1.17
  detection_range: 10.63
- id: allround-8
  position: [29.98, 6.72]
  heading: -2.67
  speed: 0.82
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.7
  operating_cost: 2.58
  detection_range: 9.19
parts:
- id: p0
  position: [46.85, 45.93]
  radius: 1.17
  weight: 4.9
  effort: 1.26
  capability: grip
- id: p1
  position: [73.56, 11.93]
  radius: 1.29
  weight: 4.07
  effort: 0.62
  capability: lift
- id: p2
  position: [78.41, 91.53]
  radius: 0.94
  weight: 1.72
  effort: 1.43
  capability: grip
- id: p3
  position: [6.79, 87.42]
  radius: 1.45
  weight: 3.5
  effort: 3.28
  capability: lift
- id: p4
  position: [26.23, 90.56]
  radius: 0.69
  weight: 4.44
  effort: 0.76
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
