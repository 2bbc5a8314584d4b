name: test50b
seed: 6151
count: 50
generator:
  team:
  - 3
  - 10
  parts:
  - 3
  - 12
  obstacles:
  - 0
  - 12
  dynamic:
  - 0
  - 3
  heavy_share: 0.25
  hard_share: 0.2
  concave_share: 0.2
  world:
  - 100.0
  - 100.0
  detection:
  - 6.0
  - 14.0
  shapes:
  - cart
  - chain
  - tree
  - star
  - random
  - none
