what: a flat plate whose up cannot be detected and is not given
cli:
- import
- '{case}/model'
- -o
- '{out}'
- --category
- table
- --up
- auto
workflow:
  input:
    path: model
    category: table
    up_axis: auto
error: lie on a plane
