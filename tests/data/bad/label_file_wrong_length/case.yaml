what: a label file with fewer labels than faces
cli:
- import
- '{case}/table.obj'
- -o
- '{out}'
- --category
- table
- --labels
- '{case}/table.labels'
error: label
