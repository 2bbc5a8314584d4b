name: test50b-21
description: 'generated: graph star, 7 robots, 4 parts, 6 obstacles, 1 moving'
goal:
  position: [48.33, 36.97]
  radius: 7.64
obstacles:
- id: b0
  shape: rect
  min: [33.69, 79.38]
  max: [43.75, 86.79]
- id: b1
  shape: rect
  min: [19.97, 68.51]
  max: [33.91, 70.54]
- id: c2
  shape: circle
  position: [63.37, 71.42]
  radius: 5.04
- id: c3
  shape: circle
  position: [5.81, 50.56]
  radius: 5.36
- id: b4
  shape: rect
  min: [7.72, 49.42]
  max: [20.89, 55.36]
- id: b5
  shape: rect
  min: [30.28, 87.46]
  max: [38.86, 96.28]
dynamic_obstacles:
- id: d0
  position: [79.16, 16.31]
  radius: 1.7
  speed: 0.26
  heading: -0.07
  motion: random_walk
robots:
- id: lifter-0
  position: [59.69, 54.74]
  heading: -0.31
  speed: 0.61
  turn_rate: 0.39
  capabilities: [lift, push]
  capacity: 5.6
  operating_cost: 1.96
  detection_range: 11.88
- id: lifter-1
  position: [65.01, 56.63]
  heading: -1.65
  speed: 0.76
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 5.02
  operating_cost: 1.87
  detection_range: 11.66
- id: allround-2
  position: [10.33, 95.43]
  heading: -2.63
  speed: 1.09
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.59
  operating_cost: 2.75
  detection_range: 10.77
- id: gripper-3
  position: [73.12, 86.08]
  heading: -1.42
  speed: 1.48
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.81
  operating_cost: 1.12
  detection_range: 11.97
- id: pusher-4
  position: [93.34, 64.67]
  heading: 1.78
  speed: 1.17
  turn_rate: 0.63
  capabilities: [push]
  capacity: 2.3
  operating_cost: 0.85
  detection_range: 9.02
- id: lifter-5
  position: [68.95, 80.06]
  heading: 1.31
  speed: 0.76
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 4.59
  operating_cost: 1.68
  detection_range: 7.18
- id: allround-6
  position: [24.71, 4.8]
  heading: -1.28
  speed: 1.06
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 2.62
  operating_cost: 3.17
  detection_range: 11.14
parts:
- id: p0
  position: [11.77, 3.64]
  radius: 0.87
  weight: 4.01
  effort: 0.75
  capability: push
- id: p1
  position: [41.28, 53.86]
  radius: 0.78
  weight: 2.14
  effort: 1.28
  capability: push
- id: p2
  position: [76.59, 65.18]
  radius: 1.37
  weight: 3.5
  effort: 1.8
  capability: grip
- id: p3
  position: [82.11, 87.75]
  radius: 1.57
  weight: 3.87
  effort: 1.88
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
