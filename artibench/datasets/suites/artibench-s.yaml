# ArtiBench-S: the compact standard subset of ArtiBench (paper-summary.md, "ArtiBench").
# train 9 tasks / 12 variations; short-horizon test 16 tasks / 22 variations
# (L0 12, L1 3, L2 4, L3 3); long-horizon test (L4) 8 tasks / 14 variations.
#
# Every asset is procedural: `asset` names a builder in artibench/envs/assets and `params` are its
# arguments. Parts name the joint they move; drawers are numbered from the top.
# Vocabulary of the offline task reasoner (artibench/agent/reasoner.py): a category's `nouns`
# (default: its id), an instance's `words` (what tells it from others of its category) and a
# part's `words` (besides its id).
suite: artibench-s
version: 1

placements:
  # train and L0 test episodes differ in where the object stands and how it is turned
  train: {xy: [0.04, 0.08], yaw_deg: 10, distractors: 0}
  novel: {xy: [0.06, 0.12], yaw_deg: 20, distractors: 2}

categories:
  - {id: drawer_cabinet, asset: drawer_cabinet, articulation: prismatic, domain: storage, nouns: [cabinet, drawer]}
  - {id: oven, asset: hinged_box, articulation: revolute, domain: kitchen}
  - {id: box, asset: hinged_box, articulation: revolute, domain: storage}
  - {id: laptop, asset: hinged_box, articulation: revolute, domain: office}
  - {id: microwave, asset: hinged_box, articulation: revolute, domain: kitchen}
  - {id: fridge, asset: hinged_box, articulation: revolute, domain: kitchen}
  - {id: door_cabinet, asset: hinged_box, articulation: revolute, domain: storage, nouns: [cabinet]}
  - {id: trashcan, asset: hinged_box, articulation: revolute, domain: storage, nouns: [trash can]}
  - {id: toilet, asset: hinged_box, articulation: revolute, domain: storage}
  - {id: toolbox, asset: hinged_box, articulation: revolute, domain: tool}
  - {id: bin, asset: hinged_box, articulation: revolute, domain: storage}
  - {id: trash, asset: rigid_item, articulation: none, domain: storage}
  - {id: food, asset: rigid_item, articulation: none, domain: kitchen}
  - {id: stationery, asset: rigid_item, articulation: none, domain: office}
  - {id: tool, asset: rigid_item, articulation: none, domain: tool}
  - {id: toy, asset: rigid_item, articulation: none, domain: storage}

instances:
  # --- drawer cabinets (prismatic)
  - id: drawer
    category: drawer_cabinet
    params: {n_drawers: 3, width: 0.50, depth: 0.40, drawer_height: 0.13, handle_shape: bar, handle_length: 0.12}
    parts: &three_drawers
      - {id: top, joint: drawer_0_joint, articulation: prismatic, axis: [1, 0, 0]}
      - {id: middle, joint: drawer_1_joint, articulation: prismatic, axis: [1, 0, 0]}
      - {id: bottom, joint: drawer_2_joint, articulation: prismatic, axis: [1, 0, 0], words: [lowest]}
  - id: drawer2
    category: drawer_cabinet
    words: [grey]
    params: {n_drawers: 3, width: 0.60, depth: 0.38, drawer_height: 0.14, handle_shape: bar, handle_length: 0.16,
             body_color: [0.35, 0.40, 0.45, 1.0], drawer_color: [0.90, 0.90, 0.92, 1.0]}
    parts: *three_drawers
  - id: drawer_small
    category: drawer_cabinet
    words: [small]
    params: {n_drawers: 3, width: 0.36, depth: 0.30, drawer_height: 0.10, joint_limit: 0.22, handle_shape: knob,
             handle_length: 0.04}
    parts: *three_drawers
  - id: drawer_long
    category: drawer_cabinet
    words: [long, wide]
    params: {n_drawers: 3, width: 0.80, depth: 0.42, drawer_height: 0.13, handle_shape: bar, handle_length: 0.24}
    parts: *three_drawers
  - id: drawer4
    category: drawer_cabinet
    params: {n_drawers: 4, width: 0.50, depth: 0.40, drawer_height: 0.11}
    parts:
      - {id: top, joint: drawer_0_joint, articulation: prismatic, axis: [1, 0, 0]}
      - {id: upper_middle, joint: drawer_1_joint, articulation: prismatic, axis: [1, 0, 0]}
      - {id: lower_middle, joint: drawer_2_joint, articulation: prismatic, axis: [1, 0, 0]}
      - {id: bottom, joint: drawer_3_joint, articulation: prismatic, axis: [1, 0, 0], words: [lowest]}
  # --- hinged objects (revolute); hinge: where the axis lies on the opening
  - id: oven3
    category: oven
    params: {size: [0.55, 0.55, 0.50], hinge: bottom, limit_deg: 90, handle_shape: bar}
    parts: [{id: door, joint: door_joint, articulation: revolute, axis: [0, 1, 0]}]
  - id: box
    category: box
    params: {size: [0.35, 0.45, 0.22], hinge: back_top, limit_deg: 110, handle_shape: knob}
    parts: [{id: lid, joint: lid_joint, articulation: revolute, axis: [0, 1, 0]}]
  - id: laptop
    category: laptop
    params: {size: [0.24, 0.34, 0.02], hinge: back_top, limit_deg: 120, lid_thickness: 0.01}
    parts: [{id: lid, joint: lid_joint, articulation: revolute, axis: [0, 1, 0]}]
  - id: microwave
    category: microwave
    params: {size: [0.38, 0.50, 0.30], hinge: left, limit_deg: 100, handle_shape: bar}
    parts: [{id: door, joint: door_joint, articulation: revolute, axis: [0, 0, 1]}]
  - id: microwave2
    category: microwave
    words: [large, big]
    params: {size: [0.42, 0.58, 0.34], hinge: left, limit_deg: 100, handle_shape: knob}
    parts: [{id: door, joint: door_joint, articulation: revolute, axis: [0, 0, 1]}]
  - id: fridge
    category: fridge
    params: {size: [0.55, 0.60, 1.20], hinge: right, limit_deg: 110, handle_shape: bar}
    parts: [{id: door, joint: door_joint, articulation: revolute, axis: [0, 0, 1]}]
  - id: cabinet2
    category: door_cabinet
    params: {size: [0.40, 0.50, 0.70], hinge: left, limit_deg: 110, handle_shape: bar}
    parts: [{id: door, joint: door_joint, articulation: revolute, axis: [0, 0, 1]}]
  - id: cabinet5
    category: door_cabinet
    words: [tall]
    params: {size: [0.45, 0.70, 0.85], hinge: right, limit_deg: 110, handle_shape: knob}
    parts: [{id: door, joint: door_joint, articulation: revolute, axis: [0, 0, 1]}]
  - id: trashcan
    category: trashcan
    params: {size: [0.30, 0.30, 0.45], hinge: back_top, limit_deg: 100, handle_shape: knob}
    parts: [{id: lid, joint: lid_joint, articulation: revolute, axis: [0, 1, 0]}]
  - id: toilet
    category: toilet
    params: {size: [0.55, 0.40, 0.42], hinge: back_top, limit_deg: 100, seat: true}
    parts:
      - {id: lid, joint: lid_joint, articulation: revolute, axis: [0, 1, 0]}
      - {id: seat, joint: seat_joint, articulation: revolute, axis: [0, 1, 0]}
  - id: toolbox
    category: toolbox
    params: {size: [0.40, 0.25, 0.20], hinge: back_top, limit_deg: 110, handle_shape: knob}
    parts: [{id: lid, joint: lid_joint, articulation: revolute, axis: [0, 1, 0]}]
  - id: bin
    category: bin
    params: {size: [0.32, 0.32, 0.40], hinge: back_top, limit_deg: 100, handle_shape: knob}
    parts: [{id: lid, joint: lid_joint, articulation: revolute, axis: [0, 1, 0]}]
  # --- rigid items for the long-horizon tasks (graspable shapes: width under the Panda's 8 cm)
  - {id: paper_ball, category: trash, params: {shape: sphere, size: [0.03]}, parts: []}
  - {id: can, category: trash, params: {shape: cylinder, size: [0.03, 0.10]}, parts: []}
  - {id: bread, category: food, params: {shape: box, size: [0.10, 0.05, 0.04]}, parts: []}
  - {id: apple, category: food, params: {shape: sphere, size: [0.035]}, parts: []}
  - {id: pen, category: stationery, params: {shape: cylinder, size: [0.008, 0.14]}, parts: []}
  - {id: eraser, category: stationery, params: {shape: box, size: [0.06, 0.03, 0.02]}, parts: []}
  - {id: notebook, category: stationery, params: {shape: box, size: [0.15, 0.06, 0.02]}, parts: []}
  - {id: wrench, category: tool, params: {shape: box, size: [0.16, 0.03, 0.015]}, parts: []}
  - {id: toy_block, category: toy, params: {shape: box, size: [0.05, 0.05, 0.05]}, parts: []}

tasks:
  # --- short horizon: one primitive on one part
  - {id: open_drawer, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: open_drawer2, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: open_oven, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: open_box, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: close_drawer, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: close_laptop, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: close_microwave, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: close_fridge, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: close_cabinet2, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: open_drawer_small, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: open_drawer_long, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: close_cabinet5, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: close_microwave2, horizon: short, steps: [{primitive: close, target: articulated}]}
  - {id: open_trashcan, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: open_toilet, horizon: short, steps: [{primitive: open, target: articulated}]}
  - {id: close_toilet, horizon: short, steps: [{primitive: close, target: articulated}]}
  # --- long horizon (L4): chains of primitives, rigid + articulated
  - id: bin_dispose_trash
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated}]
  - id: oven_place_food
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated}]
  - id: drawer_store_stationery
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated}]
  - id: toolbox_store_tools
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated}]
  - id: box_store_toy
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated},
            {primitive: close, target: articulated}]
  - id: microwave_heat_food
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated},
            {primitive: close, target: articulated}]
  - id: cabinet_store_can
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated},
            {primitive: close, target: articulated}]
  - id: drawer_tidy_and_close
    horizon: long
    steps: [{primitive: open, target: articulated}, {primitive: pick, target: item}, {primitive: place, target: articulated},
            {primitive: close, target: articulated}]

variations:
  # ================================================================ train (12)
  - {id: open_drawer/drawer/top, task: open_drawer, instance: drawer, part: top, split: train,
     instructions: [open the top drawer, pull the top drawer open, slide out the top drawer]}
  - {id: open_drawer/drawer/bottom, task: open_drawer, instance: drawer, part: bottom, split: train,
     instructions: [open the bottom drawer, pull the bottom drawer open, slide out the lowest drawer]}
  - {id: open_drawer2/drawer2/top, task: open_drawer2, instance: drawer2, part: top, split: train,
     instructions: [open the top drawer of the grey cabinet, pull out the grey cabinet's top drawer]}
  - {id: open_drawer2/drawer2/bottom, task: open_drawer2, instance: drawer2, part: bottom, split: train,
     instructions: [open the bottom drawer of the grey cabinet, pull out the grey cabinet's bottom drawer]}
  - {id: open_oven/oven3/door, task: open_oven, instance: oven3, part: door, split: train,
     instructions: [open the oven, pull the oven door down, open the oven door]}
  - {id: open_box/box/lid, task: open_box, instance: box, part: lid, split: train,
     instructions: [open the box, lift the lid of the box, flip the box lid open]}
  - {id: close_drawer/drawer/top, task: close_drawer, instance: drawer, part: top, split: train,
     instructions: [close the top drawer, push the top drawer shut, slide the top drawer in]}
  - {id: close_drawer/drawer/bottom, task: close_drawer, instance: drawer, part: bottom, split: train,
     instructions: [close the bottom drawer, push the bottom drawer shut, slide the lowest drawer in]}
  - {id: close_laptop/laptop/lid, task: close_laptop, instance: laptop, part: lid, split: train,
     instructions: [close the laptop, fold the laptop lid down, shut the laptop]}
  - {id: close_microwave/microwave/door, task: close_microwave, instance: microwave, part: door, split: train,
     instructions: [close the microwave, shut the microwave door, push the microwave door closed]}
  - {id: close_fridge/fridge/door, task: close_fridge, instance: fridge, part: door, split: train,
     instructions: [close the fridge, shut the fridge door, swing the fridge door closed]}
  - {id: close_cabinet2/cabinet2/door, task: close_cabinet2, instance: cabinet2, part: door, split: train,
     instructions: [close the cabinet, shut the cabinet door, swing the cabinet door closed]}

  # ================================================================ short-horizon test
  # --- L0 (12): the training variations under novel placements, from disjoint seeds
  - {id: open_drawer/drawer/top@L0, base: open_drawer/drawer/top, split: test, level: L0}
  - {id: open_drawer/drawer/bottom@L0, base: open_drawer/drawer/bottom, split: test, level: L0}
  - {id: open_drawer2/drawer2/top@L0, base: open_drawer2/drawer2/top, split: test, level: L0}
  - {id: open_drawer2/drawer2/bottom@L0, base: open_drawer2/drawer2/bottom, split: test, level: L0}
  - {id: open_oven/oven3/door@L0, base: open_oven/oven3/door, split: test, level: L0}
  - {id: open_box/box/lid@L0, base: open_box/box/lid, split: test, level: L0}
  - {id: close_drawer/drawer/top@L0, base: close_drawer/drawer/top, split: test, level: L0}
  - {id: close_drawer/drawer/bottom@L0, base: close_drawer/drawer/bottom, split: test, level: L0}
  - {id: close_laptop/laptop/lid@L0, base: close_laptop/laptop/lid, split: test, level: L0}
  - {id: close_microwave/microwave/door@L0, base: close_microwave/microwave/door, split: test, level: L0}
  - {id: close_fridge/fridge/door@L0, base: close_fridge/fridge/door, split: test, level: L0}
  - {id: close_cabinet2/cabinet2/door@L0, base: close_cabinet2/cabinet2/door, split: test, level: L0}
  # --- L1 (3): a part never used in training, on a training instance
  - {id: open_drawer/drawer/middle, task: open_drawer, instance: drawer, part: middle, split: test, level: L1,
     instructions: [open the middle drawer, pull the middle drawer open]}
  - {id: open_drawer2/drawer2/middle, task: open_drawer2, instance: drawer2, part: middle, split: test, level: L1,
     instructions: [open the middle drawer of the grey cabinet, pull out the grey cabinet's middle drawer]}
  - {id: close_drawer/drawer/middle, task: close_drawer, instance: drawer, part: middle, split: test, level: L1,
     instructions: [close the middle drawer, push the middle drawer shut]}
  # --- L2 (4): an instance never used in training, of a training category
  - {id: open_drawer_small/drawer_small/top, task: open_drawer_small, instance: drawer_small, part: top, split: test,
     level: L2, instructions: [open the top drawer of the small cabinet, pull the small top drawer open]}
  - {id: open_drawer_long/drawer_long/top, task: open_drawer_long, instance: drawer_long, part: top, split: test,
     level: L2, instructions: [open the top drawer of the long cabinet, pull the wide top drawer open]}
  - {id: close_cabinet5/cabinet5/door, task: close_cabinet5, instance: cabinet5, part: door, split: test, level: L2,
     instructions: [close the tall cabinet, shut the tall cabinet's door]}
  - {id: close_microwave2/microwave2/door, task: close_microwave2, instance: microwave2, part: door, split: test,
     level: L2, instructions: [close the large microwave, shut the big microwave's door]}
  # --- L3 (3): a category never used in training
  - {id: open_trashcan/trashcan/lid, task: open_trashcan, instance: trashcan, part: lid, split: test, level: L3,
     instructions: [open the trash can, lift the trash can lid]}
  - {id: open_toilet/toilet/lid, task: open_toilet, instance: toilet, part: lid, split: test, level: L3,
     instructions: [open the toilet lid, lift the toilet lid]}
  - {id: close_toilet/toilet/seat, task: close_toilet, instance: toilet, part: seat, split: test, level: L3,
     instructions: [put the toilet seat down, close the toilet seat]}

  # ================================================================ long-horizon test (L4, 14)
  - {id: bin_dispose_trash/bin/paper_ball, task: bin_dispose_trash, instance: bin, part: lid, items: [paper_ball],
     split: test, level: L4, instructions: [throw the paper ball in the bin, dispose of the paper ball in the bin]}
  - {id: bin_dispose_trash/bin/can, task: bin_dispose_trash, instance: bin, part: lid, items: [can],
     split: test, level: L4, instructions: [throw the can in the bin, dispose of the can in the bin]}
  - {id: oven_place_food/oven3/bread, task: oven_place_food, instance: oven3, part: door, items: [bread],
     split: test, level: L4, instructions: [put the bread in the oven, place the bread inside the oven]}
  - {id: oven_place_food/oven3/apple, task: oven_place_food, instance: oven3, part: door, items: [apple],
     split: test, level: L4, instructions: [put the apple in the oven, place the apple inside the oven]}
  - {id: drawer_store_stationery/drawer/top/pen, task: drawer_store_stationery, instance: drawer, part: top,
     items: [pen], split: test, level: L4, instructions: [put the pen in the top drawer, store the pen in the top drawer]}
  - {id: drawer_store_stationery/drawer/middle/eraser, task: drawer_store_stationery, instance: drawer, part: middle,
     items: [eraser], split: test, level: L4, instructions: [put the eraser in the middle drawer]}
  - {id: drawer_store_stationery/drawer2/top/notebook, task: drawer_store_stationery, instance: drawer2, part: top,
     items: [notebook], split: test, level: L4, instructions: [put the notebook in the grey cabinet's top drawer]}
  - {id: toolbox_store_tools/toolbox/wrench, task: toolbox_store_tools, instance: toolbox, part: lid, items: [wrench],
     split: test, level: L4, instructions: [put the wrench in the toolbox, store the wrench in the toolbox]}
  - {id: box_store_toy/box/toy_block, task: box_store_toy, instance: box, part: lid, items: [toy_block],
     split: test, level: L4, instructions: [put the toy block in the box and close it]}
  - {id: box_store_toy/box/apple, task: box_store_toy, instance: box, part: lid, items: [apple],
     split: test, level: L4, instructions: [put the apple in the box and close it]}
  - {id: microwave_heat_food/microwave/bread, task: microwave_heat_food, instance: microwave, part: door,
     items: [bread], split: test, level: L4, instructions: [put the bread in the microwave and close it]}
  - {id: microwave_heat_food/microwave/apple, task: microwave_heat_food, instance: microwave, part: door,
     items: [apple], split: test, level: L4, instructions: [put the apple in the microwave and close it]}
  - {id: cabinet_store_can/cabinet2/can, task: cabinet_store_can, instance: cabinet2, part: door, items: [can],
     split: test, level: L4, instructions: [put the can in the cabinet and close the door]}
  - {id: drawer_tidy_and_close/drawer/bottom/eraser, task: drawer_tidy_and_close, instance: drawer, part: bottom,
     items: [eraser], split: test, level: L4, instructions: [put the eraser in the bottom drawer and close it]}
