what: a source that does not exist
cli:
- import
- '{case}/no_such_model'
- -o
- '{out}'
- --category
- table
workflow:
  input:
    path: no_such_model
    category: table
error: source not found
