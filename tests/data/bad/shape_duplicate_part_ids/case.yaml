what: two parts with one id
cli:
- inspect
- '{case}/shape/chair.json'
error: duplicate
