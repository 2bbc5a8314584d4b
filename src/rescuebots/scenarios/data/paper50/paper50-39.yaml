name: paper50-39
description: 'generated: graph star, 10 robots, 5 parts, 2 obstacles, 3 moving'
goal:
  position: [46.92, 32.41]
  radius: 6.85
obstacles:
- id: b0
  shape: rect
  min: [15.78, 68.63]
  max: [20.32, 75.98]
- id: b2
  shape: rect
  min: [70.83, 11.95]
  max: [80.53, 22.13]
dynamic_obstacles:
- id: d0
  position: [76.27, 50.39]
  radius: 2.5
  speed: 0.31
  heading: -2.54
- id: d1
  position: [66.92, 40.57]
  radius: 2.02
  speed: 0.75
  heading: -2.3
- id: d2
  position: [89.03, 12.04]
  radius: 2.17
  speed: 0.42
  heading: 1.35
robots:
- id: gripper-0
  position: [20.89, 31.45]
  heading: -2.08
  speed: 1.24
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 1.04
  detection_range: 13.01
- id: pusher-1
  position: [42.07, 15.21]
  heading: 1.97
  speed: 0.96
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.3
  operating_cost: 0.88
  detection_range: 6.58
- id: allround-2
  position: [15.41, 94.92]
  heading: 0.63
  speed: 0.97
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 2.83
  operating_cost: 3.15
  detection_range: 8.42
- id: pusher-3
  position: [61.51, 28.0]
  heading: 0.1
  speed: 0.98
  turn_rate: 0.37
  capabilities: [push]
  capacity: 2.54
  operating_cost: 1.02
  detection_range: 11.69
- id: pusher-4
  position: [41.7, 49.42]
  heading: 0.41
  speed: 0.9
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.09
  operating_cost: 0.85
  detection_range: 7.2
- id: allround-5
  position: [63.35, 49.41]
  heading: 2.82
  speed: 0.87
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 2.41
  operating_cost: 3.15
  detection_range: 9.52
- id: lifter-6
  position: [68.01, 72.66]
  heading: -1.4
  speed: 0.63
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 5.55
  operating_cost: 2.1
  detection_range: 13.15
- id: gripper-7
  position: [41.87, 28.2]
  heading: 1.28
  speed: 1.46
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.6
  operating_cost: 1.02
  detection_range: 12.01
- id: allround-8
  position: [75.32, 80.71]
  heading: -0.62
  speed: 1.09
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 2.83
  operating_cost: 2.4
  detection_range: 11.13
- id: gripper-9
  position: [72.92, 83.23]
  heading: -3.13
  speed: 1.29
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.79
  operating_cost: 1.04
  detection_range: 11.5
parts:
- id: p0
  position: [37.28, 49.23]
  radius: 0.98
  weight: 2.53
  effort: 0.97
  capability: grip
- id: p1
  position: [74.14, 24.83]
  radius: 1.01
  weight: 1.23
  effort: 1.35
  capability: grip
- id: p2
  position: [68.31, 67.24]
  radius: 1.61
  weight: 0.55
  effort: 0.71
  capability: lift
- id: p3
  position: [52.11, 76.82]
  radius: 0.86
  weight: 4.54
  effort: 1.44
  capability: push
- id: p4
  position: [38.19, 57.29]
  radius: 1.41
  weight: 3.57
  effort: 0.73
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
