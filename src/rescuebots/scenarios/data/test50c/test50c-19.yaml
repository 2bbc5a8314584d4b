name: test50c-19
description: 'generated: graph chain, 4 robots, 4 parts, 4 obstacles, 1 moving'
goal:
  position: [42.73, 55.68]
  radius: 6.04
obstacles:
- id: u-base
  shape: rect
  min: [17.56, 69.38]
  max: [39.76, 70.88]
- id: u-left
  shape: rect
  min: [16.06, 70.88]
  max: [17.56, 94.58]
- id: u-right
  shape: rect
  min: [39.76, 70.88]
  max: [41.26, 94.58]
- id: b0
  shape: rect
  min: [47.21, 91.52]
  max: [59.27, 95.74]
dynamic_obstacles:
- id: d0
  position: [89.25, 64.81]
  radius: 2.37
  speed: 0.44
  heading: -1.28
robots:
- id: allround-0
  position: [65.63, 40.44]
  heading: 0.55
  speed: 1.08
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.77
  operating_cost: 3.13
  detection_range: 12.22
- id: lifter-1
  position: [22.26, 44.69]
  heading: -0.1
  speed: 0.81
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 5.57
  operating_cost: 2.1
  detection_range: 12.95
- id: pusher-2
  position: [67.45, 92.66]
  heading: 2.6
  speed: 0.94
  turn_rate: 0.6
  capabilities: [push]
  capacity: 3.65
  operating_cost: 1.14
  detection_range: 6.03
- id: gripper-3
  position: [76.94, 52.79]
  heading: -0.87
  speed: 1.5
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 0.86
  detection_range: 8.96
parts:
- id: p0
  position: [78.66, 96.43]
  radius: 1.17
  weight: 4.5
  effort: 1.81
  capability: push
- id: p1
  position: [81.63, 96.54]
  radius: 0.57
  weight: 6.3
  effort: 1.79
  capability: push
- id: p2
  position: [51.89, 68.18]
  radius: 0.92
  weight: 1.85
  effort: 1.23
  capability: grip
- id: p3
  position: [78.2, 88.51]
  radius: 0.52
  weight: 1.28
  effort: 0.55
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
