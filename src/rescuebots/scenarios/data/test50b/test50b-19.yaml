name: test50b-19
description: 'generated: graph chain, 10 robots, 12 parts, 2 obstacles, 2 moving'
goal:
  position: [47.49, 41.48]
  radius: 6.9
obstacles:
- id: c0
  shape: circle
  position: [3.33, 59.93]
  radius: 2.7
- id: c1
  shape: circle
  position: [74.24, 67.58]
  radius: 5.45
dynamic_obstacles:
- id: d0
  position: [17.58, 11.29]
  radius: 1.82
  speed: 0.25
  heading: -2.12
- id: d1
  position: [86.6, 73.67]
  radius: 1.74
  speed: 0.61
  heading: -0.18
robots:
- id: lifter-0
  position: [34.32, 76.46]
  heading: -1.7
  speed: 0.81
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 3.14
  operating_cost: 1.98
  detection_range: 7.95
- id: allround-1
  position: [76.65, 16.7]
  heading: -0.22
  speed: 1.07
  turn_rate: 0.8
  capabilities: [push, grip, lift]
  capacity: 2.06
  operating_cost: 3.41
  detection_range: 8.38
- id: lifter-2
  position: [42.94, 14.34]
  heading: -2.56
  speed: 0.61
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 4.36
  operating_cost: 1.73
  detection_range: 11.75
- id: gripper-3
  position: [80.33, 41.34]
  heading: 1.48
  speed: 1.14
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 0.9
  detection_range: 7.39
- id: pusher-4
  position: [6.84, 79.91]
  heading: -3.14
  speed: 0.83
  turn_rate: 0.64
  capabilities: [push]
  capacity: 2.06
  operating_cost: 1.19
  detection_range: 9.57
- id: pusher-5
  position: [78.69, 47.86]
  heading: 1.4
  speed: 1.14
  turn_rate: 0.47
  capabilities: [push]
  capacity: 3.46
  operating_cost: 1.07
  detection_range: 11.46
- id: allround-6
  position: [96.56, 55.39]
  heading: -0.21
  speed: 1.07
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.36
  operating_cost: 2.95
  detection_range: 10.85
- id: pusher-7
  position: [76.38, 55.59]
  heading: -0.85
  speed: 1.02
  turn_rate: 0.48
  capabilities: [push]
  capacity: 3.47
  operating_cost: 1.04
  detection_range: 11.81
- id: pusher-8
  position: [4.45, 18.98]
  heading: -1.0
  speed: 1.2
  turn_rate: 0.75
  capabilities: [push]
  capacity: 2.21
  operating_cost: 0.84
  detection_range: 13.09
- id: allround-9
  position: [49.04, 87.39]
  heading: 2.45
  speed: 0.97
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.42
  operating_cost: 2.94
  detection_range: 10.58
parts:
- id: p0
  position: [72.55, 21.15]
  radius: 1.61
  weight: 0.76
  effort: 1.77
  capability: lift
- id: p1
  position: [60.53, 33.2]
  radius: 1.83
  weight: 3.7
  effort: 0.9
  capability: grip
- id: p2
  position: [52.73, 65.23]
  radius: 1.97
  weight: 0.99
  effort: 0.67
  capability: push
- id: p3
  position: [10.35, 83.43]
  radius: 1.79
  weight: 7.14
  effort: 0.65
  capability: lift
- id: p4
  position: [20.68, 7.1]
  radius: 0.93
  weight: 1.09
  effort: 5.3
  capability: grip
- id: p5
  position: [11.27, 59.67]
  radius: 1.23
  weight: 5.41
  effort: 1.33
  capability: lift
- id: p6
  position: [37.01, 23.7]
  radius: 0.5
  weight: 1.97
  effort: 1.22
  capability: lift
- id: p7
  position: [41.02, 27.38]
  radius: 0.6
  weight: 6.63
  effort: 0.7
  capability: push
- id: p8
  position: [55.63, 84.88]
  radius: 0.67
  weight: 5.92
  effort: 1.4
  capability: push
- id: p9
  position: [3.64, 49.11]
  radius: 1.25
  weight: 2.37
  effort: 1.26
  capability: lift
- id: p10
  position: [58.17, 20.83]
  radius: 0.57
  weight: 2.27
  effort: 0.6
  capability: grip
- id: p11
  position: [74.67, 88.84]
  radius: 1.6
  weight: 0.55
  effort: 0.63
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
- [p10, p11]
