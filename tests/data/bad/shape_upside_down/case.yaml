what: 'a table stored upside down, up not given: detected and turned'
cli:
- import
- '{case}/model'
- -o
- '{out}'
- --category
- table
ok:
  up_axis: -z
