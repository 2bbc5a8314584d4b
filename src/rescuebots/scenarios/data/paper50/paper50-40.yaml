name: paper50-40
description: 'generated: graph random, 10 robots, 11 parts, 0 obstacles, 3 moving'
goal:
  position: [42.46, 62.56]
  radius: 7.18
dynamic_obstacles:
- id: d0
  position: [80.66, 58.82]
  radius: 1.83
  speed: 0.28
  heading: 2.6
- id: d1
  position: [43.01, 14.3]
  radius: 2.3
  speed: 0.63
  heading: 2.67
  motion: random_walk
- id: d2
  position: [24.73, 81.36]
  radius: 1.41
  speed: 0.27
  heading: 2.09
robots:
- id: pusher-0
  position: [15.81, 14.89]
  heading: -2.69
  speed: 0.86
  turn_rate: 0.63
  capabilities: [push]
  capacity: 3.87
  operating_cost: 0.84
  detection_range: 6.8
- id: lifter-1
  position: [27.46, 60.96]
  heading: 1.16
  speed: 0.92
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.38
  operating_cost: 1.75
  detection_range: 13.64
- id: pusher-2
  position: [42.5, 62.59]
  heading: -2.92
  speed: 0.85
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.02
  operating_cost: 0.97
  detection_range: 12.25
- id: lifter-3
  position: [50.06, 24.78]
  heading: 0.14
  speed: 0.65
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 3.12
  operating_cost: 1.85
  detection_range: 10.54
- id: lifter-4
  position: [81.16, 47.8]
  heading: 2.06
  speed: 0.81
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 5.88
  operating_cost: 1.78
  detection_range: 10.32
- id: gripper-5
  position: [72.89, 9.66]
  heading: -3.04
  speed: 1.34
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 1.16
  detection_range: 10.64
- id: allround-6
  position: [78.66, 83.05]
  heading: 0.21
  speed: 1.03
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.95
  operating_cost: 2.73
  detection_range: 10.09
- id: lifter-7
  position: [68.33, 47.79]
  heading: -2.94
  speed: 0.79
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 3.44
  operating_cost: 2.2
  detection_range: 10.7
- id: allround-8
  position: [22.59, 98.46]
  heading: 2.16
  speed: 0.95
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.14
  operating_cost: 2.98
  detection_range: 12.32
- id: pusher-9
  position: [16.08, 38.2]
  heading: 1.31
  speed: 1.21
  turn_rate: 0.52
  capabilities: [push]
  capacity: 3.97
  operating_cost: 1.09
  detection_range: 11.88
parts:
- id: p0
  position: [43.09, 96.24]
  radius: 0.82
  weight: 2.61
  effort: 1.35
  capability: push
- id: p1
  position: [76.72, 49.66]
  radius: 1.68
  weight: 9.83
  effort: 1.01
  capability: push
- id: p2
  position: [36.62, 50.73]
  radius: 1.81
  weight: 1.23
  effort: 0.85
  capability: grip
- id: p3
  position: [91.59, 8.21]
  radius: 1.46
  weight: 0.5
  effort: 0.81
  capability: lift
- id: p4
  position: [58.64, 63.46]
  radius: 1.69
  weight: 6.42
  effort: 1.69
  capability: push
- id: p5
  position: [23.48, 31.88]
  radius: 1.39
  weight: 9.15
  effort: 1.06
  capability: push
- id: p6
  position: [76.8, 3.22]
  radius: 1.94
  weight: 1.09
  effort: 0.75
  capability: grip
- id: p7
  position: [14.7, 57.25]
  radius: 0.68
  weight: 5.48
  effort: 1.4
  capability: push
- id: p8
  position: [92.61, 34.06]
  radius: 1.8
  weight: 4.53
  effort: 1.27
  capability: lift
- id: p9
  position: [86.25, 42.74]
  radius: 1.01
  weight: 8.87
  effort: 1.25
  capability: push
- id: p10
  position: [50.71, 92.78]
  radius: 1.15
  weight: 4.4
  effort: 1.38
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p2, p4]
- [p3, p5]
- [p2, p6]
- [p1, p7]
- [p3, p8]
- [p2, p9]
- [p2, p10]
- [p3, p4]
- [p5, p10]
- [p1, p3]
