name: test50-27
description: 'generated: graph star, 7 robots, 3 parts, 0 obstacles, 2 moving'
goal:
  position: [58.47, 67.84]
  radius: 7.71
dynamic_obstacles:
- id: d0
  position: [88.36, 37.33]
  radius: 1.5
  speed: 0.46
  heading: 1.39
  motion: random_walk
- id: d1
  position: [3.87, 54.98]
  radius: 1.45
  speed: 0.73
  heading: -1.82
  motion: random_walk
robots:
- id: pusher-0
  position: [56.41, 74.94]
  heading: -1.12
  speed: 1.23
  turn_rate: 0.78
  capabilities: [push]
  capacity: 3.48
  operating_cost: 0.92
  detection_range: 13.62
- id: lifter-1
  position: [95.1, 61.17]
  heading: -0.4
  speed: 0.88
  turn_rate: 0.48
  capabilities: [lift, push]
  capacity: 5.64
  operating_cost: 1.76
  detection_range: 11.57
- id: lifter-2
  position: [55.75, 67.99]
  heading: -2.17
  speed: 0.63
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 4.16
  operating_cost: 1.83
  detection_range: 6.38
- id: gripper-3
  position: [76.43, 6.89]
  heading: -0.88
  speed: 1.21
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.07
  detection_range: 11.22
- id: lifter-4
  position: [48.21, 85.56]
  heading: -2.22
  speed: 0.9
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 4.94
  operating_cost: 1.72
  detection_range: 13.44
- id: allround-5
  position: [67.39, 38.93]
  heading: 2.43
  speed: 1.12
  turn_rate: 0.73
  capabilities: [push, grip, lift]
  capacity: 2.64
  operating_cost: 3.24
  detection_range: 10.87
- id: lifter-6
  position: [20.37, 39.89]
  heading: -1.68
  speed: 0.89
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 3.98
  operating_cost: 2.01
  detection_range: 10.7
parts:
- id: p0
  position: [57.65, 13.84]
  radius: 1.17
  weight: 3.8
  effort: 1.89
  capability: grip
- id: p1
  position: [84.46, 36.77]
  radius: 1.68
  weight: 6.86
  effort: 0.59
  capability: push
- id: p2
  position: [13.85, 29.62]
  radius: 0.94
  weight: 0.45
  effort: 26.42
  capability: push
edges:
- [p0, p1]
- [p0, p2]
