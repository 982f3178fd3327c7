# Keyword map: free-text source part words -> FAME part names (fame.vocab.PART_NAMES).
#
# A fallback only: part words of real data are inconsistent (IKEA: "leg1",
# "toppanel", "leftwall", "0_part0"), and labels are predicted from geometry,
# never from these names. fame.importer.part_name uses the map like this:
#   1. a source word is lower-cased and reduced to its letters
#      ("Leg_2" -> "leg", "table_top" -> "tabletop");
#   2. the rules are tried in order; a rule matches when one of its keywords
#      occurs anywhere in the word (so order matters: "backlegs" is a leg
#      because the leg rule comes before the back rule);
#   3. the rule's names are candidates: the first one that the shape's
#      category admits (fame.vocab.CATEGORY_PART_NAMES) is taken, else the
#      first one (e.g. "back" is `back` on a chair, `back_panel` on a shelf);
#   4. a part with several words takes the first word that matches a rule;
#      a part whose words match nothing is named `part`.
rules:
  - {keywords: [drawer], names: [drawer, drawer_unit]}
  - {keywords: [door], names: [door]}
  - {keywords: [handle, knob, pull], names: [handle]}
  - {keywords: [wheel, caster, castor], names: [wheel]}
  - {keywords: [mattress], names: [mattress]}
  - {keywords: [headboard], names: [headboard]}
  - {keywords: [footboard], names: [footboard]}
  - {keywords: [footrest], names: [footrest]}
  - {keywords: [pillow], names: [pillow]}
  - {keywords: [cushion], names: [cushion, seat]}
  - {keywords: [rocker], names: [rocker]}
  - {keywords: [hook], names: [hook]}
  - {keywords: [canopy], names: [canopy]}
  - {keywords: [basket], names: [basket]}
  - {keywords: [armrest, arm], names: [arm]}
  - {keywords: [leg, foot, feet], names: [leg, foot]}
  - {keywords: [seat], names: [seat, seat_slat]}
  - {keywords: [backpanel, backwall, backside, backboard, backplane], names: [back_panel, back]}
  - {keywords: [back], names: [back, back_panel]}
  - {keywords: [shelf, flat, horpan], names: [shelf_board]}
  - {keywords: [slat], names: [slat, seat_slat, back_slat]}
  - {keywords: [stretcher, support, supp, brace], names: [stretcher, apron, rail]}
  - {keywords: [apron], names: [apron, rail, stretcher]}
  - {keywords: [rail], names: [rail, apron, stretcher]}
  - {keywords: [bar], names: [stretcher, bar, rail]}
  - {keywords: [pole], names: [pole, column, post, stretcher]}
  - {keywords: [column, col], names: [column, post]}
  - {keywords: [post], names: [post, leg]}
  - {keywords: [top, table, desk], names: [top, seat]}
  - {keywords: [base, plinth], names: [base, bottom, star_leg]}
  - {keywords: [bottom, bot, floor], names: [bottom, shelf_board, base]}
  - {keywords: [divider, middle, center, centre, cent, mid], names: [divider, shelf_board]}
  - {keywords: [frame], names: [frame, back_frame]}
  - {keywords: [wall, side, panel, plane, pane, left, right], names: [side_panel, wall]}
