what: the mesh of a part graph cut off in the middle
cli:
- inspect
- '{case}/shape/chair.json'
error: chair.ply
