# Typical size of each category: the median box diagonal, in metres, of ten library
# shapes of seed 1 (`fame.library.generate(category, 1, i)`, i < 10). A shape whose
# units are not known (an import normalised to a unit diagonal, with no `units` in its
# manifest) is taken to be this size for its first category when the space a person
# needs is measured (fame.functionality.room). tests/test_room.py checks the table
# against the library.
chair: 1.13
stool: 0.84
bench: 1.72
sofa: 2.14
bed: 2.69
crib: 1.92
table: 1.38
desk: 1.53
tv_bench: 1.84
shelf: 1.58
cabinet: 1.27
basket: 0.69
cart: 1.51
stroller: 1.6
coat_stand: 1.95
