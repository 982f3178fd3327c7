what: a part file that is a symbolic link to a file outside the folder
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
make:
  symlink:
  - model/leg_9.obj
  - ../case.yaml
