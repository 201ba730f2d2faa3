# The offline task reasoner's English, beside the suite's own vocabulary (datasets/suites/*.yaml:
# category nouns, instance and part words). Everything here is data: a new synonym or verb is a line
# in this file, not code. Keys are the suite's ids; a phrase may be several words. An entry that
# names something the scene does not hold is never used to ground, so a synonym shared by two
# categories (a "garbage can" is a trash can or a bin) is only ever matched against the one there.

# what instructions call each category, besides the suite's nouns
categories:
  drawer_cabinet: [dresser, chest of drawers, drawer unit, drawer cabinet, filing cabinet, nightstand]
  oven: [stove oven, baking oven]
  box: [storage box, chest, crate, trunk]
  laptop: [laptop computer, computer, notebook computer]
  microwave: [microwave oven]
  fridge: [refrigerator, icebox]
  door_cabinet: [cupboard, wardrobe, closet, locker]
  trashcan: [garbage, garbage can, garbage bin, rubbish bin, waste bin, wastebasket, waste basket, dustbin, trash bin,
             trashcan, pedal bin]
  toilet: [loo, lavatory, wc, commode]
  toolbox: [tool box, tool chest, tool case, tool kit, toolkit]
  bin: [garbage, garbage can, garbage bin, rubbish bin, waste bin, wastebasket, dustbin, trash bin, trash can, trashcan]

# what instructions call each part, besides its id and the suite's words
parts:
  door: [front, hatch]
  lid: [cover, flap, top lid, screen]
  seat: [toilet seat, ring, seat ring]
  top: [topmost, uppermost, highest, top most, very top]
  bottom: [bottommost, lowermost, lowest, bottom most, very bottom]
  middle: [centre, center, central, midmost]

# what instructions call each rigid item, besides its id
items:
  paper_ball: [paper, crumpled paper, ball of paper, paper wad, wad of paper, scrap of paper, scrunched paper]
  can: [tin, soda can, drink can, tin can, empty can, soda]
  bread: [loaf, bun, bread roll, slice of bread, piece of bread]
  apple: [fruit, red apple, green apple]
  pen: [ballpoint, ballpoint pen, biro, marker]
  eraser: [rubber, rubber eraser]
  notebook: [notepad, note book, exercise book, jotter, pad]
  wrench: [spanner, adjustable wrench, adjustable spanner]
  toy_block: [block, toy, cube, building block, toy cube, wooden block]

# verbs, by what they ask for. Phrases match as whole words after lemmatisation (simplemma), so
# "opened", "opening" and "opens" are "open". `open` and `close` decide; `pull` and `push` words
# decide only where neither is said ("pull the drawer shut" closes it). `up` and `down` are
# resolved by the part's hinge: a lid opens up, an oven door down; a side door or a drawer has no
# up or down, and an instruction that asks for one is refused.
verbs:
  open: [open, pull out, slide out, draw out, pull open, swing open, flip open, unlatch, uncover, take off,
         unclose]
  close: [close, closed, closing, shut, push in, slide in, push shut, push closed, swing shut, swing closed, slam,
          snap shut, seal, latch]
  pull: [pull, out, 'off', draw, flip, yank, tug]
  push: [push, in, back, fold, press, nudge]
  up: [lift, raise, flip up, tip up, lift up, raise up, prop up, put up, pop up, pull up, push up]
  down: [lower, drop, put down, flip down, fold down, tip down, bring down, drop down, let down, pull down, push down]
  # a bare "up" or "down" decides only where no other verb does: "close it up" closes, "pull the oven
  # door down" opens it
  up_particle: [up]
  down_particle: [down]
  # carrying an item into a receptacle (the part it goes through is opened first)
  put: [put, go, place, store, throw, dispose, drop, stow, pop, stick, toss, chuck, keep, transfer, insert,
        load, deposit, tuck, slip, set, hide, pack, file, stash, tidy, tidy away, discard, get rid, throw away, put away]
  # a purpose that carrying the item into the receptacle serves ("heat the bread in the microwave")
  put_for: [heat, warm, warm up, heat up, reheat, cook, bake, chill, cool, refrigerate]
  # carrying where an item is named, else a part's motion told by the other words ("slide the bread
  # into the oven", "slide the drawer back")
  move: [move, slide]
  # verbs that need no receptacle named: the scene's bin or trash can is the one meant
  dispose: [throw away, throw out, dispose, discard, get rid, chuck away, toss away, trash, away]

# words inside a clause that make it what not to do: its part is left as it is, and excluded from the
# rest of the instruction ("leave the middle drawer alone and open the top one")
negations: [not, never, leave alone, leave as it is, leave be, no need to, avoid]

# words that join two clauses and make the second what not to do ("open a drawer but not the top one")
exclusions: [but not, and not, except, except for, instead of, other than, rather than, apart from, but leave,
             without]

# a clause that says why, and asks for no motion of its own ("… to warm it up", "… so it stays fresh");
# "to" starts one only before a verb-like word, not before "the", "it", …
purposes: [to, so that, so, in order to, so as to]

# words that join clauses in order, and those that put the clause after them first
sequence: [then, and then, after that, afterwards, afterward, later, finally, and, also, before, but,
           once done, and also, then also, followed by, and after that, once that is done, when done]
reversed: [after, once]

# words that carry nothing for the plan
fillers: [please, kindly, in place, into place, out of the way, if you don't mind, if you would, if you could, if you please, if possible, be so kind as to, be kind enough to, be so good as to, could you, can you, would you,
          will you, i want you to, i need you to,
          i would like you to, i'd like you to, go ahead and, try to, just, now, carefully, gently, quickly,
          slowly, for me, again, all the way, fully, completely, robot, hey, ok, okay, thanks, thank you]

# how an open or a closed part is referred to ("the drawer that is open", "whichever door is shut")
states:
  open: [open, opened, ajar, pulled out, sticking out, not closed, not shut]
  closed: [closed, shut, pushed in, not open]

# ordinal words ("2nd" reads as "second"; `inflect` would build these, at 1.9 s of import)
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7, eighth: 8, ninth: 9, tenth: 10}

# words simplemma would turn into another word that matters here ("lower" into "low")
keep: [i, lower, lowest, lowermost, upper, uppermost, closed, left, right, shut, bottommost, topmost, toast]

# a spelling or a form read as the suite's own word, before lemmatising ("gray" is the suite's "grey")
variants: {gray: grey, bigger: big, larger: large, smaller: small, taller: tall, longer: long}
