what: the data set's truth.json names a part file the model does not have
cli:
- import
- '{case}/set/model'
- -o
- '{out}'
- --category
- table
workflow:
  input:
    path: set/model
    category: table
error: model/top.obj
