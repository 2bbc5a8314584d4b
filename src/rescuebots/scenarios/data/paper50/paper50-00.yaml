name: paper50-00
description: 'generated: graph cart, 8 robots, 10 parts, 11 obstacles, 2 moving'
goal:
  position: [46.04, 35.13]
  radius: 5.02
obstacles:
- id: c0
  shape: circle
  position: [94.86, 34.59]
  radius: 4.46
- id: c1
  shape: circle
  position: [28.03, 90.16]
  radius: 4.31
- id: b2
  shape: rect
  min: [78.39, 69.74]
  max: [86.6, 74.76]
- id: b3
  shape: rect
  min: [17.11, 6.9]
  max: [28.28, 14.82]
- id: b4
  shape: rect
  min: [75.15, 14.4]
  max: [77.96, 17.97]
- id: c5
  shape: circle
  position: [13.14, 30.43]
  radius: 4.76
- id: b6
  shape: rect
  min: [11.33, 6.72]
  max: [18.98, 15.75]
- id: b7
  shape: rect
  min: [48.31, 83.1]
  max: [52.23, 89.6]
- id: b8
  shape: rect
  min: [67.51, 65.84]
  max: [77.0, 72.21]
- id: c9
  shape: circle
  position: [25.34, 22.15]
  radius: 3.6
- id: c10
  shape: circle
  position: [76.0, 87.43]
  radius: 3.19
dynamic_obstacles:
- id: d0
  position: [95.92, 56.25]
  radius: 1.93
  speed: 0.45
  heading: -1.06
  motion: random_walk
- id: d1
  position: [69.0, 55.61]
  radius: 1.03
  speed: 0.77
  heading: -2.08
robots:
- id: pusher-0
  position: [32.65, 18.12]
  heading: -2.65
  speed: 0.85
  turn_rate: 0.75
  capabilities: [push]
  capacity: 2.02
  operating_cost: 1.2
  detection_range: 11.79
- id: pusher-1
  position: [91.4, 7.97]
  heading: 0.27
  speed: 1.2
  turn_rate: 0.7
  capabilities: [push]
  capacity: 3.48
  operating_cost: 1.03
  detection_range: 7.28
- id: gripper-2
  position: [70.73, 61.58]
  heading: 2.05
  speed: 1.37
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.09
  operating_cost: 1.0
  detection_range: 6.59
- id: lifter-3
  position: [88.79, 11.9]
  heading: 3.12
  speed: 0.91
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 5.55
  operating_cost: 2.31
  detection_range: 13.42
- id: lifter-4
  position: [2.8, 84.35]
  heading: 2.65
  speed: 0.65
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 5.28
  operating_cost: 1.61
  detection_range: 11.32
- id: lifter-5
  position: [44.8, 72.56]
  heading: -0.7
  speed: 0.89
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 4.46
  operating_cost: 1.68
  detection_range: 13.27
- id: allround-6
  position: [55.69, 36.85]
  heading: -2.19
  speed: 1.05
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 3.15
  operating_cost: 2.88
  detection_range: 10.11
- id: pusher-7
  position: [37.94, 71.56]
  heading: 0.52
  speed: 1.29
  turn_rate: 0.41
  capabilities: [push]
  capacity: 3.55
  operating_cost: 1.02
  detection_range: 12.32
parts:
- id: wheel-1
  position: [9.84, 41.66]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [22.06, 65.17]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [85.2, 86.36]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [59.73, 9.69]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [93.86, 78.99]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [72.65, 10.4]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [62.08, 64.23]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [78.13, 54.25]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [40.26, 80.52]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [66.45, 5.28]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
edges:
- [wheel-1, shaft-1]
- [wheel-2, shaft-1]
- [wheel-3, shaft-2]
- [wheel-4, shaft-2]
- [shaft-1, screw-1]
- [shaft-2, screw-2]
- [screw-1, bed]
- [screw-2, bed]
- [bed, handle]
