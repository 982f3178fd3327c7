what: a part whose only triangle has no area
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
error: zero
