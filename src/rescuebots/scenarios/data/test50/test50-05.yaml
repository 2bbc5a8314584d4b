name: test50-05
description: 'generated: graph none, 6 robots, 12 parts, 12 obstacles, 2 moving'
goal:
  position: [57.6, 36.79]
  radius: 5.19
obstacles:
- id: c0
  shape: circle
  position: [14.04, 3.79]
  radius: 3.14
- id: c1
  shape: circle
  position: [31.89, 93.43]
  radius: 4.93
- id: c2
  shape: circle
  position: [52.78, 83.92]
  radius: 4.55
- id: b3
  shape: rect
  min: [49.51, 21.27]
  max: [54.24, 23.73]
- id: b4
  shape: rect
  min: [59.0, 62.33]
  max: [62.43, 71.69]
- id: c5
  shape: circle
  position: [33.3, 20.51]
  radius: 3.71
- id: c6
  shape: circle
  position: [34.85, 64.7]
  radius: 4.14
- id: c7
  shape: circle
  position: [68.47, 15.88]
  radius: 3.02
- id: b8
  shape: rect
  min: [28.85, 77.18]
  max: [37.21, 87.59]
- id: b9
  shape: rect
  min: [22.61, 65.65]
  max: [33.24, 72.55]
- id: b10
  shape: rect
  min: [0.79, 35.97]
  max: [12.28, 49.96]
- id: b11
  shape: rect
  min: [69.46, 41.11]
  max: [75.77, 50.94]
dynamic_obstacles:
- id: d0
  position: [14.65, 60.03]
  radius: 1.78
  speed: 0.33
  heading: 1.41
  motion: random_walk
- id: d1
  position: [87.55, 37.9]
  radius: 1.48
  speed: 0.57
  heading: 1.08
robots:
- id: pusher-0
  position: [92.36, 75.9]
  heading: -1.09
  speed: 0.96
  turn_rate: 0.56
  capabilities: [push]
  capacity: 3.8
  operating_cost: 0.82
  detection_range: 13.93
- id: gripper-1
  position: [59.76, 20.05]
  heading: -3.09
  speed: 1.41
  turn_rate: 0.3
  capabilities: [grip]
  capacity: 1.48
  operating_cost: 0.98
  detection_range: 11.44
- id: allround-2
  position: [19.16, 50.23]
  heading: 1.88
  speed: 0.98
  turn_rate: 0.32
  capabilities: [push, grip, lift]
  capacity: 3.41
  operating_cost: 3.14
  detection_range: 10.17
- id: lifter-3
  position: [87.97, 62.8]
  heading: 2.48
  speed: 0.81
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 3.07
  operating_cost: 1.72
  detection_range: 8.09
- id: pusher-4
  position: [26.7, 9.15]
  heading: 1.85
  speed: 0.95
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.71
  operating_cost: 1.11
  detection_range: 10.95
- id: pusher-5
  position: [59.46, 32.85]
  heading: -2.82
  speed: 0.87
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.62
  operating_cost: 0.86
  detection_range: 12.44
parts:
- id: p0
  position: [78.37, 64.35]
  radius: 0.65
  weight: 2.77
  effort: 1.54
  capability: grip
- id: p1
  position: [9.99, 15.88]
  radius: 1.02
  weight: 1.06
  effort: 6.9
  capability: grip
- id: p2
  position: [33.66, 39.72]
  radius: 1.7
  weight: 2.64
  effort: 0.61
  capability: lift
- id: p3
  position: [74.32, 31.9]
  radius: 1.81
  weight: 0.48
  effort: 1.59
  capability: push
- id: p4
  position: [75.93, 4.69]
  radius: 1.41
  weight: 2.72
  effort: 0.68
  capability: lift
- id: p5
  position: [91.02, 26.68]
  radius: 0.88
  weight: 1.42
  effort: 1.13
  capability: lift
- id: p6
  position: [44.83, 20.87]
  radius: 1.08
  weight: 1.04
  effort: 0.8
  capability: grip
- id: p7
  position: [81.92, 31.96]
  radius: 1.35
  weight: 4.84
  effort: 1.29
  capability: lift
- id: p8
  position: [86.97, 90.54]
  radius: 0.78
  weight: 2.76
  effort: 1.66
  capability: grip
- id: p9
  position: [17.48, 77.67]
  radius: 0.51
  weight: 5.27
  effort: 1.22
  capability: push
- id: p10
  position: [87.79, 77.36]
  radius: 1.82
  weight: 0.82
  effort: 1.14
  capability: push
- id: p11
  position: [45.3, 82.42]
  radius: 0.85
  weight: 2.21
  effort: 4.85
  capability: lift
