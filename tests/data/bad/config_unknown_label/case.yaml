what: a constraint label FAME does not know
workflow:
  config:
    evolution:
      constraints:
      - flying
error: flying
