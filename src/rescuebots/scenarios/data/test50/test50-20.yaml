name: test50-20
description: 'generated: graph tree, 7 robots, 6 parts, 1 obstacles, 1 moving'
goal:
  position: [35.85, 50.69]
  radius: 5.19
obstacles:
- id: c0
  shape: circle
  position: [9.64, 19.1]
  radius: 2.5
dynamic_obstacles:
- id: d0
  position: [42.98, 92.34]
  radius: 1.11
  speed: 0.47
  heading: 1.67
  motion: random_walk
robots:
- id: gripper-0
  position: [28.94, 49.04]
  heading: -0.55
  speed: 1.27
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 1.19
  detection_range: 10.78
- id: pusher-1
  position: [12.06, 68.15]
  heading: 1.72
  speed: 0.85
  turn_rate: 0.73
  capabilities: [push]
  capacity: 3.82
  operating_cost: 0.97
  detection_range: 7.74
- id: allround-2
  position: [59.17, 44.27]
  heading: 0.97
  speed: 0.83
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 3.25
  operating_cost: 2.79
  detection_range: 9.8
- id: lifter-3
  position: [91.27, 2.07]
  heading: 2.46
  speed: 0.78
  capabilities: [lift, push]
  capacity: 3.21
  operating_cost: 2.3
  detection_range: 13.89
- id: lifter-4
  position: [61.7, 2.93]
  heading: -0.73
  speed: 0.81
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 5.84
  operating_cost: 1.68
  detection_range: 11.0
- id: pusher-5
  position: [40.49, 19.22]
  heading: 1.37
  speed: 1.28
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.53
  operating_cost: 1.03
  detection_range: 7.62
- id: allround-6
  position: [15.65, 32.26]
  heading: -1.56
  speed: 0.99
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 2.61
  detection_range: 6.15
parts:
- id: p0
  position: [4.77, 27.25]
  radius: 1.48
  weight: 6.05
  effort: 0.67
  capability: lift
- id: p1
  position: [50.61, 11.42]
  radius: 1.76
  weight: 2.48
  effort: 1.15
  capability: push
- id: p2
  position: [20.91, 63.25]
  radius: 0.68
  weight: 1.16
  effort: 1.32
  capability: lift
- id: p3
  position: [31.56, 35.07]
  radius: 1.75
  weight: 1.36
  effort: 0.52
  capability: lift
- id: p4
  position: [91.73, 60.04]
  radius: 1.63
  weight: 4.1
  effort: 0.91
  capability: push
- id: p5
  position: [26.6, 82.62]
  radius: 0.6
  weight: 1.24
  effort: 0.53
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p2, p3]
- [p2, p4]
- [p0, p5]
