name: paper50-49
description: 'generated: graph chain, 5 robots, 10 parts, 7 obstacles, 0 moving'
goal:
  position: [46.19, 33.86]
  radius: 7.65
obstacles:
- id: c0
  shape: circle
  position: [17.89, 22.51]
  radius: 3.71
- id: b1
  shape: rect
  min: [8.06, 62.98]
  max: [18.53, 72.99]
- id: b2
  shape: rect
  min: [71.88, 61.92]
  max: [79.99, 75.82]
- id: c3
  shape: circle
  position: [24.8, 27.88]
  radius: 5.4
- id: b4
  shape: rect
  min: [3.47, 2.96]
  max: [10.03, 14.48]
- id: c5
  shape: circle
  position: [41.48, 92.31]
  radius: 4.33
- id: b6
  shape: rect
  min: [6.14, 63.26]
  max: [9.14, 65.3]
robots:
- id: lifter-0
  position: [60.01, 92.98]
  heading: -1.86
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 5.23
  operating_cost: 2.15
  detection_range: 10.25
- id: pusher-1
  position: [56.2, 42.85]
  heading: -0.96
  speed: 0.95
  turn_rate: 0.69
  capabilities: [push]
  capacity: 3.17
  operating_cost: 1.01
  detection_range: 10.42
- id: gripper-2
  position: [55.75, 53.75]
  heading: -1.78
  speed: 1.16
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 1.01
  detection_range: 11.09
- id: allround-3
  position: [86.6, 31.99]
  heading: 1.72
  speed: 1.03
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.4
  operating_cost: 2.46
  detection_range: 8.9
- id: allround-4
  position: [89.84, 75.71]
  heading: 1.22
  speed: 1.17
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 3.24
  operating_cost: 3.33
  detection_range: 7.83
parts:
- id: p0
  position: [59.3, 5.91]
  radius: 1.98
  weight: 4.49
  effort: 1.28
  capability: lift
- id: p1
  position: [51.95, 78.13]
  radius: 1.48
  weight: 0.54
  effort: 22.86
  capability: push
- id: p2
  position: [58.92, 23.34]
  radius: 0.92
  weight: 1.7
  effort: 0.54
  capability: grip
- id: p3
  position: [20.73, 49.11]
  radius: 0.79
  weight: 0.99
  effort: 1.89
  capability: push
- id: p4
  position: [93.55, 44.38]
  radius: 0.99
  weight: 6.35
  effort: 1.62
  capability: push
- id: p5
  position: [74.04, 40.26]
  radius: 1.42
  weight: 2.41
  effort: 2.78
  capability: grip
- id: p6
  position: [90.78, 77.65]
  radius: 1.13
  effort: 7.09
  capability: grip
- id: p7
  position: [72.7, 94.21]
  radius: 1.98
  weight: 0.55
  effort: 1.43
  capability: grip
- id: p8
  position: [46.3, 68.52]
  radius: 1.41
  weight: 2.33
  effort: 1.75
  capability: grip
- id: p9
  position: [62.47, 37.28]
  radius: 1.92
  weight: 1.78
  effort: 0.76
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
