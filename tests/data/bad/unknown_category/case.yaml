what: a category FAME has no model for
cli:
- import
- '{case}/model'
- -o
- '{out}'
- --category
- spaceship
workflow:
  input:
    path: model
    category: spaceship
error: spaceship
