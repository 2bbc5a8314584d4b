name: test50b-28
description: 'generated: graph random, 3 robots, 4 parts, 6 obstacles, 2 moving'
goal:
  position: [61.51, 65.94]
  radius: 7.89
obstacles:
- id: b0
  shape: rect
  min: [55.3, 95.63]
  max: [58.15, 99.71]
- id: c1
  shape: circle
  position: [86.76, 60.15]
  radius: 3.72
- id: c2
  shape: circle
  position: [29.11, 60.2]
  radius: 5.26
- id: c3
  shape: circle
  position: [33.97, 16.2]
  radius: 4.41
- id: b4
  shape: rect
  min: [1.52, 25.62]
  max: [6.63, 29.46]
- id: c5
  shape: circle
  position: [25.59, 55.03]
  radius: 3.07
dynamic_obstacles:
- id: d0
  position: [32.82, 75.58]
  radius: 1.28
  heading: -0.65
  motion: random_walk
- id: d1
  position: [67.19, 43.61]
  radius: 1.49
  speed: 0.59
  heading: -1.42
robots:
- id: gripper-0
  position: [65.53, 29.45]
  heading: -2.57
  speed: 1.55
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 0.8
  detection_range: 13.93
- id: lifter-1
  position: [65.22, 33.35]
  heading: -2.74
  speed: 0.75
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 3.8
  operating_cost: 2.01
  detection_range: 6.85
- id: pusher-2
  position: [22.81, 35.34]
  heading: 0.59
  speed: 1.09
  turn_rate: 0.44
  capabilities: [push]
  capacity: 3.77
  operating_cost: 1.06
  detection_range: 13.01
parts:
- id: p0
  position: [49.19, 23.71]
  radius: 1.71
  weight: 0.55
  effort: 13.34
  capability: grip
- id: p1
  position: [49.39, 8.77]
  radius: 1.65
  weight: 3.13
  effort: 1.4
  capability: lift
- id: p2
  position: [76.74, 41.25]
  radius: 0.91
  weight: 6.85
  effort: 1.73
  capability: push
- id: p3
  position: [19.01, 50.42]
  radius: 1.16
  weight: 4.55
  effort: 1.84
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p3, p0]
