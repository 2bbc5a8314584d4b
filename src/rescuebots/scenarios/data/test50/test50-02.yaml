name: test50-02
description: 'generated: graph tree, 9 robots, 3 parts, 5 obstacles, 1 moving'
goal:
  position: [51.05, 47.75]
  radius: 6.28
obstacles:
- id: b0
  shape: rect
  min: [20.34, 24.8]
  max: [31.33, 28.34]
- id: b1
  shape: rect
  min: [92.73, 12.66]
  max: [98.4, 22.88]
- id: c2
  shape: circle
  position: [13.75, 83.34]
  radius: 4.53
- id: c3
  shape: circle
  position: [11.89, 92.38]
  radius: 2.33
- id: c4
  shape: circle
  position: [7.7, 17.75]
  radius: 3.02
dynamic_obstacles:
- id: d0
  position: [25.71, 80.53]
  radius: 1.4
  speed: 0.7
  heading: -2.69
robots:
- id: pusher-0
  position: [13.37, 56.43]
  heading: 1.22
  speed: 1.02
  turn_rate: 0.57
  capabilities: [push]
  capacity: 2.43
  operating_cost: 1.06
  detection_range: 9.83
- id: allround-1
  position: [28.94, 81.6]
  heading: 2.52
  speed: 1.18
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 3.39
  operating_cost: 3.53
  detection_range: 10.8
- id: gripper-2
  position: [24.27, 47.36]
  heading: 1.76
  speed: 1.49
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 1.19
  detection_range: 11.49
- id: lifter-3
  position: [53.87, 74.63]
  heading: 3.0
  speed: 0.89
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.14
  operating_cost: 2.38
  detection_range: 8.61
- id: pusher-4
  position: [86.22, 66.72]
  heading: -1.24
  speed: 0.82
  turn_rate: 0.55
  capabilities: [push]
  capacity: 2.07
  operating_cost: 1.18
  detection_range: 13.82
- id: gripper-5
  position: [72.68, 38.2]
  heading: -1.53
  speed: 1.08
  turn_rate: 0.46
  capabilities: [grip]
  capacity: 1.71
  operating_cost: 0.81
  detection_range: 7.27
- id: allround-6
  position: [31.73, 49.5]
  heading: 1.59
  speed: 0.85
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 2.52
  detection_range: 6.02
- id: allround-7
  position: [13.72, 96.42]
  heading: 0.84
  speed: 1.19
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 3.47
  operating_cost: 3.15
  detection_range: 9.16
- id: lifter-8
  position: [6.14, 71.06]
  heading: 0.36
  speed: 0.62
  turn_rate: 0.64
  capabilities: [lift, push]
  capacity: 3.27
  operating_cost: 1.69
  detection_range: 8.32
parts:
- id: p0
  position: [25.91, 9.24]
  radius: 0.57
  weight: 3.62
  effort: 1.5
  capability: grip
- id: p1
  position: [97.18, 92.88]
  radius: 0.72
  weight: 4.16
  effort: 1.04
  capability: lift
- id: p2
  position: [63.76, 17.58]
  radius: 0.84
  weight: 0.68
  effort: 1.56
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
