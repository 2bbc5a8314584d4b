name: test50d-03
description: 'generated: graph star, 6 robots, 12 parts, 1 obstacles, 2 moving'
goal:
  position: [46.21, 54.5]
  radius: 7.11
obstacles:
- id: c0
  shape: circle
  position: [5.17, 12.25]
  radius: 3.98
dynamic_obstacles:
- id: d0
  position: [69.54, 71.29]
  radius: 1.44
  speed: 0.51
  heading: -2.06
- id: d1
  position: [86.34, 40.26]
  radius: 1.77
  speed: 0.21
  heading: -1.42
robots:
- id: lifter-0
  position: [77.13, 45.4]
  heading: -2.34
  speed: 0.91
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 5.9
  operating_cost: 1.73
  detection_range: 8.28
- id: gripper-1
  position: [2.41, 33.12]
  heading: 2.82
  speed: 1.55
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 1.1
  detection_range: 10.89
- id: lifter-2
  position: [53.89, 42.63]
  heading: -1.25
  speed: 0.78
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 4.16
  operating_cost: 2.08
  detection_range: 10.3
- id: allround-3
  position: [83.48, 96.77]
  heading: -1.22
  speed: 0.96
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 3.09
  operating_cost: 2.51
  detection_range: 9.53
- id: pusher-4
  position: [60.11, 3.07]
  heading: -2.06
  speed: 1.02
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.83
  operating_cost: 1.02
  detection_range: 7.25
- id: gripper-5
  position: [7.01, 2.94]
  heading: 0.45
  speed: 1.36
  turn_rate: 0.76
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 0.95
  detection_range: 13.64
parts:
- id: p0
  position: [88.28, 4.61]
  radius: 1.58
  weight: 9.42
  effort: 0.99
  capability: lift
- id: p1
  position: [73.98, 48.52]
  radius: 1.63
  weight: 5.62
  effort: 0.63
  capability: lift
- id: p2
  position: [45.13, 80.22]
  radius: 0.73
  weight: 2.27
  effort: 2.55
  capability: grip
- id: p3
  position: [19.26, 12.25]
  radius: 1.35
  weight: 5.76
  effort: 0.81
  capability: push
- id: p4
  position: [75.12, 21.63]
  radius: 0.99
  weight: 9.23
  effort: 1.21
  capability: lift
- id: p5
  position: [40.33, 77.22]
  radius: 1.96
  weight: 1.83
  effort: 1.7
  capability: grip
- id: p6
  position: [49.13, 4.13]
  radius: 1.1
  weight: 3.77
  effort: 1.74
  capability: grip
- id: p7
  position: [89.34, 64.94]
  radius: 1.96
  weight: 4.83
  effort: 1.45
  capability: push
- id: p8
  position: [95.99, 65.1]
  radius: 1.76
  weight: 7.54
  effort: 1.66
  capability: push
- id: p9
  position: [72.61, 33.98]
  radius: 1.91
  weight: 3.83
  effort: 1.32
  capability: push
- id: p10
  position: [2.28, 79.02]
  radius: 1.06
  weight: 5.3
  effort: 1.67
  capability: lift
- id: p11
  position: [23.75, 71.74]
  radius: 1.15
  weight: 3.01
  effort: 1.45
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
- [p0, p11]
