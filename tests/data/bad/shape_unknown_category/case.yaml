what: a shape of a category FAME does not know
cli:
- inspect
- '{case}/shape/chair.json'
error: spaceship
