name: test50b-44
description: 'generated: graph tree, 3 robots, 4 parts, 2 obstacles, 2 moving'
goal:
  position: [52.03, 33.07]
  radius: 6.75
obstacles:
- id: b0
  shape: rect
  min: [83.79, 53.07]
  max: [89.6, 62.66]
- id: b1
  shape: rect
  min: [74.24, 70.99]
  max: [85.03, 81.83]
dynamic_obstacles:
- id: d0
  position: [66.94, 89.51]
  radius: 1.94
  speed: 0.67
  heading: 3.07
- id: d1
  position: [61.82, 30.21]
  radius: 2.18
  speed: 0.3
  heading: -1.11
robots:
- id: gripper-0
  position: [16.74, 58.02]
  heading: -0.47
  speed: 1.44
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.05
  operating_cost: 0.81
  detection_range: 12.87
- id: pusher-1
  position: [19.83, 68.56]
  heading: 1.41
  speed: 1.15
  turn_rate: 0.73
  capabilities: [push]
  capacity: 2.77
  operating_cost: 1.11
  detection_range: 6.19
- id: lifter-2
  position: [51.72, 20.59]
  heading: -0.73
  speed: 0.62
  turn_rate: 0.49
  capabilities: [lift, push]
  capacity: 5.67
  operating_cost: 1.82
  detection_range: 12.42
parts:
- id: p0
  position: [16.49, 12.85]
  radius: 1.83
  weight: 0.4
  effort: 1.48
  capability: grip
- id: p1
  position: [31.96, 76.61]
  radius: 1.31
  weight: 2.15
  effort: 1.83
  capability: push
- id: p2
  position: [87.03, 43.08]
  radius: 1.33
  weight: 2.55
  effort: 1.28
  capability: lift
- id: p3
  position: [47.18, 46.56]
  radius: 1.18
  weight: 0.64
  effort: 0.9
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
