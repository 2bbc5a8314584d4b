name: test50d-02
description: 'generated: graph tree, 7 robots, 12 parts, 1 obstacles, 1 moving'
goal:
  position: [47.26, 58.93]
  radius: 6.53
obstacles:
- id: c0
  shape: circle
  position: [82.3, 16.31]
  radius: 5.75
dynamic_obstacles:
- id: d0
  position: [44.08, 58.04]
  radius: 2.29
  speed: 0.56
  heading: -0.02
  motion: random_walk
robots:
- id: pusher-0
  position: [56.97, 26.51]
  heading: -2.02
  speed: 1.12
  turn_rate: 0.58
  capabilities: [push]
  capacity: 3.0
  operating_cost: 1.07
  detection_range: 11.2
- id: gripper-1
  position: [18.97, 36.96]
  heading: 2.98
  speed: 1.09
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 1.08
  detection_range: 11.05
- id: gripper-2
  position: [19.73, 91.57]
  heading: 3.09
  speed: 1.39
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.08
  operating_cost: 0.84
  detection_range: 12.58
- id: lifter-3
  position: [52.21, 68.7]
  heading: -0.85
  speed: 0.94
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 5.64
  operating_cost: 2.33
  detection_range: 7.26
- id: gripper-4
  position: [56.46, 49.89]
  heading: 1.09
  speed: 1.52
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 0.81
  detection_range: 12.5
- id: lifter-5
  position: [68.3, 50.46]
  heading: 0.89
  speed: 0.76
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.09
  operating_cost: 2.33
  detection_range: 9.57
- id: allround-6
  position: [42.92, 43.66]
  heading: 1.38
  speed: 0.84
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.8
  operating_cost: 2.71
  detection_range: 7.51
parts:
- id: p0
  position: [12.02, 55.34]
  radius: 0.96
  weight: 3.71
  effort: 1.42
  capability: grip
- id: p1
  position: [87.4, 89.74]
  radius: 0.53
  weight: 2.98
  effort: 1.25
  capability: push
- id: p2
  position: [20.04, 16.21]
  radius: 0.71
  weight: 0.81
  effort: 1.15
  capability: push
- id: p3
  position: [27.41, 65.55]
  radius: 0.98
  weight: 1.32
  effort: 0.58
  capability: grip
- id: p4
  position: [15.55, 47.68]
  radius: 0.83
  weight: 0.5
  effort: 1.35
  capability: grip
- id: p5
  position: [20.82, 43.94]
  radius: 1.4
  weight: 3.29
  effort: 1.42
  capability: lift
- id: p6
  position: [63.39, 91.38]
  radius: 1.7
  weight: 0.74
  effort: 0.7
  capability: grip
- id: p7
  position: [65.24, 76.34]
  radius: 1.7
  weight: 2.39
  effort: 0.69
  capability: grip
- id: p8
  position: [91.16, 37.58]
  weight: 7.6
  effort: 2.0
  capability: push
- id: p9
  position: [73.19, 36.59]
  radius: 1.49
  weight: 6.18
  effort: 1.37
  capability: lift
- id: p10
  position: [28.84, 39.26]
  radius: 1.13
  weight: 8.25
  effort: 0.85
  capability: lift
- id: p11
  position: [70.24, 66.82]
  radius: 1.73
  weight: 10.4
  effort: 0.69
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p4, p5]
- [p4, p6]
- [p6, p7]
- [p3, p8]
- [p5, p9]
- [p0, p10]
- [p8, p11]
