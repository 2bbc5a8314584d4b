name: test50b-31
description: 'generated: graph chain, 7 robots, 11 parts, 0 obstacles, 2 moving'
goal:
  position: [67.64, 52.58]
  radius: 6.26
dynamic_obstacles:
- id: d0
  position: [3.74, 48.07]
  radius: 2.24
  speed: 0.61
  heading: 2.75
- id: d1
  position: [71.35, 44.27]
  radius: 1.96
  speed: 0.39
  heading: -0.75
robots:
- id: allround-0
  position: [20.84, 60.5]
  heading: -2.87
  speed: 0.9
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 3.36
  operating_cost: 2.71
  detection_range: 8.67
- id: pusher-1
  position: [72.48, 77.99]
  heading: 2.95
  speed: 1.16
  turn_rate: 0.35
  capabilities: [push]
  capacity: 2.85
  operating_cost: 1.03
  detection_range: 6.89
- id: pusher-2
  position: [35.19, 30.38]
  heading: -3.04
  speed: 0.87
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.19
  operating_cost: 1.13
  detection_range: 13.97
- id: gripper-3
  position: [75.24, 65.25]
  heading: 2.89
  speed: 1.5
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.03
  operating_cost: 1.2
  detection_range: 9.08
- id: lifter-4
  position: [47.12, 33.67]
  heading: 0.03
  speed: 0.67
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 3.76
  operating_cost: 1.73
  detection_range: 9.15
- id: gripper-5
  position: [53.33, 44.23]
  heading: 1.16
  speed: 1.26
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.12
  detection_range: 6.75
- id: pusher-6
  position: [97.18, 55.18]
  heading: 0.48
  speed: 0.94
  turn_rate: 0.75
  capabilities: [push]
  capacity: 3.49
  operating_cost: 0.82
  detection_range: 6.23
parts:
- id: p0
  position: [61.22, 64.36]
  radius: 1.48
  weight: 3.23
  effort: 1.72
  capability: grip
- id: p1
  position: [58.78, 14.99]
  radius: 1.61
  weight: 3.19
  effort: 1.28
  capability: grip
- id: p2
  position: [25.76, 58.43]
  radius: 0.89
  weight: 1.95
  effort: 1.78
  capability: push
- id: p3
  position: [81.42, 32.55]
  radius: 1.62
  weight: 4.1
  effort: 0.52
  capability: push
- id: p4
  position: [27.78, 82.12]
  radius: 1.52
  weight: 0.88
  effort: 0.88
  capability: grip
- id: p5
  position: [26.99, 10.54]
  radius: 1.98
  weight: 3.36
  effort: 1.09
  capability: grip
- id: p6
  position: [96.88, 33.88]
  radius: 1.46
  weight: 1.88
  effort: 1.55
  capability: push
- id: p7
  position: [9.6, 96.69]
  radius: 1.86
  weight: 1.76
  effort: 1.96
  capability: lift
- id: p8
  position: [9.44, 11.63]
  radius: 0.96
  weight: 2.71
  effort: 1.1
  capability: lift
- id: p9
  position: [94.43, 58.65]
  radius: 1.29
  weight: 1.41
  effort: 8.83
  capability: lift
- id: p10
  position: [97.68, 11.2]
  radius: 1.22
  weight: 2.33
  effort: 1.41
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
- [p9, p10]
