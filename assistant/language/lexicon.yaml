# The robot's vocabulary (paper §4.4): every catalogue label with the words people use for it.
# Loaded by assistant/language/lexicon.py (path: config.yaml language.lexicon); unknown keys are
# an error naming this file and the key. A word not listed here is reported back by name.
#
# Per attribute kind, each entry is   canonical: {words: [...], covers: {label: weight}}
#   words   surface forms (single words or phrases; plurals of single words are generated)
#   covers  catalogue labels the word refers to with a weight (default {canonical: 1.0});
#           hypernyms (fruit, container) cover several labels, colour neighbours people confuse
#           (gray/silver, brown/orange) cover each other with a lower weight.
# Phrases may use alternations: "{nearest|closest} to {you|me}" expands to 4 phrases.

labels:                      # the catalogue (docs/CONTRACTS.md, paper Table 3); checked against robot.catalogue
  name: [apple, bag, banana, block, bottle, bowl, box, bucket, can, cup, jar, mug, orange, pear, tape]
  color: [red, orange, yellow, green, dark green, blue, light blue, purple, pink, brown, black, white, gray, silver, transparent]
  shape: [arch, bag, bowl, circular, cuboid, cylinder, ellipsoid, rectangle, triangular]
  material: [ceramic, fabric, foam, glass, metal, natural, paper, plastic, wood]

name:
  apple: {words: [apple]}
  bag: {words: [bag, sack, pouch, bean bag, beanbag, shopping bag, tote bag, tote]}
  banana: {words: [banana]}
  block: {words: [block, cube, brick, building block, toy block]}
  bottle: {words: [bottle, water bottle, flask, soda bottle, thermos]}
  bowl: {words: [bowl, dish, soup bowl, salad bowl]}
  box: {words: [box, cardboard box, food box, carton, crate, cereal box, package, packet, parcel, shoebox, shoe box]}
  bucket: {words: [bucket, pail, basket, bin, tub]}
  can: {words: [can, soda, coke, pepsi, tin, tin can, soda can, coke can, pepsi can, drink can, beer can, tin of soda, canister, cola, cola can, soft drink]}
  cup: {words: [cup, beaker, tumbler, teacup, coffee cup, drinking cup], covers: {cup: 1.0, mug: 0.3}}
  jar: {words: [jar, pot, jam jar, vase]}
  mug: {words: [mug, coffee mug, tea mug], covers: {mug: 1.0, cup: 0.3}}
  orange: {words: [orange]}
  pear: {words: [pear]}
  tape: {words: [tape, roll of tape, tape roll, duct tape, sticky tape, scotch tape, rolls of tape, masking tape, adhesive tape, roll]}
  fruit:
    words: [fruit, piece of fruit, pieces of fruit, bit of fruit, bits of fruit]
    covers: {apple: 1.0, banana: 1.0, orange: 1.0, pear: 1.0}
  container:   # the open containers of the catalogue; a cup or a jar is one only loosely
    words: [container, receptacle, vessel]
    covers: {box: 1.0, bowl: 1.0, bucket: 1.0, cup: 0.4, mug: 0.4, jar: 0.4, bottle: 0.4}

color:
  red: {words: [red, scarlet, crimson, bright red, dark red, maroon, cherry red], covers: {red: 1.0, pink: 0.2, orange: 0.2}}
  orange: {words: [orange], covers: {orange: 1.0, brown: 0.3, red: 0.2, yellow: 0.2}}
  yellow: {words: [yellow, golden, gold, lemon, bright yellow], covers: {yellow: 1.0, orange: 0.2}}
  green: {words: [green, light green, lime, lime green, bright green], covers: {green: 1.0, dark green: 0.5}}
  dark green: {words: [dark green, deep green, forest green, olive], covers: {dark green: 1.0, green: 0.4}}
  blue: {words: [blue, dark blue, navy, navy blue, royal blue, bright blue], covers: {blue: 1.0, light blue: 0.5}}
  light blue: {words: [light blue, sky blue, pale blue, cyan, turquoise, teal, baby blue, aqua], covers: {light blue: 1.0, blue: 0.4}}
  purple: {words: [purple, violet, lilac, lavender, mauve], covers: {purple: 1.0, pink: 0.3}}
  pink: {words: [pink, magenta, rose, hot pink, fuchsia], covers: {pink: 1.0, purple: 0.3, red: 0.2}}
  brown: {words: [brown, tan, beige, dark brown, light brown, khaki], covers: {brown: 1.0, orange: 0.3}}
  black: {words: [black, dark, charcoal], covers: {black: 1.0, gray: 0.2}}
  white: {words: [white, cream, ivory, off white], covers: {white: 1.0, gray: 0.2, transparent: 0.2}}
  gray: {words: [gray, grey, dark gray, dark grey, light gray, light grey], covers: {gray: 1.0, silver: 0.4}}
  silver: {words: [silver, silvery, chrome], covers: {silver: 1.0, gray: 0.4}}
  transparent: {words: [transparent, clear, see through, translucent], covers: {transparent: 1.0, white: 0.2}}

shape:
  arch: {words: [arch, arched, arch shaped, bridge shaped]}
  bag: {words: [bag shaped, baggy]}
  bowl: {words: [bowl shaped]}
  circular: {words: [circular, ring shaped, ring, circle, disc shaped, donut shaped, disc, disk]}
  round:                     # people's "round" covers circles, balls and cylinders
    words: [round, rounded]
    covers: {circular: 1.0, ellipsoid: 1.0, cylinder: 1.0}
  cuboid: {words: [cuboid, cuboidal, cubic, boxy, box shaped, cube shaped, square, block shaped]}
  cylinder: {words: [cylinder, cylindrical, tube, tubular, cylinder shaped]}
  ellipsoid: {words: [ellipsoid, ellipsoidal, oval, egg shaped, elliptical, spherical, ball shaped, ball, sphere]}
  rectangle: {words: [rectangle, oblong, flat, plate shaped]}
  rectangular:
    words: [rectangular]
    covers: {rectangle: 1.0, cuboid: 1.0}
  triangular: {words: [triangular, triangle, triangle shaped, wedge, wedge shaped, prism, pyramid]}

material:
  ceramic: {words: [ceramic, porcelain, china, pottery, clay]}
  fabric: {words: [fabric, cloth, textile, cotton, woven]}
  foam: {words: [foam, sponge, spongy, styrofoam, foamy]}
  glass: {words: [glass, glassy]}
  metal: {words: [metal, metallic, steel, aluminium, aluminum, iron]}
  natural: {words: [natural, organic]}
  paper: {words: [paper, cardboard, carton, papery]}
  plastic: {words: [plastic]}
  wood: {words: [wood, wooden, timber]}

# Group-based relations (Alg. 2). words: adjectives before the head ("the leftmost block", "the
# left one"); phrases: after the head, when NOT followed by "of" ("the block on the left").
group:
  leftmost:
    words: [leftmost, left most, left, farthest left, furthest left, most left, far left, lefthand, left hand]
    phrases: ["{on|at|to|in} the {left|far left|left side|left hand side|left end|left edge}", "{farthest|furthest} {to the left|left}", "most to the left", "{on|at|in} the {very|extreme} left", "{on|at|in} the {leftmost|left most} {position|place|spot|side|end|}", "{on|at|in} the left {position|place|spot}", "{more|further|farther} {to the left|left}"]
  rightmost:
    words: [rightmost, right most, right, farthest right, furthest right, most right, far right, righthand, right hand]
    phrases: ["{on|at|to|in} the {right|far right|right side|right hand side|right end|right edge}", "{farthest|furthest} {to the right|right}", "most to the right", "{on|at|in} the {very|extreme} right", "{on|at|in} the {rightmost|right most} {position|place|spot|side|end|}", "{on|at|in} the right {position|place|spot}", "{more|further|farther} {to the right|right}"]
  foremost:
    words: [foremost, frontmost, front most, front, nearest, closest, nearer, closer, near, front row]
    phrases: ["{in|at|on} the {front|very front|far front|front row|foremost position|frontmost position}", "{nearest|closest|nearer|closer} {to you|to me|to us|to the robot|to the camera|you|me|us|the robot|the camera}", "{in|at} front", "most in front", "more {in front|to the front|forward}", "along the {front|front edge|near side|near edge}"]
  backmost:
    words: [backmost, back most, rearmost, hindmost, back, rear, farthest, furthest, farther, further, far, back row]
    phrases: ["{in|at|on} the {back|rear|far back|very back|back row|backmost position}", "{farthest|furthest|farther|further} {from you|from me|from us|from the robot|from the camera|away|back|away from you|away from me|away from the robot}", "at back", "most in the back", "more {in the back|to the back|at the back|back}", "along the {back|back edge|far side|far edge}"]
  highest:
    words: [highest, tallest, higher, taller, tall, high, topmost, uppermost]
  lowest:
    words: [lowest, shortest, flattest, lower, shorter, flatter, low, short]
  widest:
    words: [widest, broadest, thickest, fattest, longest, wider, broader, thicker, fatter, longer, wide, broad, thick, fat, long]
  narrowest:
    words: [narrowest, thinnest, slimmest, skinniest, slenderest, narrower, thinner, slimmer, narrow, thin, slim, skinny, slender]
  largest:
    words: [largest, biggest, greatest, hugest, larger, bigger, large, big, huge, giant, enormous, massive]
  smallest:
    words: [smallest, tiniest, littlest, smaller, tinier, small, tiny, little, mini]

# Binary relations (Alg. 1): phrases that take a landmark after them.
binary:
  left: ["{to|on|at|in} the {left|left side|left hand side} of", "left of", "leftward of", "to the left side of", "left to", "to the left to"]
  right: ["{to|on|at|in} the {right|right side|right hand side} of", "right of", "rightward of", "to the right side of", "right to", "to the right to"]
  in_front_of: ["in front of", "{in|at|on|to} the front of", "before", "{nearer|closer} {than|to you than|to me than|to the robot than}"]
  behind: ["behind", "{at|in|on|to} the {back|rear} of", "in back of", "back of", "behind of", "beyond", "{farther|further} {than|from you than|from me than|back than|away than}"]

# Action verbs (the paper's PickUp(src), PutDown(dest) and move = both). Anything else in verb
# position is a task word ("sort", "stack", "put away") the robot may learn.
verbs:
  pick: [pick up, pick, grab, take, lift, get, fetch, grasp, seize, collect, hold, raise, pick out, give, hand]
  put: [put down, put, place, drop, set down, set, lay down, lay, release, leave, deposit, position]
  move: [move, bring, carry, transfer, shift, relocate, transport, slide, push]
  # locate: find the object only (the ground command, "where is the red cup?"); no motion
  locate: [find, locate, select, choose, point to, point at, show me, show, identify, detect, look at, look for, search for, indicate, highlight, touch, where is, where are, which is, spot]

# Task words people are likely to teach (only for the speech grammar: any unknown leading verb is a task).
task_words: [sort, stack, arrange, organize, organise, tidy up, clean up, put away, group, line up, gather, pile up, clear away]

# Names you can put things into ("put it to the box" = into it; "to the block" = on top of it).
receptacles: [box, bowl, bucket, cup, mug, jar, container]

# Phrasal task words: verb + particle that is a task, not an action ("put away").
task_particles: [away, together, aside, out, in order, up]   # "put away"; "up" only after unknown verbs ("tidy up")

nameless: [object, thing, one, item, piece, stuff, toy, entity]
anaphora:
  singular: [it, that, this, that one, this one, the same one, the same, same one, the one you are holding, what you are holding, the one in your hand]
  plural: [them, those, these, they, those ones, these ones]
determiners: [the, a, an, this, that, these, those, my, your, any, some, our]
quantifiers:
  all: [all, all of, all the, every, everything, all of the]
  each: [each, each of, each of the]
  both: [both, both of, both of the]
  two: [two, the two, two of the]
  three: [three, the three, three of the]
  four: [four, the four, four of the]
ground: [ground, floor, table, surface, tabletop, table top, ground plane, bare floor]
# Relative-clause markers before a relation or attribute: "the cup that is to the right of ...".
relative: ["{that|which|who} {is|are|sits|sit|stands|stand|lies|lie|rests|rest}", "{that|which|who} {is|are} {sitting|standing|lying|placed|located|positioned|situated|resting|currently}", "{located|placed|sitting|standing|lying|positioned|situated|resting}", "{that is|which is|} {made of|made from|built of|made out of}"]
destination:
  "on": [on top of, "on", onto, upon, atop, on to, over, on the top of]
  in: [in, into, inside, inside of, in to, within]
  to: [to, toward, towards]
  near: [next to, beside, by, near, close to, near to, nearby, alongside]
criterion:
  name: [type, kind, name, category, class, types, kinds, names, categories]
  color: [color, colour, colors, colours]
  shape: [shape, shapes, form]
  material: [material, materials]
  size: [size, sizes]
# Words that carry no meaning for the robot and are skipped anywhere.
fillers: [please, kindly, uh, um, uhm, er, erm, hmm, ah, for me, for us, directly, immediately, exactly, right now, now, then, just, ok, okay, hey, again, too, also, very, carefully, gently, quickly, slowly, "{can|could|would|will} you", "i {want|would like|need} you to", "go ahead and", "try to", "and then", "so", "well", "bit", "a bit", whole, entire, "all right", alright]

# Whole-utterance forms of the dialog (checked before the command grammar).
cancel: [cancel, forget it, forget about it, never mind, nevermind, stop, abort, stop teaching, cancel that, cancel it, forget that, quit teaching]
affirm: ["yes", yeah, yep, correct, exactly, sure, affirmative, that is right, that is correct, yes please]
deny: ["no", nope, wrong, not that one, that is wrong, incorrect, negative]
teach_end: ["now you {achieve|do|complete|perform|finish|accomplish} the {task} action", "that is how {you|to} {task}", "this is how {you|to} {task}", "that is how you do {task}", "now you know how to {task}", "now you can {task}", "done", "i am done", "finished", "that is it", "that is all", "all done", "we are done", "the end", "task complete", "end of teaching"]
query: ["what does {task} mean", "what is {task}", "what do you mean by {task}", "how do you {task}", "what is the {task} task", "what does it mean to {task}", "tell me what {task} means", "do you know how to {task}", "explain {task}"]

# ---- The wider referring language (improved grammar). The speech grammar reads none of the
# sections below, so the recogniser's language is unchanged by them.
ordinals:                    # rank along the next direction or measure word ("the second largest")
  "1": [first, 1st]
  "2": [second, 2nd]
  "3": [third, 3rd]
  "4": [fourth, 4th]
  "5": [fifth, 5th]
  "6": [sixth, 6th]
  "7": [seventh, 7th]
  "8": [eighth, 8th]
  "9": [ninth, 9th]
  "10": [tenth, 10th]
  "-1": [last, final, very last]
  "-2": ["second {to|from} last", second last, next to last, penultimate, last but one]
  "-3": ["third {to|from} last", third last]
# "from the left": the direction an ordinal counts along (after the head or after the ordinal).
ordinal_from:
  highest: ["from the top", "from the top of {the stack|the tower|the pile|it}", "counting from the top", "down from the top"]
  lowest: ["from the bottom", "from the bottom of {the stack|the tower|the pile|it}", "counting from the bottom", "up from the bottom"]
  leftmost: ["from the {left|left side|left end|left hand side}", from left, "{counting|starting} from the left"]
  rightmost: ["from the {right|right side|right end|right hand side}", from right, "counting from the right", "starting from the right"]
  foremost: ["from the {front|front side|near side|near end|robot|camera}", "{counting|starting|} from {you|the robot|the front}", "{nearest|closest} {to you|to the robot|you|the robot|}", from front]
  backmost: ["from the {back|rear|far side|far end|back side}", "{farthest|furthest} {from you|from the robot|}", from back]
  # Counted from the speaker's side (language.speaker): "the second cup from my left".
  speaker_leftmost: ["from my {left|left side|left end|left hand side}", "counting from my left", "starting from my left"]
  speaker_rightmost: ["from my {right|right side|right end|right hand side}", "counting from my right", "starting from my right"]
  speaker_foremost: ["from {my end|my side|me|where i am|where i stand}", "counting from {my end|my side|me}", "{nearest|closest} to me"]
  speaker_backmost: ["{farthest|furthest} from me", "from the end farthest from me"]
middle: [middle, center, centre, central, midmost, centermost, centremost, halfway, "{in|at} the {middle|center|centre|very middle}", "in between the others", "between the others", "{in|at} the {middle|center|centre} of {the row|the line|them|the others|the group|the table|the bunch|the floor|everything}"]
# Negation of a description: "the non-red block", "the block that is not red", exclusion phrases.
negation:
  prefix: [non, not]
  conjunction: [nor]
  predicate: [not, "is not", "are not", "that is not", "which is not", "that are not", "that is neither", "is neither", neither, isnt, "that does not have", "which does not have", "does not have", without, "with no", "that has no", "which has no", "having no", "that does not contain", "which does not contain", "that does not hold", "which does not hold"]
  except: [except, "except for", "but not", but, "other than", "apart from", "aside from", excluding, besides, "not including", "save for", "instead of", "rather than", "anything but"]
other: [other, another, "the remaining", remaining, "the other one", "the other ones", else]
# Rows, columns and groups found in the perceived layout.
layout:
  row: [row, rank]
  line: [line, straight line, chain, string, sequence]
  diagonal: [diagonal, diagonal line, slanted line]
  column: [column, col, file, queue]
  group: [group, cluster, bunch, set, collection, clump, lot, grid, arrangement, formation, block of blocks]
  stack: [stack, tower, pile, heap]
layout_side:
  back: [back, rear, far, farther, further, farthest, furthest, behind, top, last, second, upper, rearmost, backmost, "farthest from you"]
  front: [front, near, nearer, nearest, closest, closer, first, bottom, lower, frontmost, foremost]
  left: [left, leftmost, left hand]
  right: [right, rightmost, right hand]
  middle: [middle, center, centre, central]
  tall: [tall, taller, tallest, high, higher, highest, big, bigger, biggest, large, larger, largest]
  short: [short, shorter, shortest, low, lower, lowest, small, smaller, smallest, little]
# After a layout word: which one ("the row of blocks in front of the robot" = the front row).
layout_post:
  front: ["in front", "in front of {the robot|you|me|the camera}", "{nearest|closest|nearer|closer} to {you|the robot|the camera}", "at the front", "in the front", "near you", "near the robot"]
  back: ["{at|in} the back", "behind the others", "{farthest|furthest} from {you|the robot}", "at the rear", "in the rear", "further away", "farther away", "behind the first", "behind it"]
  left: ["on the left", "to the left", "on the left side", "at the left"]
  right: ["on the right", "to the right", "on the right side", "at the right"]
# Directions in the speaker's frame ("my left"). Keys are the speaker's own directions; with
# language.speaker: across (a speaker facing the robot) "my left" is the robot's right.
speaker:
  leftmost: ["{on|to|at} my {far|very|} left", "{on|to|at} my left {side|hand side}", "my left", "{on|to} the left {from my side|from where i am|from where i stand|from my point of view|from my view|as i see it}", "leftmost from my side", "farthest to my left"]
  rightmost: ["{on|to|at} my {far|very|} right", "{on|to|at} my right {side|hand side}", "my right", "{on|to} the right {from my side|from where i am|from where i stand|from my point of view|from my view|as i see it}", "rightmost from my side", "farthest to my right"]
  foremost: ["{nearest|closest|nearer|closer} {to me|me|to us|us}", "in front of me", "near me", "by me", "{on|at} my side", "on my end"]
  backmost: ["{farthest|furthest} {from me|from us|away from me}", "far from me", "far away from me"]
# "at the far end of the column": a layout, and the side of it when the end is named ("any": either end).
layout_end:
  backmost: ["{at|on|from|near} the {far|back|rear|top} end of"]
  foremost: ["{at|on|from|near} the {near|front|bottom} end of"]
  leftmost: ["{at|on|from|near} the left end of"]
  rightmost: ["{at|on|from|near} the right end of"]
  any: ["{at|on|from|near} the {end|ends|edge|tip} of", "{at|on} {either|one} end of"]
# Corners named by two sides: "the object in the back left corner" (two superlatives at once).
corners:
  backmost leftmost: ["{in|at|on|from} the {back|far|rear|top} left corner", "{in|at|on|from} the left {back|far|rear} corner", "{in|at} the {back|far|rear} left", "back left corner"]
  backmost rightmost: ["{in|at|on|from} the {back|far|rear|top} right corner", "{in|at|on|from} the right {back|far|rear} corner", "{in|at} the {back|far|rear} right", "back right corner"]
  foremost leftmost: ["{in|at|on|from} the {front|near|bottom} left corner", "{in|at|on|from} the left {front|near} corner", "{in|at} the front left", "front left corner"]
  foremost rightmost: ["{in|at|on|from} the {front|near|bottom} right corner", "{in|at|on|from} the right {front|near} corner", "{in|at} the front right", "front right corner"]
# Robot-frame markers that say nothing more ("on your left", "from where you are").
# A leading speaker-frame phrase turns every direction of the sentence to the speaker's side
# ("from my side, the leftmost block" = the leftmost as the speaker sees it).
speaker_frame: ["from my {side|end|point of view|perspective|view|position}", "from where i am {standing|sitting|}", "from where i stand", "as i see it", "the way i see it", "looking from my side", "from my side of the table", "seen from my side"]
robot_frame: ["from where you are", "from where you stand", "from your side", "from your point of view", "from your view", "as you see it", "from your perspective", "from the robot's side", "from the robot s view", "from the robot"]
robot_groups:
  leftmost: ["{on|to|at} your {far|very|} left", "your left", "{on|to|at} your left {side|hand side}", "on the robot left", "to the robot left"]
  rightmost: ["{on|to|at} your {far|very|} right", "your right", "{on|to|at} your right {side|hand side}", "on the robot right", "to the robot right"]
  foremost: ["{nearest|closest|nearer|closer} to {yourself|your arm|your hand|your base}", "{in|at} front of {you|the robot}", "near you", "near the robot", "{in|at} the front of the table", "by you"]
  backmost: ["far from you", "{at|in|on} the {far|back} {side|end|edge} of the table", "far side", "{at|on} the far end"]
# More superlative words (typed language): "the top block", "the block at the bottom".
group_more:
  highest: [top, upper, uppermost, "top most", "{at|on} the top", "on the very top", "at the very top"]
  lowest: [bottom, bottommost, "bottom most", "{at|on} the bottom", "at the very bottom", "lowermost"]
# More nameless heads and numbers.
nameless_more: [whatever, anything, something, "any one", "the one"]
# A bare "is" after a nameless head starts a predicate too: "whatever is between the apple and the can".
relative_more: ["is", "are", "is sitting", "is standing", "is lying", "is placed"]
numbers:
  "1": [one]
  "2": [two, "2"]
  "3": [three, "3"]
  "4": [four, "4"]
  "5": [five, "5"]
  "6": [six, "6"]
  "7": [seven, "7"]
  "8": [eight, "8"]
  "9": [nine, "9"]
  "10": [ten, "10"]
# Size and form words that compare an object with its look-alikes (not shapes).
properties:
  flat: [flat, squat, "flat one"]
  medium: [medium, "medium sized", "medium size", "mid sized", "average sized", "normal sized"]   # the middle size of its look-alikes   # "flattest" stays the superlative lowest (the benchmark writers use it so)
# More binary relations: support, containment, distance, comparatives, closest/farthest.
relations:
  "on": ["on top of", "on", "off", "off the top of", "from the top of", "off of", "sitting on", "resting on", "stacked on", "stacked on top of", "lying on", "standing on", "placed on", "atop", "upon", "onto", "over", "on the top of", "above"]
  under: ["under", "underneath", "below", "beneath", "supporting", "holding up", "carrying"]
  in: ["in", "inside", "inside of", "within", "into", "contained in", "held in", "sitting in", "lying in", "out of", "from", "from inside", "out from", "taken from"]
  contains: ["with", "containing", "that contains", "which contains", "that holds", "which holds", "that has", "which has", "holding", "that have", "having"]
  near: ["next to", "beside", "by", "near", "close to", "near to", "nearby", "alongside", "adjacent to", "right next to", "right by", "next to the", "close by", "by the side of", "at the side of", "neighbouring", "neighboring", "touching"]
  far: ["far from", "far away from", "away from", "distant from", "farther away from"]
  closest: ["{closest|nearest} to", "{closest|nearest}", "most near to", "the closest to", "the nearest to"]
  farthest: ["{farthest|furthest} from", "{farthest|furthest} away from", "most distant from", "the farthest from"]
  bigger: ["{bigger|larger|greater} than", "as big as"]
  smaller: ["{smaller|littler|tinier} than", "less big than"]
  taller: ["{taller|higher} than"]
  shorter: ["{shorter|lower|flatter} than"]
  wider: ["{wider|broader|fatter|thicker} than"]
  narrower: ["{narrower|thinner|slimmer|skinnier} than"]
  between: ["between", "in between", "betwixt", "amid", "amidst", "sandwiched between", "halfway between", "right between"]
# Surfaces a reference can stand on ("the block on the floor": on the support plane, not stacked).
# Containers that hold nothing: "the empty box".
support:
  on_surface: ["on the {ground|floor|table|tabletop|table top|surface|bare floor}", "{off|from|off of} the {ground|floor|table|tabletop|table top|surface}", "{directly|right|sitting|standing|lying|placed} on the {ground|floor|table}"]
  loose: ["by itself", "on its own", "alone", "loose", "free", "not in a stack", "not stacked", "standing alone", "all alone"]
  in_stack: ["in a {stack|tower|pile}", "part of a {stack|tower|pile}", "in one of the stacks", "stacked up"]
  empty: [empty, "with nothing in it", "without anything {in it|inside|inside it}", "that does not have anything in it", "with no objects in it", "that is empty", "which is empty", "that has nothing in it", "with nothing inside", vacant, unused]
  clear: ["with nothing on {it|top|top of it}", "that has nothing on {it|top}", "with nothing stacked on {it|top}", uncovered, "not covered", "free on top", "with its top free"]
  stacked: ["on top", "on a stack", "on top of a stack", "on a tower", "on another block", "on another one", "on top of another", "on top of something"]
  full: [full, filled, "with something in it", "that has something in it", "occupied", "loaded"]
# Verbs and polite frames of a request to pick something up (typed language; a first word is
# also matched by its lemma, so "handing me" is "hand me").
polite_verbs:
  pick: [pass, "pass me", "hand over", "give me", "hand me", "bring me", "get me", "fetch me", "grab me", reach, retrieve, snag, nab, pluck, "scoop up", "lift up", "grab hold of", "get hold of", "pick", "go {get|fetch|grab|take|pick up|bring me|get me|fetch me}", "come {get|fetch|grab|take}"]
# Wishes that name only the object: "I'd like the red cup" = pick it up.
wants: ["i {would|d|will} {like|love|take}", "i {want|need|wish for}", "i am looking for", "{may|can|could} i {have|get|please have}", "let me have", "what i want is", "i would like to have", "i want to have", "i need to have"]
# Polite and wordy frames that carry no meaning for the robot (skipped like fillers).
polite: ["{could|can|would|will} you {please|kindly|maybe|perhaps|possibly|}", "{would|do} you mind", "{would|could} you be so kind {as to|and|}", "please {could|can|would} you", "i {would|d} like you to", "i {want|need} you to", "if you {could|would|can|do not mind|please}", "{thank you|thanks}", "for me", "for us", "if possible", "when you get a chance", "real quick", "would it be possible to", "is it possible to", "do me a favour and", "do me a favor and", "be a dear and", "be a sweetheart and", "go and", "help me", "pretty please", "thx", "cheers", "you know", "actually", "basically", "i think", "i guess", "maybe", "perhaps", "over there", "for a second", "for a moment", "right away", "at once", "my friend", "buddy", "sir", "if it is {no|not too much|not any} trouble", "if that is {ok|okay|alright|fine}", "{i would|i will|i d} {appreciate it|be grateful|be glad|love it} if you {could|would|can|}", "i would appreciate it if you", "when you {can|have a moment|get a moment}", "if you have a {moment|second|minute}"]

# ---- Conversation (typed and spoken): turns that are not commands. Checked before the
# command grammar, so a greeting, a thanks or a question never opens a teaching episode.
# "<n>" is a count ("undo the last two moves"), "<x>" a description ("again with the blue block").
conversation:
  greet: [hello, hi, hey, hey there, hi there, hello there, good morning, good afternoon, good evening, greetings, howdy, hiya, yo, "hello robot", "hi robot"]
  thanks: ["{thanks|thank you|thx|cheers|ta}", "{thanks|thank you} {a lot|so much|very much|robot}", "{great|good|nice|perfect|well done|good job|nice job|awesome|cool|excellent|brilliant|lovely} {|thanks|thank you}", "that is {great|perfect|good|fine|right}", "good robot"]
  help: [help, "help me", "i need help", "{can|could} you help me", "what do i do", "how do i use you", "how does this work", "what can i say", "what can i ask", "what can i ask you", "what should i say", "instructions", "commands", "what commands do you know", "show me what you can do", "usage", "how do i talk to you"]
  abilities: ["what {can|could} you do", "what {can|could} you {actually|really} do", "how can you help {me|us|}", "what {things|tasks|jobs} can you do {for me|for us|}", "what are you good at", "what {are you able|do you know how} to do", "what do you know", "what are your {skills|abilities}", "what {tasks|skills|actions} do you know", "what have you learned", "what have you learnt", "what do you do", "what else can you do", "what is it you can do", "what all can you do", "tell me what you can do", "what are you capable of", "what tasks can you do", "list your skills", "what {kinds|kind|sorts|sort|types|type} of {things|tasks|jobs} can you do {for me|for us|}", "what can you help {me|us|} with", "how {could|can} you help {me|us|}", "what are you able to help with"]
  history: ["what {did you do|have you done|have you done so far|did you just do}", "what did you move", "{show|tell} me what you did", "what happened", "history", "show me the history", "what {moves|actions} did you make", "list your moves"]
  undo: [undo, "undo {that|it|this|the last move|the last one|your last move|the move|that move|what you did|the last step|last move}", "take that back", "revert {that|it|the last move|}", "go back", "reverse that", "put that back", "undo the last <n> {moves|steps|actions}", "undo <n> {moves|steps|actions}", "undo {everything|all of it|all moves|all your moves|all}"]
  put_back: ["put it back", "put it back where it was", "put that back where it was", "put it back where you found it", "return it", "put it where it was", "put the object back"]
  again: ["do it again", "{again|once more|one more time|repeat that|repeat|do that again|same again|do the same again}", "again with <x>", "do the same with <x>", "now {do|the same with} <x>", "{and|now} <x> too", "same with <x>", "the same for <x>", "do the same {thing|} {with|for|to} <x>"]
  other: ["{no|nope|wrong|not that one} {the|} other one", "the other one", "{no|nope|wrong|not that one} I meant the other one", "{no|nope|not that one|wrong} <x>", "{no|nope|wrong} I meant <x>", "I meant <x>", "not that one <x>", "no not that one I meant <x>"]

# Questions about the world, answered from the current perception (no motion). "<x>" and
# "<y>" are descriptions; the longest literal pattern wins across forms.
questions:
  holding: ["what is {that|this|it} in your {hand|gripper|grip}", "what {thing|object} is that in your {hand|gripper}", "{which|what} {object|thing|item} are you {holding|carrying}", "{which|what} {object|thing|item} is in your {hand|gripper}", "what {object|thing|item} is in your {hand|gripper} {right now|now|}", "what are you holding", "what {is|do you have} in your {hand|gripper|grip|claw}", "are you holding {anything|something}", "what have you got", "what do you have", "do you have anything", "is your hand empty", "what did you pick up", "what are you carrying", "is there anything in your {hand|gripper}", "are you carrying anything", "what have you got in your {hand|gripper|grip}", "is there {anything|something} in your {hand|gripper|grip}", "do you hold {anything|something}", "what is the robot {holding|carrying}", "what {object|thing|item} do you have {in your hand|in your gripper|}", "what did you {grab|take|pick up|pick}", "have you got {anything|something} in your {hand|gripper}", "is your {gripper|grip|claw} empty", "what you are {holding|carrying}", "are you holding {anything|something} {right now|now|at the moment|}"]
  holding_check: ["are you holding <x>", "do you have <x> in your hand", "are you carrying <x>", "is <x> in your {hand|gripper}", "do you have <x> {in your gripper|}", "have you got <x> in your {hand|gripper}", "is <x> what you are holding"]
  see: ["{could you|can you|would you|} {list|name|tell me} everything {you see|you can see|in front of you|}", "everything you {can see|see}", "what is on the {counter|desk|worktop|countertop|work surface}", "list {all|} {the|} {objects|things|items} {you can see|you see|in front of you|on the table|here|}", "name {everything|all the objects|all the things|all objects} {you see|you can see|in front of you|}", "{can you|could you|} describe what is {in front of you|on the table|there}", "what {objects|things} do you {see|know about}", "tell me {everything|all} you see", "what {can|do} you see", "what is {on the table|on the floor|in front of you|there|out there|around|here}", "what {objects|things|items} {are there|do you see|can you see|are on the table|are in front of you|are here}", "what is in the scene", "what is on the table", "describe the scene", "describe what you see", "list {the|all the|all} {objects|things|items}", "which objects are there", "what objects do you know about", "what do you see on the table", "what is lying around", "what {objects|things|items|stuff} {are|is|lie|are lying|are sitting|are standing} around", "what {are|is} {all|} the {objects|things|items} {here|on the table|on the floor|around|}", "what {can|do} you see {on the table|on the floor|here|there|in front of you|around}", "what you {can|} see", "{which|what} {objects|things|items} {can|do} you see", "what is there {on the table|on the floor|in front of you|here}"]
  count: ["how many <x> {are there|is there|do you see|can you see} on the {table|floor|ground|counter} {altogether|in total|in all|}", "how many <x> {do we have|have we got|have you got|do you have|are there on the table|are around}", "how many <x> does <y> {hold|contain|have|have in it}", "how many <x> are there {in|inside} <y>", "how many <x> {are there|do you see|can you see|are on the table|is there|there are|you see|can you count|do you count|are visible|in total|altogether|are here}", "how many <x>", "count the <x>", "how many <x> are <rel> <y>", "how many <x> {is there|are there} <rel> <y>", "how many <x> does <y> contain", "how many <x> does <y> have in it", "how many <x> do you see <rel> <y>", "how many <x> are there {altogether|in total|in all}", "how many <x> {do you see|can you see} {in total|altogether|in all}"]
  contents: ["what <y> {contains|holds|has in it}", "what is {in|inside} <y>", "what {is|has} been {put|placed|left} {in|into|inside} <y>", "what has <y> got {in it|inside|inside it|}", "show me what is {in|inside} <y>", "what is {kept|stored} in <y>", "what is {in|inside|inside of|within} <y>", "what {does|do} <y> {contain|hold|have in it}", "what {do you see|can you see|is there|have you got|is sitting|is lying|is kept} {in|inside} <y>", "what is {in|inside} <y> right now", "what things are in <y>", "what {objects|items|stuff} {are|is} in <y>", "tell me what is in <y>", "whats in <y>", "anything in <y>", "what is the content of <y>", "what are the contents of <y>"]
  exists_in: ["{does|do} <y> {contain|have|hold} {anything|something|stuff} {in it|inside|inside it|in there|on it|on top}", "{does|do} <y> have {anything|something} on {it|top}", "is there {anything|something|stuff|an object|a thing} {in|inside|inside of} <y>", "are there {any things|any objects|things|objects} {in|inside} <y>", "does <y> {contain|have|hold} {anything|something|stuff}", "is <y> empty", "is <y> full", "has <y> got anything in it", "is there anything on <y>", "is there something on <y>", "is anything {on|on top of} <y>", "is there {anything|something} {on top of|stacked on} <y>", "is <y> {clear|free}"]
  exists: ["is there {a|an|any|one|some} <x>", "are there {any|some|} <x>", "do you see {a|an|any|some} <x>", "can you see {a|an|any|some} <x>", "do you have {a|an|any} <x>", "is there {a|an|any} <x> {here|on the table|anywhere|around|in the scene}", "are there any <x> {here|on the table|around}", "do we have {a|an|any} <x>", "have you got {a|an|any} <x>", "is there <x>", "can you find {a|an|any} <x>", "{do|can} you see {a|an|any} <x> anywhere"]
  on_top: ["which {object|thing|block|one} is {on top of|sitting on|stacked on|resting on} <y>", "what is {on|on top of|sitting on|stacked on|resting on|lying on|standing on|above|upon} <y>", "what {is stacked|is sitting|sits|lies|rests} on <y>", "what is on the top of <y>", "what did you put on <y>", "what is on the top of the <y>", "which {object|thing|block} is on <y>", "what is {at|on} the top of <y>", "what is the top of <y>", "what is the {highest|top|topmost} {object|thing|block|one} {of|on|in} <y>"]
  under: ["what is {under|underneath|below|beneath|supporting} <y>", "what is <y> {on|on top of|sitting on|standing on|resting on|stacked on|lying on}", "what does <y> {stand|sit|rest|lie} on"]
  which_container: ["what is <x> {inside|inside of|sitting in|lying in|kept in|stored in}", "{which|what} {box|container|bowl|bucket|one} is <x> in", "{in|inside} {which|what} {box|container|bowl|bucket} is <x>", "{which|what} {box|container|bowl|bucket} {contains|holds|has} <x>", "what is <x> in", "where is <x> {in which box|which box|in which container}", "{which|what} {box|container|bowl|bucket} did you put <x> in", "{which|what} {box|container|bowl|bucket} is <x> inside", "what {holds|contains|has} <x>", "what is holding <x>", "{which|what} {box|container|bowl|bucket} has <x> in it", "<x> is in which {box|container|bowl|bucket|one}", "in what is <x>", "{which|what} {box|container|bowl|bucket} is <x> {kept|stored|sitting|lying|put} in"]
  relation: ["what is <rel> <y>", "what {objects|things|items} are <rel> <y>", "what {do you see|can you see|is there|is lying|is sitting|is standing|stands|lies|sits} <rel> <y>", "which {objects|things|ones} are <rel> <y>", "what {object|thing|item} is <rel> <y>", "anything <rel> <y>", "what else is <rel> <y>", "what is right <rel> <y>", "{which|what} {object|thing|item|one} is <rel> <y>"]
  attribute: ["would you call <x> big or small", "<x> what is it made {of|from|out of}", "<x> what {colour|color|shape|material} is it", "the {colour|color|shape|material} of <x>", "what <x> is made {of|from|out of}", "what {colour|color|shape} <x> is", "what <x> is", "what about the {colour|color|shape|material} of <x>", "tell me the {colour|color|shape|material} of <x>", "tell me what <x> is made {of|from}", "what {kind|type|sort} of shape {does|do} <x> have", "what {kind|type|sort} of shape is <x>", "{would you say|do you think|} <x> is big or small", "is <x> big or small", "how large is <x>", "what {kind|type|sort} of {colour|color} is <x>", "what {colour|color} is <x>", "what is the {colour|color} of <x>", "which {colour|color} is <x>", "what {colour|color} {does|do} <x> have", "what shape is <x>", "what is the shape of <x>", "what shape does <x> have", "what is <x> made {of|from|out of}", "what material is <x>", "what is the material of <x>", "what kind of material is <x>", "what {size|kind of size} is <x>", "how big is <x>", "what {kind|type|sort} of {object|thing} is <x>", "what is <x>", "what are <x>", "what is <x> called", "tell me the {colour|color} of <x>", "tell me what <x> is made of", "what {material|kind of material} is <x> made {of|from|out of}"]
  compare: ["{does|do} <x> {stand|look|seem|appear} <cmp> than <y>", "{does|do} <x> {stand|sit} <cmp> {to|from} <y>", "is <x> <cmp> than <y>", "are <x> <cmp> than <y>", "is <x> <cmp> <y>", "{which|what} is <cmp> <x> or <y>", "{which|what} one is <cmp> <x> or <y>", "{which|what} is <cmp> than the other <x> or <y>"]
  check: ["{does|do} <y> have <x> on {it|top|top of it}", "is there <x> on <y>", "is <x> <rel> <y>", "are <x> <rel> <y>", "does <y> contain <x>", "does <y> have <x> in it"]
  where: ["where {is|has} <x> gone", "where did <x> go", "where {has|have} <x> been {put|placed|left|moved}", "<x> where is it", "where is <x> {kept|placed|sitting|standing|lying}", "where are <x> {kept|placed}", "where is <x>", "where are <x>", "where <x> is", "where <x> are", "where can i find <x>", "where did you put <x>", "where is <x> now", "where is <x> right now", "where is <x> located", "where do you see <x>", "can you tell me where <x> is", "where would i find <x>", "where has <x> gone", "show me where <x> is", "wheres <x>"]
  between: ["what {is|sits|lies|stands|is sitting|is lying|is standing|is placed|do you see|can you see|is there} {between|in between|right between} <y> and <x>", "{which|what} {objects|things|items|ones|object|thing|item} {is|are} {between|in between} <y> and <x>", "is there {anything|something} {between|in between} <y> and <x>", "anything between <y> and <x>"]
  same: ["{does|do} <x> have the same <attr> as <y>", "{is|are} <x> {of|} the same <attr> as <y>", "{is|are} <x> and <y> {of|} the same <attr>", "{do|does} <x> and <y> have the same <attr>", "{is|are} <x> and <y> {of|in} the same <attr>"]
  abilities: ["what {can|could} you do with <x>", "can you {move|pick up|grab} things"]
# Phrases that introduce a question without changing it ("could you tell me what is ...").
question_prefixes: ["{could|can|would|will} you {please|} tell me", "{could|can|would|will} you {please|} say", "do you {happen to|} know", "i {want|would like|d like} to know", "i {wonder|am wondering|was wondering}", "tell me", "please tell me", "let me know", "quick question", "question", "so", "ok so", "okay so", "and", "also", "hey", "robot", "please", "um", "uh", "well", "then", "now", "ok", "okay", "just"]
# Relation words in questions, "<rel>" (what is to the left of the bowl?), and comparatives, "<cmp>".
# "my left" is the speaker's, who faces the robot across the table: the robot's right.
question_relations:
  left: ["to the left of", "left of", "on the left of", "to the left side of", "on the left side of", "at the left of", "{to|on|at} my right {side|} of", "my right of"]
  right: ["to the right of", "right of", "on the right of", "to the right side of", "on the right side of", "at the right of", "{to|on|at} my left {side|} of", "my left of"]
  in_front_of: ["in front of", "before", "in front", "closer to you than", "directly in front of", "right in front of", "just in front of"]
  behind: [behind, "in back of", "at the back of", "back of", "beyond", "further away than", "directly behind", "just behind", "straight behind"]
  nearest: ["closest to", "nearest to", "the closest to", "the nearest to", "closest", "nearest", "the {closest|nearest} {thing|object|one|item} to"]
  near: ["next to", beside, besides, "by", near, "close to", "near to", "nearby", "alongside", "adjacent to", "right next to", "right by", "around", "touching"]
  between: [between, "in between", "right between"]
  "on": ["on top of", "on", "sitting on", "stacked on", "resting on", "lying on", "standing on", "atop"]
  in: [in, inside, "inside of", within]
  under: [under, underneath, below, beneath]
question_attributes:
  color: [colour, color, "colour too", "color too"]
  shape: [shape, form]
  material: [material, "kind of material"]
  name: [kind, type, name, "kind of thing", "type of object"]
question_comparatives:
  bigger: [bigger, larger, "more big", greater, huger]
  smaller: [smaller, littler, tinier, "less big"]
  taller: [taller, higher]
  shorter: [shorter, lower, flatter]
  wider: [wider, broader, fatter, thicker]
  narrower: [narrower, thinner, slimmer, skinnier]
  closer_speaker: ["closer to me", "nearer to me", "nearer me", "closer me"]
  farther_speaker: ["{further|farther} from me", "{further|farther} away from me"]
  closer_robot: ["closer to you", "nearer to you", "nearer you", "closer"]
  farther_robot: ["{further|farther} from you", "{further|farther} away from you", "{further|farther} away", "{further|farther}"]
  leftward: ["more to the left", "further left", "{farther|further} to the left", "more left"]
  rightward: ["more to the right", "further right", "{farther|further} to the right", "more right"]
# Teaching words (read on the words as typed, before spelling correction): "<w>" is one new word,
# "<k>" a word the lexicon knows, "<x>" a description. "this" is the held object (or the one
# named last). property_*: a new property word, an adjective ("objects like this are wobbly",
# then "the wobbly block"); the *_more forms ("this one is wobbly too") and the checks only take
# a property word already taught, so "that is great" or "the box is empty" stay what they were.
teach_words:
  name_held: ["this is {a|an} <w>", "this is called {a|an} <w>", "this {thing|object|one} is {a|an} <w>", "this {thing|object|one} is called {a|an} <w>", "that is {a|an} <w>", "that is called {a|an} <w>", "{i|we} call this {a|an} <w>", "call this {a|an} <w>", "this is what {i|we} call {a|an} <w>", "what you are holding is {a|an} <w>", "you are holding {a|an} <w>"]
  name_ref: ["<x> is called {a|an} <w>", "call <x> {a|an} <w>", "<x> is {a|an} <w>", "<x> is named {a|an} <w>", "{i|we} call <x> {a|an} <w>", "<x> {are|is} what {i|we} call {a|an} <w>"]
  synonym: ["{a|an} <w> is {a|an} <k>", "<w> means <k>", "<w> is another word for <k>", "say <w> for <k>", "<w> is the same as <k>", "{a|an} <w> is the same as {a|an} <k>", "when i say <w> i mean <k>"]
  color_held: ["call this {colour|color} <w>", "this {colour|color} is {called|} <w>", "this is the {colour|color} <w>", "the {colour|color} of this is {called|} <w>"]
  color_ref: ["call the {colour|color} of <x> <w>", "the {colour|color} of <x> is {called|} <w>"]
  forget: ["forget the word <w>", "forget the name <w>", "forget the {property|adjective} <w>", "forget the {colour|color} <w>", "unlearn <w>", "forget what <w> means", "forget <w>"]
  query: ["what is {a|an} <w>", "what does <w> mean", "what is <w>", "what are <w>", "tell me what {a|an} <w> is", "what do you know about <w>", "{which|what} {objects|things|ones} are <w>", "which {one|thing|object} is <w>"]
  check_held: ["is this {also|too|} {a|an} <w> {too|}", "is that {also|} {a|an} <w>", "is this one {also|} {a|an} <w>"]
  check_ref: ["is <x> {also|} {a|an} <w>", "is <x> {a|an} <w> too"]
  property_held: ["{objects|things} like this {one|} are <w>", "{objects|things} like this {one|} are called <w>", "{objects|things} like {this|that|it} are <w>", "{objects|things} like what you are holding are <w>"]
  property_ref: ["{objects|things} like <x> are <w>", "{objects|things} like <x> are called <w>", "<x> {is|are} <w>"]
  property_more_held: ["{this|that} {one|thing|object|} is <w> {too|as well}", "{this|that} {one|thing|object|} is also <w>", "{this|that} {one|} is <w>"]
  property_more_ref: ["<x> {is|are} <w> {too|as well}", "<x> {is|are} also <w>"]
  check_property_held: ["is {this|that} {one|thing|object|} <w>", "is {this|that} {one|} <w> too", "is {this|that} {one|} also <w>", "is what you are holding <w>"]
  check_property_ref: ["{is|are} <x> <w>", "{is|are} <x> <w> too", "{is|are} <x> also <w>"]
