# Multi-functional crossover offspring of data/parents (fame hybrids --seed 0 --count 5):
# per pair of parents, the first valid offspring of 7-10 units whose combinatorial search finds
# both parents' categories at >= 0.9.
hybrids:
- a: cart
  b: chair
  place: exchange
  replaced: [13, 15]
  parts_b: [0, 4]
  id: cart_chair_30
  note: 'exchange, 9 units; combinatorial: cart 0.925, chair 0.904'
- a: desk
  b: cart
  place: exchange
  replaced: [2, 3, 5, 6, 7]
  parts_b: [8, 13, 14, 15]
  id: desk_cart_42
  note: 'exchange, 7 units; combinatorial: desk 0.969, cart 0.923'
- a: desk
  b: chair
  place: exchange
  replaced: [6]
  parts_b: [0, 8]
  id: desk_chair_69
  note: 'exchange, 7 units; combinatorial: desk 0.979, chair 0.927'
- a: desk
  b: shelf
  place: exchange
  replaced: [4, 7]
  parts_b: [4, 7]
  id: desk_shelf_317
  note: 'exchange, 7 units; combinatorial: desk 0.971, shelf 0.917'
- a: chair
  b: shelf
  place: exchange
  replaced: [3, 5, 6]
  parts_b: [0, 1, 2, 3, 5]
  id: chair_shelf_753
  note: 'exchange, 9 units; combinatorial: chair 0.973, shelf 0.904'
