what: 'a 60-part model: imported whole'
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
ok:
  parts: 60
