name: test50c-38
description: 'generated: graph tree, 4 robots, 9 parts, 5 obstacles, 2 moving'
goal:
  position: [51.23, 41.3]
  radius: 5.8
obstacles:
- id: c0
  shape: circle
  position: [89.02, 91.23]
  radius: 5.0
- id: b2
  shape: rect
  min: [14.52, 13.86]
  max: [27.44, 23.32]
- id: c3
  shape: circle
  position: [78.27, 57.35]
  radius: 2.04
- id: c4
  shape: circle
  position: [50.93, 24.27]
  radius: 3.97
- id: c5
  shape: circle
  position: [55.94, 91.74]
  radius: 2.22
dynamic_obstacles:
- id: d0
  position: [85.14, 69.88]
  radius: 1.48
  speed: 0.71
  heading: 1.15
- id: d1
  position: [48.9, 87.7]
  radius: 1.1
  speed: 0.72
  heading: -2.82
robots:
- id: lifter-0
  position: [35.82, 3.78]
  heading: 0.79
  speed: 0.93
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 5.31
  operating_cost: 1.99
  detection_range: 12.71
- id: pusher-1
  position: [26.47, 31.31]
  heading: 0.2
  speed: 1.09
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.39
  operating_cost: 0.86
  detection_range: 12.07
- id: allround-2
  position: [56.56, 50.26]
  heading: 2.96
  speed: 1.14
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 3.38
  operating_cost: 3.23
  detection_range: 6.23
- id: gripper-3
  position: [43.96, 30.38]
  heading: -0.25
  speed: 1.48
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 0.98
  detection_range: 8.26
parts:
- id: p0
  position: [42.81, 4.75]
  radius: 0.81
  weight: 1.01
  effort: 0.66
  capability: lift
- id: p1
  position: [93.22, 16.41]
  radius: 0.95
  weight: 4.11
  effort: 1.98
  capability: push
- id: p2
  position: [33.32, 32.03]
  radius: 1.27
  weight: 5.21
  capability: push
- id: p3
  position: [36.2, 53.33]
  radius: 0.53
  weight: 2.0
  effort: 4.49
  capability: grip
- id: p4
  position: [36.48, 27.0]
  radius: 0.64
  weight: 5.51
  effort: 1.86
  capability: push
- id: p5
  position: [71.21, 78.82]
  radius: 1.5
  weight: 6.42
  effort: 1.45
  capability: push
- id: p6
  position: [3.71, 22.07]
  radius: 1.28
  weight: 0.58
  effort: 1.43
  capability: push
- id: p7
  position: [42.77, 86.55]
  radius: 1.18
  weight: 1.27
  effort: 0.64
  capability: push
- id: p8
  position: [63.55, 30.89]
  radius: 2.0
  weight: 1.94
  effort: 1.71
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p0, p4]
- [p2, p5]
- [p1, p6]
- [p5, p7]
- [p0, p8]
