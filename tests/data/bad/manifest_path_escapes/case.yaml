what: a manifest part file that points outside its folder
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
error: outside
