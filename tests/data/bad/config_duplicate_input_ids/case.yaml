what: two inputs with one id
workflow:
  config:
    inputs:
    - id: twice
      path: model
      category: table
    - id: twice
      path: model
      category: table
error: appear more than once
