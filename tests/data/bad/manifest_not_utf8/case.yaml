what: a manifest in Latin-1, not UTF-8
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
error: not UTF-8
