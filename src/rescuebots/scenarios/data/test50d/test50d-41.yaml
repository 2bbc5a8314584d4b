name: test50d-41
description: 'generated: graph none, 6 robots, 12 parts, 7 obstacles, 2 moving'
goal:
  position: [46.61, 40.17]
  radius: 7.13
obstacles:
- id: b0
  shape: rect
  min: [62.99, 37.44]
  max: [71.76, 43.59]
- id: c1
  shape: circle
  position: [8.12, 14.08]
  radius: 4.92
- id: c2
  shape: circle
  position: [15.86, 37.34]
  radius: 2.35
- id: b3
  shape: rect
  min: [75.04, 62.07]
  max: [88.79, 64.2]
- id: c4
  shape: circle
  position: [63.43, 32.26]
  radius: 3.47
- id: c6
  shape: circle
  position: [55.3, 90.15]
  radius: 4.06
- id: c7
  shape: circle
  position: [22.73, 59.83]
  radius: 5.03
dynamic_obstacles:
- id: d0
  position: [54.19, 12.86]
  radius: 1.45
  speed: 0.37
  heading: 1.84
  motion: random_walk
- id: d1
  position: [34.18, 52.84]
  radius: 2.36
  speed: 0.76
  heading: -0.95
robots:
- id: gripper-0
  position: [29.75, 49.1]
  heading: 2.94
  speed: 1.09
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.71
  operating_cost: 1.14
  detection_range: 10.75
- id: lifter-1
  position: [41.2, 69.81]
  heading: 0.74
  speed: 0.65
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 5.11
  operating_cost: 2.08
  detection_range: 13.85
- id: pusher-2
  position: [41.33, 80.43]
  heading: 2.35
  speed: 1.26
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.16
  operating_cost: 1.03
  detection_range: 8.15
- id: lifter-3
  position: [61.61, 78.84]
  heading: -0.41
  speed: 0.95
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 5.78
  operating_cost: 1.98
  detection_range: 12.57
- id: lifter-4
  position: [96.65, 19.88]
  heading: -3.12
  speed: 0.83
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 4.51
  operating_cost: 2.24
  detection_range: 6.82
- id: allround-5
  position: [87.74, 3.73]
  heading: 0.39
  speed: 1.02
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 3.26
  operating_cost: 3.23
  detection_range: 13.85
parts:
- id: p0
  position: [11.67, 82.79]
  radius: 1.56
  weight: 3.55
  effort: 0.72
  capability: grip
- id: p1
  position: [5.27, 4.87]
  radius: 1.82
  weight: 1.86
  effort: 1.54
  capability: grip
- id: p2
  position: [44.64, 18.91]
  radius: 1.71
  weight: 2.82
  effort: 1.96
  capability: grip
- id: p3
  position: [85.69, 17.92]
  radius: 1.72
  weight: 2.44
  effort: 1.41
  capability: grip
- id: p4
  position: [25.76, 93.17]
  radius: 1.32
  weight: 3.32
  effort: 1.16
  capability: push
- id: p5
  position: [57.23, 49.53]
  radius: 0.53
  weight: 2.36
  effort: 1.06
  capability: grip
- id: p6
  position: [58.65, 56.93]
  radius: 0.95
  weight: 2.48
  effort: 1.42
  capability: push
- id: p7
  position: [82.77, 47.73]
  radius: 1.31
  weight: 1.73
  effort: 1.85
  capability: grip
- id: p8
  position: [56.9, 17.24]
  radius: 0.94
  weight: 0.6
  effort: 13.23
  capability: grip
- id: p9
  position: [95.33, 35.59]
  radius: 1.21
  weight: 0.5
  effort: 1.24
  capability: grip
- id: p10
  position: [78.67, 2.58]
  radius: 0.67
  weight: 6.62
  effort: 0.92
  capability: lift
- id: p11
  position: [19.06, 22.82]
  radius: 0.84
  weight: 1.42
  effort: 1.11
  capability: grip
