name: test50c-21
description: 'generated: graph star, 9 robots, 12 parts, 3 obstacles, 2 moving'
goal:
  position: [38.12, 57.34]
  radius: 6.18
obstacles:
- id: u-base
  shape: rect
  min: [60.45, 49.16]
  max: [76.47, 50.66]
- id: u-left
  shape: rect
  min: [58.95, 33.14]
  max: [60.45, 50.66]
- id: u-right
  shape: rect
  min: [76.47, 33.14]
  max: [77.97, 50.66]
dynamic_obstacles:
- id: d0
  position: [95.84, 46.13]
  radius: 2.31
  speed: 0.31
  heading: -0.88
- id: d1
  position: [40.4, 58.21]
  radius: 1.34
  speed: 0.79
  heading: 2.66
robots:
- id: gripper-0
  position: [47.18, 21.8]
  heading: 0.87
  speed: 1.33
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.43
  operating_cost: 1.05
  detection_range: 11.81
- id: pusher-1
  position: [13.15, 19.53]
  heading: -1.25
  speed: 0.84
  turn_rate: 0.55
  capabilities: [push]
  capacity: 3.21
  operating_cost: 1.06
  detection_range: 13.95
- id: lifter-2
  position: [89.0, 60.22]
  heading: 2.61
  speed: 0.81
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 5.76
  operating_cost: 1.71
  detection_range: 9.44
- id: gripper-3
  position: [69.88, 37.14]
  heading: 0.33
  speed: 1.33
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.18
  detection_range: 9.54
- id: lifter-4
  position: [42.81, 11.06]
  heading: 1.99
  speed: 0.72
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 4.49
  operating_cost: 1.75
  detection_range: 13.88
- id: allround-5
  position: [21.58, 91.69]
  heading: -2.11
  speed: 0.86
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.85
  operating_cost: 2.59
  detection_range: 10.75
- id: pusher-6
  position: [93.18, 40.54]
  heading: 1.54
  speed: 1.29
  turn_rate: 0.57
  capabilities: [push]
  capacity: 2.08
  operating_cost: 1.16
  detection_range: 9.73
- id: allround-7
  position: [65.48, 73.0]
  heading: -1.32
  speed: 0.86
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 2.59
  operating_cost: 2.41
  detection_range: 10.22
- id: lifter-8
  position: [38.05, 86.86]
  heading: 2.34
  speed: 0.75
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 5.09
  operating_cost: 2.37
  detection_range: 13.03
parts:
- id: p0
  position: [88.96, 74.69]
  radius: 1.9
  weight: 1.1
  effort: 6.92
  capability: grip
- id: p1
  position: [72.89, 23.02]
  radius: 1.84
  weight: 3.92
  effort: 1.62
  capability: grip
- id: p2
  position: [6.94, 55.34]
  radius: 0.73
  weight: 1.17
  effort: 1.69
  capability: push
- id: p3
  position: [51.85, 4.58]
  radius: 0.83
  weight: 5.42
  effort: 1.21
  capability: grip
- id: p4
  position: [96.75, 32.16]
  radius: 2.0
  weight: 7.24
  effort: 1.75
  capability: lift
- id: p5
  position: [51.09, 61.75]
  radius: 0.73
  weight: 2.93
  effort: 1.59
  capability: push
- id: p6
  position: [7.39, 92.73]
  radius: 1.69
  weight: 2.06
  effort: 1.19
  capability: grip
- id: p7
  position: [71.98, 57.29]
  radius: 0.91
  weight: 4.33
  effort: 0.6
  capability: push
- id: p8
  position: [16.56, 40.58]
  radius: 1.57
  weight: 7.01
  effort: 0.72
  capability: lift
- id: p9
  position: [43.99, 29.4]
  radius: 1.56
  weight: 5.48
  effort: 2.21
  capability: push
- id: p10
  position: [43.98, 88.26]
  radius: 0.56
  weight: 4.54
  effort: 0.72
  capability: grip
- id: p11
  position: [10.07, 29.33]
  radius: 1.15
  weight: 6.85
  effort: 0.55
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
- [p0, p11]
