name: smoke
seed: 7
count: 4
generator:
  team:
  - 3
  - 4
  parts:
  - 3
  - 4
  obstacles:
  - 0
  - 3
  dynamic:
  - 0
  - 1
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
  - chain
  - tree
  - star
  - none
