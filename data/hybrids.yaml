# Two-parent hybrids of the partial-matching experiment (the seed's chapter 5), composed
# from the default parents (data/parents) until the crossover operator exists.
# Each: the parts of parent `a` that stay, the parts of parent `b` that join them,
# and where they go: `beside` (b stands on the floor at +X, slid until it touches a)
# or `on_top` (b centred over a, lowered until it rests on it). Part ids are the parents'.
hybrids:
  - id: chair_desk
    note: a chair (without stretchers) beside a desk's top, drawer unit and legs
    a: chair
    parts_a: [0, 1, 2, 3, 4, 7, 8, 9, 10, 11, 12, 13]
    b: desk
    parts_b: [0, 1, 8, 9]
    place: beside
  - id: desk_shelf
    note: a desk's top, drawer unit and legs beside a shelf frame with two boards
    a: desk
    parts_a: [0, 1, 8, 9]
    b: shelf
    parts_b: [1, 2, 3, 5, 6, 7]
    place: beside
  - id: shelf_chair
    note: a shelf frame with one board beside a chair (without stretchers and rail)
    a: shelf
    parts_a: [1, 2, 3, 5, 6]
    b: chair
    parts_b: [0, 1, 2, 3, 4, 7, 8, 10, 11, 12, 13]
    place: beside
  - id: desk_chair
    note: a chair (without stretchers) standing on a desk's top, drawer unit and legs
    a: desk
    parts_a: [0, 1, 8, 9]
    b: chair
    parts_b: [0, 1, 2, 3, 4, 7, 8, 9, 10, 11, 12, 13]
    place: on_top
  - id: desk_cart
    note: a desk's top, drawer unit and legs beside a cart without its shelf board
    a: desk
    parts_a: [0, 1, 8, 9]
    b: cart
    parts_b: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14, 15]
    place: beside
