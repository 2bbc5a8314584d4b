name: test50-36
description: 'generated: graph cart, 6 robots, 10 parts, 5 obstacles, 1 moving'
goal:
  position: [48.8, 55.76]
  radius: 6.32
obstacles:
- id: u-base
  shape: rect
  min: [55.19, 43.98]
  max: [75.95, 45.48]
- id: u-left
  shape: rect
  min: [53.69, 23.22]
  max: [55.19, 45.48]
- id: u-right
  shape: rect
  min: [75.95, 23.22]
  max: [77.45, 45.48]
- id: c0
  shape: circle
  position: [19.62, 55.71]
  radius: 5.75
- id: b1
  shape: rect
  min: [14.22, 39.99]
  max: [24.86, 48.67]
dynamic_obstacles:
- id: d0
  position: [14.08, 15.33]
  radius: 2.1
  speed: 0.39
  heading: -2.59
  motion: random_walk
robots:
- id: lifter-0
  position: [10.56, 20.65]
  heading: 3.07
  speed: 0.69
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 4.94
  operating_cost: 2.33
  detection_range: 8.01
- id: gripper-1
  position: [2.91, 76.86]
  heading: -2.21
  speed: 1.12
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.89
  detection_range: 7.0
- id: lifter-2
  position: [72.29, 70.78]
  heading: -0.38
  speed: 0.61
  capabilities: [lift, push]
  capacity: 4.99
  operating_cost: 1.71
  detection_range: 12.2
- id: pusher-3
  position: [56.21, 10.15]
  heading: 2.63
  speed: 1.25
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.23
  operating_cost: 0.86
  detection_range: 6.67
- id: pusher-4
  position: [33.34, 42.1]
  heading: -1.55
  speed: 1.25
  turn_rate: 0.39
  capabilities: [push]
  capacity: 2.56
  operating_cost: 1.09
  detection_range: 8.14
- id: allround-5
  position: [28.97, 20.81]
  heading: 2.77
  speed: 1.18
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 2.84
  operating_cost: 3.58
  detection_range: 9.05
parts:
- id: wheel-1
  position: [62.87, 75.7]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [38.38, 75.37]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [12.39, 66.97]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [85.65, 42.93]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [80.18, 58.11]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [30.98, 63.49]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [83.5, 10.76]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [21.59, 27.23]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [37.77, 40.5]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [71.06, 37.55]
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
