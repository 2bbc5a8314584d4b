name: test50-37
description: 'generated: graph chain, 5 robots, 3 parts, 8 obstacles, 2 moving'
goal:
  position: [43.02, 47.12]
  radius: 7.95
obstacles:
- id: c1
  shape: circle
  position: [66.89, 64.8]
  radius: 2.63
- id: c2
  shape: circle
  position: [7.15, 78.65]
  radius: 5.15
- id: c3
  shape: circle
  position: [11.51, 10.7]
  radius: 3.01
- id: c4
  shape: circle
  position: [30.32, 91.32]
  radius: 3.51
- id: c5
  shape: circle
  position: [12.1, 59.07]
  radius: 3.33
- id: b6
  shape: rect
  min: [70.63, 58.4]
  max: [74.16, 69.89]
- id: c7
  shape: circle
  position: [58.97, 41.62]
  radius: 2.11
- id: b8
  shape: rect
  min: [88.69, 71.16]
  max: [96.43, 80.15]
dynamic_obstacles:
- id: d0
  position: [84.22, 46.33]
  radius: 1.21
  speed: 0.58
  heading: 2.11
- id: d1
  position: [17.65, 43.38]
  radius: 1.1
  speed: 0.66
  heading: 2.15
  motion: random_walk
robots:
- id: allround-0
  position: [28.6, 43.02]
  heading: 0.21
  speed: 0.93
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 2.95
  operating_cost: 3.28
  detection_range: 13.51
- id: gripper-1
  position: [77.81, 13.81]
  heading: -2.64
  speed: 1.5
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 1.04
  detection_range: 8.17
- id: lifter-2
  position: [18.99, 75.91]
  heading: -0.57
  speed: 0.81
  turn_rate: 0.72
  capabilities: [lift, push]
  capacity: 5.98
  operating_cost: 1.7
  detection_range: 11.96
- id: pusher-3
  position: [24.71, 17.14]
  heading: -1.59
  speed: 1.3
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.57
  operating_cost: 0.83
  detection_range: 8.28
- id: pusher-4
  position: [14.82, 79.93]
  heading: 1.52
  speed: 1.07
  turn_rate: 0.38
  capabilities: [push]
  capacity: 2.41
  operating_cost: 0.94
  detection_range: 8.49
parts:
- id: p0
  position: [69.09, 21.74]
  radius: 0.96
  weight: 0.62
  effort: 1.34
  capability: push
- id: p1
  position: [27.7, 27.24]
  radius: 1.55
  weight: 5.95
  effort: 0.97
  capability: lift
- id: p2
  position: [36.11, 95.55]
  radius: 1.2
  weight: 9.41
  effort: 0.72
  capability: push
edges:
- [p0, p1]
- [p1, p2]
