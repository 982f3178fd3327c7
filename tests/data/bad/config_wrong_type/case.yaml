what: generations given as a word
workflow:
  config:
    evolution:
      generations: three
error: generations
