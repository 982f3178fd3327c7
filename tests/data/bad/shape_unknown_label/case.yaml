what: a part labelled with a label FAME does not know
cli:
- inspect
- '{case}/shape/chair.json'
error: flying
