what: parts is a string, not a list
cli:
- inspect
- '{case}/shape/chair.json'
error: parts
