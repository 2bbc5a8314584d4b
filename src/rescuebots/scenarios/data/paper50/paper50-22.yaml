name: paper50-22
description: 'generated: graph random, 6 robots, 5 parts, 4 obstacles, 2 moving'
goal:
  position: [69.32, 38.98]
  radius: 7.06
obstacles:
- id: b0
  shape: rect
  min: [43.68, 30.19]
  max: [50.12, 42.6]
- id: c1
  shape: circle
  position: [28.51, 66.13]
  radius: 5.4
- id: b2
  shape: rect
  min: [15.13, 30.53]
  max: [19.07, 41.37]
- id: c3
  shape: circle
  position: [42.24, 83.91]
  radius: 5.55
dynamic_obstacles:
- id: d0
  position: [43.93, 9.29]
  radius: 2.26
  speed: 0.52
  heading: -0.67
  motion: random_walk
- id: d1
  position: [61.75, 42.86]
  radius: 1.5
  speed: 0.39
  heading: 2.39
robots:
- id: pusher-0
  position: [49.89, 17.05]
  heading: 2.86
  speed: 0.87
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.4
  operating_cost: 1.15
  detection_range: 9.27
- id: lifter-1
  position: [33.28, 35.73]
  heading: 0.45
  speed: 0.9
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 4.92
  operating_cost: 1.9
  detection_range: 13.89
- id: gripper-2
  position: [22.78, 82.38]
  heading: 1.25
  speed: 1.42
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.71
  operating_cost: 1.12
  detection_range: 10.08
- id: lifter-3
  position: [7.69, 7.46]
  heading: 0.33
  speed: 0.88
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.94
  operating_cost: 2.14
  detection_range: 7.52
- id: allround-4
  position: [92.27, 62.81]
  heading: 2.47
  speed: 0.85
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.91
  operating_cost: 2.88
  detection_range: 10.26
- id: lifter-5
  position: [1.76, 44.68]
  heading: 1.52
  speed: 0.99
  capabilities: [lift, push]
  capacity: 4.53
  operating_cost: 2.08
  detection_range: 11.0
parts:
- id: p0
  position: [68.26, 11.01]
  radius: 1.63
  weight: 1.82
  effort: 0.88
  capability: push
- id: p1
  position: [94.12, 43.68]
  radius: 1.33
  weight: 4.75
  effort: 3.88
  capability: lift
- id: p2
  position: [83.01, 5.18]
  radius: 0.65
  weight: 2.33
  effort: 1.94
  capability: lift
- id: p3
  position: [15.05, 87.97]
  radius: 1.27
  weight: 1.66
  effort: 1.34
  capability: grip
- id: p4
  position: [48.12, 21.54]
  radius: 1.27
  weight: 4.84
  effort: 1.97
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p1, p4]
- [p0, p4]
