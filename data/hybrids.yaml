# Multi-functional crossover offspring of data/parents (fame hybrids --seed 0 --count 5):
# per pair of parents, the first valid offspring of 7-10 units whose combinatorial search finds
# both parents' categories at >= 0.9.
hybrids:
- a: chair
  b: shelf
  place: exchange
  replaced: [8, 9, 12]
  parts_b: [0, 1, 2, 3, 6]
  id: chair_shelf_5
  note: 'exchange, 9 units; combinatorial: chair 1.000, shelf 0.931'
- a: desk
  b: cart
  place: exchange
  replaced: [2, 3, 5, 6, 7]
  parts_b: [8, 13, 14, 15]
  id: desk_cart_42
  note: 'exchange, 7 units; combinatorial: desk 0.975, cart 0.900'
- a: desk
  b: shelf
  place: exchange
  replaced: [2, 5]
  parts_b: [0, 2, 7]
  id: desk_shelf_267
  note: 'exchange, 8 units; combinatorial: desk 1.000, shelf 0.906'
- a: cart
  b: chair
  place: exchange
  replaced: [10, 13]
  parts_b: [0, 10, 11, 12, 13]
  id: cart_chair_1122
  note: 'exchange, 9 units; combinatorial: cart 0.981, chair 0.934'
- a: chair
  b: desk
  place: exchange
  replaced: [7, 9, 10, 11, 12, 13]
  parts_b: [0, 1, 8, 9]
  id: chair_desk_3331
  note: 'exchange, 7 units; combinatorial: chair 0.938, desk 0.950'
