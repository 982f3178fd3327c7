# Source category words -> FAME categories (fame.vocab.CATEGORIES).
#
# Used by fame.importer to turn the free category word of a source model (the
# `category` key of a manifest.json, e.g. the IKEA words) into a category.
# The word is lower-cased before lookup. A word that is not listed gives no
# category (the shape's `categories` is []) and is kept in the shape's
# meta.source.category_word. The importer's `category` argument overrides it.
#
# IKEA words and why they map as they do:
#   bookcase -> shelf     open shelving unit
#   tvunit   -> tv_bench  TV bench / TV unit
#   swivel   -> chair     swivel office chair
#   toy      -> table     the "toy_table" models are small tables
#   box      -> cabinet   storage box (closed storage)
chair: chair
swivel: chair
stool: stool
bench: bench
sofa: sofa
bed: bed
crib: crib
table: table
toy: table
desk: desk
tvunit: tv_bench
tv_bench: tv_bench
bookcase: shelf
shelf: shelf
cabinet: cabinet
box: cabinet
basket: basket
cart: cart
stroller: stroller
coat_stand: coat_stand
