what: a model folder with nothing in it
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
error: no mesh files
make:
  empty: model
