what: the data set's truth.json gives a part a label that is not a functionality label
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
error: "'standing'"
