name: test50b-27
description: 'generated: graph star, 9 robots, 11 parts, 1 obstacles, 2 moving'
goal:
  position: [35.41, 58.78]
  radius: 7.83
obstacles:
- id: c0
  shape: circle
  position: [16.93, 10.23]
  radius: 3.98
dynamic_obstacles:
- id: d0
  position: [4.61, 13.13]
  radius: 2.3
  speed: 0.34
  heading: 1.88
  motion: random_walk
- id: d1
  position: [26.01, 26.04]
  radius: 2.38
  speed: 0.78
  heading: 2.34
robots:
- id: allround-0
  position: [16.56, 42.03]
  heading: -2.31
  speed: 1.11
  capabilities: [push, grip, lift]
  capacity: 2.93
  operating_cost: 2.58
  detection_range: 12.28
- id: gripper-1
  position: [35.37, 66.76]
  heading: -0.19
  speed: 1.51
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.75
  operating_cost: 0.85
  detection_range: 11.22
- id: gripper-2
  position: [34.2, 17.63]
  heading: -2.22
  speed: 1.03
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.74
  operating_cost: 0.86
  detection_range: 8.67
- id: allround-3
  position: [26.03, 12.88]
  heading: 2.6
  speed: 0.89
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 3.16
  operating_cost: 3.12
  detection_range: 10.23
- id: gripper-4
  position: [84.46, 15.13]
  heading: 0.48
  speed: 1.54
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.91
  detection_range: 6.41
- id: gripper-5
  position: [83.71, 3.98]
  heading: -0.68
  speed: 1.46
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 1.04
  detection_range: 6.2
- id: lifter-6
  position: [31.6, 9.94]
  heading: -2.8
  speed: 0.73
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.85
  operating_cost: 1.9
  detection_range: 8.27
- id: pusher-7
  position: [88.95, 4.73]
  heading: 0.32
  speed: 1.08
  turn_rate: 0.36
  capabilities: [push]
  capacity: 2.12
  operating_cost: 1.01
  detection_range: 8.46
- id: pusher-8
  position: [74.84, 11.12]
  heading: 3.14
  speed: 1.09
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.82
  operating_cost: 0.9
  detection_range: 11.37
parts:
- id: p0
  position: [56.44, 86.0]
  radius: 1.33
  weight: 2.63
  effort: 4.69
  capability: lift
- id: p1
  position: [3.21, 3.59]
  radius: 1.5
  weight: 3.41
  effort: 1.65
  capability: lift
- id: p2
  position: [64.38, 34.64]
  radius: 1.44
  weight: 0.43
  effort: 0.63
  capability: grip
- id: p3
  position: [43.92, 77.71]
  radius: 1.82
  weight: 1.88
  effort: 4.06
  capability: push
- id: p4
  position: [15.13, 70.45]
  radius: 1.98
  weight: 5.65
  effort: 1.8
  capability: lift
- id: p5
  position: [72.61, 65.13]
  radius: 0.63
  weight: 2.84
  effort: 4.33
  capability: lift
- id: p6
  position: [41.5, 35.52]
  radius: 1.03
  weight: 5.71
  effort: 1.51
  capability: push
- id: p7
  position: [79.34, 20.54]
  radius: 1.77
  weight: 0.96
  effort: 1.99
  capability: grip
- id: p8
  position: [81.94, 37.37]
  radius: 1.53
  weight: 6.65
  effort: 1.47
  capability: push
- id: p9
  position: [64.87, 23.23]
  radius: 0.62
  weight: 2.86
  effort: 2.38
  capability: grip
- id: p10
  position: [63.37, 52.58]
  radius: 1.13
  weight: 7.43
  effort: 0.56
  capability: lift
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
