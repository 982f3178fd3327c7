evolution:
  generations: [3
  seed: 0
