what: a selection file that is not UTF-8
workflow:
  selections:
    gen1.txt: 'gen1_o0003 # café

      '
error: selection
