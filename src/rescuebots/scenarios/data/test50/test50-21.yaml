name: test50-21
description: 'generated: graph star, 3 robots, 3 parts, 3 obstacles, 1 moving'
goal:
  position: [56.56, 65.74]
  radius: 7.85
obstacles:
- id: c0
  shape: circle
  position: [34.94, 34.34]
  radius: 5.42
- id: b1
  shape: rect
  min: [88.22, 81.34]
  max: [93.22, 89.91]
- id: c2
  shape: circle
  position: [87.14, 28.67]
  radius: 5.77
dynamic_obstacles:
- id: d0
  position: [38.63, 43.12]
  radius: 2.1
  speed: 0.64
  heading: 3.0
robots:
- id: lifter-0
  position: [20.45, 61.57]
  heading: -2.55
  speed: 0.73
  turn_rate: 0.48
  capabilities: [lift, push]
  capacity: 5.22
  operating_cost: 1.62
  detection_range: 12.71
- id: gripper-1
  position: [19.51, 21.81]
  heading: -2.65
  speed: 1.01
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 1.18
  detection_range: 6.12
- id: pusher-2
  position: [11.28, 74.3]
  heading: -2.96
  speed: 1.28
  turn_rate: 0.53
  capabilities: [push]
  capacity: 3.75
  operating_cost: 0.85
  detection_range: 11.2
parts:
- id: p0
  position: [90.22, 46.72]
  radius: 1.71
  weight: 6.91
  effort: 2.19
  capability: push
- id: p1
  position: [41.68, 3.59]
  radius: 1.24
  weight: 3.71
  effort: 3.57
  capability: push
- id: p2
  position: [91.28, 54.74]
  radius: 0.53
  weight: 0.44
  effort: 7.73
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
