name: test50e-15
description: 'generated: graph star, 8 robots, 7 parts, 9 obstacles, 1 moving'
goal:
  position: [39.32, 64.35]
  radius: 7.82
obstacles:
- id: b0
  shape: rect
  min: [64.9, 65.02]
  max: [75.74, 76.17]
- id: b1
  shape: rect
  min: [38.13, 81.66]
  max: [50.73, 92.45]
- id: c2
  shape: circle
  position: [64.28, 67.21]
  radius: 5.58
- id: b4
  shape: rect
  min: [14.74, 26.4]
  max: [23.69, 32.74]
- id: c5
  shape: circle
  position: [56.77, 66.09]
  radius: 4.54
- id: b6
  shape: rect
  min: [11.35, 78.19]
  max: [19.24, 84.66]
- id: b7
  shape: rect
  min: [78.55, 72.22]
  max: [80.67, 85.69]
- id: b8
  shape: rect
  min: [55.59, 58.33]
  max: [59.74, 64.18]
- id: b9
  shape: rect
  min: [87.63, 62.52]
  max: [95.86, 68.65]
dynamic_obstacles:
- id: d0
  position: [91.8, 18.17]
  radius: 2.32
  speed: 0.2
  heading: -0.48
robots:
- id: gripper-0
  position: [66.41, 79.11]
  heading: 0.76
  speed: 1.45
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.42
  operating_cost: 1.13
  detection_range: 6.5
- id: gripper-1
  position: [8.47, 26.79]
  heading: 0.04
  speed: 1.09
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.94
  detection_range: 10.6
- id: pusher-2
  position: [96.98, 10.6]
  heading: 0.88
  speed: 0.92
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.81
  operating_cost: 1.19
  detection_range: 11.44
- id: lifter-3
  position: [92.66, 93.65]
  heading: 1.86
  speed: 0.77
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 3.1
  operating_cost: 2.34
  detection_range: 10.19
- id: lifter-4
  position: [76.79, 17.23]
  heading: 1.09
  speed: 0.68
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 5.71
  operating_cost: 2.14
  detection_range: 6.25
- id: lifter-5
  position: [93.09, 3.22]
  heading: 0.18
  speed: 0.71
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 4.68
  operating_cost: 1.96
  detection_range: 8.38
- id: allround-6
  position: [9.08, 17.73]
  heading: 2.97
  speed: 1.15
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.81
  operating_cost: 3.52
  detection_range: 11.4
- id: allround-7
  position: [80.34, 14.33]
  heading: -3.05
  speed: 0.93
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.5
  operating_cost: 2.8
  detection_range: 8.04
parts:
- id: p0
  position: [54.7, 94.98]
  radius: 1.53
  weight: 1.75
  effort: 1.6
  capability: grip
- id: p1
  position: [94.35, 54.79]
  radius: 1.25
  weight: 1.57
  effort: 1.65
  capability: grip
- id: p2
  position: [87.04, 83.16]
  radius: 1.17
  weight: 4.34
  effort: 1.44
  capability: lift
- id: p3
  position: [28.24, 90.82]
  radius: 1.46
  weight: 5.4
  effort: 2.02
  capability: lift
- id: p4
  position: [7.92, 7.8]
  radius: 0.75
  weight: 8.06
  effort: 1.4
  capability: push
- id: p5
  position: [8.41, 36.81]
  radius: 1.42
  weight: 5.0
  effort: 0.6
  capability: push
- id: p6
  position: [65.44, 16.23]
  radius: 0.83
  weight: 0.43
  effort: 1.36
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
