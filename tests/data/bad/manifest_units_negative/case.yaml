what: the metres of a stored unit given as a negative number
cli:
- import
- '{case}/model'
- -o
- '{out}'
- --category
- table
workflow:
  input:
    path: model
    category: table
error: units
