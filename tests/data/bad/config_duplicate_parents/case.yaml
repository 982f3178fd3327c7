what: one parent listed twice
workflow:
  config:
    evolution:
      parents:
      - chair_0000
      - chair_0000
      - desk_0007
error: appears twice
