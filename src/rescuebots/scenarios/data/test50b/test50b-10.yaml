name: test50b-10
description: 'generated: graph random, 6 robots, 7 parts, 4 obstacles, 1 moving'
goal:
  position: [38.72, 47.79]
  radius: 5.68
obstacles:
- id: c0
  shape: circle
  position: [88.66, 66.5]
  radius: 2.87
- id: c1
  shape: circle
  position: [84.8, 26.81]
  radius: 3.09
- id: c2
  shape: circle
  position: [43.94, 21.02]
  radius: 4.67
- id: c3
  shape: circle
  position: [60.24, 88.52]
  radius: 3.67
dynamic_obstacles:
- id: d0
  position: [25.56, 79.05]
  radius: 1.89
  speed: 0.52
  heading: 3.06
  motion: random_walk
robots:
- id: gripper-0
  position: [56.57, 37.04]
  heading: -0.23
  speed: 1.37
  turn_rate: 0.48
  capabilities: [grip]
  capacity: 1.48
  operating_cost: 1.11
  detection_range: 10.49
- id: gripper-1
  position: [37.06, 52.32]
  heading: -1.12
  speed: 1.11
  turn_rate: 0.46
  capabilities: [grip]
  capacity: 1.47
  operating_cost: 1.12
  detection_range: 11.85
- id: gripper-2
  position: [9.51, 18.3]
  heading: -2.94
  speed: 1.22
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.85
  operating_cost: 0.87
  detection_range: 6.96
- id: allround-3
  position: [67.48, 34.09]
  heading: -0.61
  speed: 1.1
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 3.46
  operating_cost: 3.43
  detection_range: 8.12
- id: lifter-4
  position: [83.07, 1.86]
  heading: 1.76
  speed: 0.76
  turn_rate: 0.55
  capabilities: [lift, push]
  capacity: 4.32
  operating_cost: 2.38
  detection_range: 12.01
- id: pusher-5
  position: [63.15, 67.76]
  heading: -1.9
  speed: 1.04
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.83
  operating_cost: 0.94
  detection_range: 10.82
parts:
- id: p0
  position: [90.45, 72.7]
  radius: 1.58
  weight: 2.49
  effort: 4.91
  capability: push
- id: p1
  position: [39.33, 84.09]
  radius: 1.37
  weight: 0.88
  effort: 1.98
  capability: grip
- id: p2
  position: [34.17, 72.92]
  radius: 1.15
  weight: 1.37
  effort: 3.33
  capability: grip
- id: p3
  position: [79.78, 36.6]
  radius: 1.03
  weight: 3.1
  effort: 1.41
  capability: grip
- id: p4
  position: [9.22, 81.17]
  radius: 1.97
  weight: 3.23
  effort: 1.01
  capability: lift
- id: p5
  position: [82.47, 40.03]
  radius: 0.55
  weight: 2.41
  effort: 2.19
  capability: grip
- id: p6
  position: [44.38, 61.37]
  radius: 1.66
  weight: 3.32
  effort: 1.22
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p1, p4]
- [p4, p5]
- [p2, p6]
- [p1, p6]
- [p5, p3]
