what: a largest interpenetration beyond the whole of a part
workflow:
  config:
    evolution:
      checks:
        interpenetration: 1.5
error: interpenetration
