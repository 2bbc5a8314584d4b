name: test50d-40
description: 'generated: graph random, 5 robots, 12 parts, 2 obstacles, 2 moving'
goal:
  position: [44.52, 42.32]
  radius: 6.08
obstacles:
- id: c0
  shape: circle
  position: [77.99, 74.18]
  radius: 5.44
- id: c1
  shape: circle
  position: [50.89, 60.27]
  radius: 3.03
dynamic_obstacles:
- id: d0
  position: [30.82, 7.61]
  radius: 1.98
  speed: 0.36
  heading: -1.84
- id: d1
  position: [37.06, 16.5]
  radius: 1.07
  speed: 0.63
  heading: -1.25
  motion: random_walk
robots:
- id: gripper-0
  position: [82.64, 58.47]
  heading: -2.13
  speed: 1.47
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.07
  operating_cost: 1.03
  detection_range: 8.19
- id: allround-1
  position: [4.88, 31.78]
  heading: 3.0
  speed: 0.92
  turn_rate: 0.56
  capabilities: [push, grip, lift]
  capacity: 2.65
  operating_cost: 3.4
  detection_range: 9.83
- id: pusher-2
  position: [49.01, 91.38]
  heading: 2.88
  speed: 1.02
  turn_rate: 0.6
  capabilities: [push]
  capacity: 3.94
  operating_cost: 0.89
  detection_range: 11.92
- id: lifter-3
  position: [22.76, 37.83]
  heading: -2.4
  speed: 0.65
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 4.41
  operating_cost: 1.67
  detection_range: 6.96
- id: gripper-4
  position: [29.66, 40.5]
  heading: 0.71
  speed: 1.53
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.08
  operating_cost: 1.03
  detection_range: 11.74
parts:
- id: p0
  position: [63.47, 4.96]
  radius: 1.04
  weight: 0.93
  effort: 16.76
  capability: push
- id: p1
  position: [4.65, 15.22]
  radius: 1.55
  weight: 2.43
  effort: 1.37
  capability: push
- id: p2
  position: [88.55, 8.54]
  radius: 1.64
  weight: 1.03
  effort: 1.71
  capability: grip
- id: p3
  position: [83.53, 28.87]
  radius: 0.94
  weight: 1.6
  effort: 1.38
  capability: grip
- id: p4
  position: [34.02, 59.65]
  radius: 1.96
  weight: 2.24
  effort: 0.51
  capability: grip
- id: p5
  position: [59.33, 33.81]
  radius: 1.73
  weight: 2.89
  effort: 0.57
  capability: lift
- id: p6
  position: [75.54, 15.52]
  radius: 1.4
  weight: 1.74
  effort: 0.53
  capability: grip
- id: p7
  position: [28.94, 23.33]
  radius: 1.23
  weight: 1.69
  effort: 0.84
  capability: grip
- id: p8
  position: [49.38, 6.96]
  radius: 1.07
  weight: 1.62
  effort: 7.66
  capability: push
- id: p9
  position: [97.67, 42.8]
  radius: 1.15
  weight: 3.59
  effort: 0.61
  capability: lift
- id: p10
  position: [42.1, 76.71]
  radius: 0.71
  weight: 3.99
  effort: 1.83
  capability: lift
- id: p11
  position: [58.24, 61.81]
  radius: 0.96
  weight: 2.24
  effort: 5.49
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p3, p4]
- [p2, p5]
- [p1, p6]
- [p5, p7]
- [p6, p8]
- [p4, p9]
- [p1, p10]
- [p2, p11]
- [p3, p8]
- [p5, p11]
- [p7, p3]
- [p9, p11]
- [p1, p4]
