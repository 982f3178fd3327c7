what: a pick of an offspring of another generation
workflow:
  selections:
    gen1.txt: 'gen2_o0003

      '
error: not a shape of generation 1
