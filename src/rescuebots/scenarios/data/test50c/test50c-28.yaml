name: test50c-28
description: 'generated: graph random, 10 robots, 6 parts, 1 obstacles, 1 moving'
goal:
  position: [32.52, 52.26]
  radius: 5.07
obstacles:
- id: c0
  shape: circle
  position: [91.79, 81.85]
  radius: 4.88
dynamic_obstacles:
- id: d0
  position: [4.92, 52.72]
  radius: 1.34
  speed: 0.61
  heading: -0.28
robots:
- id: allround-0
  position: [77.72, 34.12]
  heading: 2.16
  speed: 1.18
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.12
  operating_cost: 2.95
  detection_range: 8.56
- id: pusher-1
  position: [10.88, 93.63]
  heading: -0.48
  speed: 0.84
  turn_rate: 0.48
  capabilities: [push]
  capacity: 2.27
  operating_cost: 1.2
  detection_range: 12.6
- id: allround-2
  position: [52.3, 13.52]
  heading: -1.12
  speed: 1.01
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.21
  operating_cost: 3.06
  detection_range: 9.38
- id: allround-3
  position: [17.41, 33.86]
  heading: 1.84
  speed: 0.81
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.92
  operating_cost: 3.28
  detection_range: 8.3
- id: gripper-4
  position: [53.55, 14.71]
  heading: -1.61
  speed: 1.42
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.72
  operating_cost: 1.02
  detection_range: 12.17
- id: gripper-5
  position: [66.99, 19.99]
  heading: 0.1
  speed: 1.35
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.15
  detection_range: 12.14
- id: pusher-6
  position: [20.04, 58.05]
  heading: 1.39
  speed: 0.85
  turn_rate: 0.51
  capabilities: [push]
  capacity: 2.59
  operating_cost: 1.0
  detection_range: 12.23
- id: lifter-7
  position: [86.49, 41.37]
  heading: 1.44
  speed: 0.83
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 4.6
  operating_cost: 2.36
  detection_range: 8.72
- id: allround-8
  position: [95.55, 8.14]
  heading: 1.9
  speed: 0.87
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 3.04
  operating_cost: 2.55
  detection_range: 10.63
- id: allround-9
  position: [79.03, 93.2]
  heading: 0.23
  speed: 1.14
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 3.46
  operating_cost: 3.23
  detection_range: 12.23
parts:
- id: p0
  position: [13.35, 83.78]
  radius: 1.79
  weight: 2.15
  effort: 1.73
  capability: lift
- id: p1
  position: [50.27, 36.22]
  radius: 1.75
  weight: 0.64
  effort: 1.06
  capability: push
- id: p2
  position: [65.1, 39.9]
  radius: 1.93
  weight: 0.34
  effort: 1.82
  capability: push
- id: p3
  position: [72.86, 47.69]
  radius: 0.71
  weight: 0.8
  effort: 0.91
  capability: push
- id: p4
  position: [66.77, 45.54]
  radius: 1.64
  weight: 6.17
  effort: 0.91
  capability: lift
- id: p5
  position: [9.48, 46.66]
  radius: 1.9
  weight: 0.93
  effort: 0.54
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p0, p4]
- [p4, p5]
- [p2, p4]
- [p1, p5]
