what: a misspelt config key
workflow:
  config:
    evolution:
      generatoins: 3
error: generatoins
