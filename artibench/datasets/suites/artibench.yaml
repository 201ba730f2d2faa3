# ArtiBench: the paper-scale suite, written by scripts/make_artibench_suite.py from
# artibench-s.yaml and the script's tables; edit those, not this file.
suite: artibench
version: 1
placements:
  train:
    xy:
    - 0.04
    - 0.08
    yaw_deg: 10
    distractors: 0
  novel:
    xy:
    - 0.06
    - 0.12
    yaw_deg: 20
    distractors: 2
categories:
- id: drawer_cabinet
  asset: drawer_cabinet
  articulation: prismatic
  domain: storage
  nouns:
  - cabinet
  - drawer
- id: oven
  asset: hinged_box
  articulation: revolute
  domain: kitchen
- id: box
  asset: hinged_box
  articulation: revolute
  domain: storage
- id: laptop
  asset: hinged_box
  articulation: revolute
  domain: office
- id: microwave
  asset: hinged_box
  articulation: revolute
  domain: kitchen
- id: fridge
  asset: hinged_box
  articulation: revolute
  domain: kitchen
- id: door_cabinet
  asset: hinged_box
  articulation: revolute
  domain: storage
  nouns:
  - cabinet
- id: trashcan
  asset: hinged_box
  articulation: revolute
  domain: storage
  nouns:
  - trash can
- id: toilet
  asset: hinged_box
  articulation: revolute
  domain: storage
- id: toolbox
  asset: hinged_box
  articulation: revolute
  domain: tool
- id: bin
  asset: hinged_box
  articulation: revolute
  domain: storage
- id: trash
  asset: rigid_item
  articulation: none
  domain: storage
- id: food
  asset: rigid_item
  articulation: none
  domain: kitchen
- id: stationery
  asset: rigid_item
  articulation: none
  domain: office
- id: tool
  asset: rigid_item
  articulation: none
  domain: tool
- id: toy
  asset: rigid_item
  articulation: none
  domain: storage
- id: filing_cabinet
  asset: filing_cabinet
  articulation: prismatic
  domain: office
  nouns:
  - filing cabinet
  - cabinet
  - drawer
- id: tool_chest
  asset: tool_chest
  articulation: prismatic
  domain: tool
  nouns:
  - tool chest
  - chest
  - drawer
- id: kitchen_drawers
  asset: kitchen_drawers
  articulation: prismatic
  domain: kitchen
  nouns:
  - drawer unit
  - kitchen unit
  - drawer
- id: dishwasher
  asset: dishwasher
  articulation: revolute
  domain: kitchen
  nouns:
  - dishwasher
- id: washing_machine
  asset: washing_machine
  articulation: revolute
  domain: kitchen
  nouns:
  - washing machine
  - washer
- id: wardrobe
  asset: wardrobe
  articulation: revolute
  domain: storage
  nouns:
  - wardrobe
  - closet
- id: wall_cabinet
  asset: wall_cabinet
  articulation: revolute
  domain: kitchen
  nouns:
  - wall cabinet
  - cupboard
- id: bread_box
  asset: bread_box
  articulation: revolute
  domain: kitchen
  nouns:
  - bread box
  - bread bin
- id: storage_bench
  asset: storage_bench
  articulation: revolute
  domain: storage
  nouns:
  - storage bench
  - bench
- id: printer
  asset: printer
  articulation: revolute
  domain: office
  nouns:
  - printer
- id: chest
  asset: chest
  articulation: revolute
  domain: storage
  nouns:
  - chest
  - trunk
- id: desk_pedestal
  asset: desk_pedestal
  articulation: prismatic
  domain: office
  nouns:
  - desk
  - pedestal
  - drawer
- id: organizer
  asset: organizer
  articulation: prismatic
  domain: office
  nouns:
  - organizer
  - organiser
  - drawer
- id: parts_cabinet
  asset: parts_cabinet
  articulation: prismatic
  domain: tool
  nouns:
  - parts cabinet
  - cabinet
  - drawer
- id: dresser
  asset: dresser
  articulation: prismatic
  domain: storage
  nouns:
  - dresser
  - chest of drawers
  - drawer
- id: toaster_oven
  asset: toaster_oven
  articulation: revolute
  domain: kitchen
  nouns:
  - toaster oven
  - toaster
- id: kettle
  asset: kettle
  articulation: revolute
  domain: kitchen
  nouns:
  - kettle
- id: safe
  asset: safe
  articulation: revolute
  domain: storage
  nouns:
  - safe
- id: suitcase
  asset: suitcase
  articulation: revolute
  domain: storage
  nouns:
  - suitcase
  - case
- id: cooler
  asset: cooler
  articulation: revolute
  domain: storage
  nouns:
  - cooler
  - cool box
- id: mailbox
  asset: mailbox
  articulation: revolute
  domain: storage
  nouns:
  - mailbox
  - letter box
- id: tool_cabinet
  asset: tool_cabinet
  articulation: revolute
  domain: tool
  nouns:
  - tool cabinet
  - cabinet
instances:
- id: drawer
  category: drawer_cabinet
  params:
    n_drawers: 3
    width: 0.5
    depth: 0.4
    drawer_height: 0.13
    handle_shape: bar
    handle_length: 0.12
  parts: &id001
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
    words:
    - lowest
- id: drawer2
  category: drawer_cabinet
  words:
  - grey
  params:
    n_drawers: 3
    width: 0.6
    depth: 0.38
    drawer_height: 0.14
    handle_shape: bar
    handle_length: 0.16
    body_color:
    - 0.35
    - 0.4
    - 0.45
    - 1.0
    drawer_color:
    - 0.9
    - 0.9
    - 0.92
    - 1.0
  parts: *id001
- id: drawer_small
  category: drawer_cabinet
  words:
  - small
  params:
    n_drawers: 3
    width: 0.36
    depth: 0.3
    drawer_height: 0.1
    joint_limit: 0.22
    handle_shape: knob
    handle_length: 0.04
  parts: *id001
- id: drawer_long
  category: drawer_cabinet
  words:
  - long
  - wide
  params:
    n_drawers: 3
    width: 0.8
    depth: 0.42
    drawer_height: 0.13
    handle_shape: bar
    handle_length: 0.24
  parts: *id001
- id: drawer4
  category: drawer_cabinet
  params:
    n_drawers: 4
    width: 0.5
    depth: 0.4
    drawer_height: 0.11
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
    words:
    - lowest
- id: oven3
  category: oven
  params:
    size:
    - 0.55
    - 0.55
    - 0.5
    hinge: bottom
    limit_deg: 90
    handle_shape: bar
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: box
  category: box
  params:
    size:
    - 0.35
    - 0.45
    - 0.22
    hinge: back_top
    limit_deg: 110
    handle_shape: knob
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: laptop
  category: laptop
  params:
    size:
    - 0.24
    - 0.34
    - 0.02
    hinge: back_top
    limit_deg: 120
    lid_thickness: 0.01
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: microwave
  category: microwave
  params:
    size:
    - 0.38
    - 0.5
    - 0.3
    hinge: left
    limit_deg: 100
    handle_shape: bar
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: microwave2
  category: microwave
  words:
  - large
  - big
  params:
    size:
    - 0.42
    - 0.58
    - 0.34
    hinge: left
    limit_deg: 100
    handle_shape: knob
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: fridge
  category: fridge
  params:
    size:
    - 0.55
    - 0.6
    - 1.2
    hinge: right
    limit_deg: 110
    handle_shape: bar
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: cabinet2
  category: door_cabinet
  params:
    size:
    - 0.4
    - 0.5
    - 0.7
    hinge: left
    limit_deg: 110
    handle_shape: bar
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: cabinet5
  category: door_cabinet
  words:
  - tall
  params:
    size:
    - 0.45
    - 0.7
    - 0.85
    hinge: right
    limit_deg: 110
    handle_shape: knob
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: trashcan
  category: trashcan
  params:
    size:
    - 0.3
    - 0.3
    - 0.45
    hinge: back_top
    limit_deg: 100
    handle_shape: knob
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: toilet
  category: toilet
  params:
    size:
    - 0.55
    - 0.4
    - 0.42
    hinge: back_top
    limit_deg: 100
    seat: true
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
  - id: seat
    joint: seat_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: toolbox
  category: toolbox
  params:
    size:
    - 0.4
    - 0.25
    - 0.2
    hinge: back_top
    limit_deg: 110
    handle_shape: knob
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: bin
  category: bin
  params:
    size:
    - 0.32
    - 0.32
    - 0.4
    hinge: back_top
    limit_deg: 100
    handle_shape: knob
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: paper_ball
  category: trash
  params:
    shape: sphere
    size:
    - 0.03
  parts: []
- id: can
  category: trash
  params:
    shape: cylinder
    size:
    - 0.03
    - 0.1
  parts: []
- id: bread
  category: food
  params:
    shape: box
    size:
    - 0.1
    - 0.05
    - 0.04
  parts: []
- id: apple
  category: food
  params:
    shape: sphere
    size:
    - 0.035
  parts: []
- id: pen
  category: stationery
  params:
    shape: cylinder
    size:
    - 0.008
    - 0.14
  parts: []
- id: eraser
  category: stationery
  params:
    shape: box
    size:
    - 0.06
    - 0.03
    - 0.02
  parts: []
- id: notebook
  category: stationery
  params:
    shape: box
    size:
    - 0.15
    - 0.06
    - 0.02
  parts: []
- id: wrench
  category: tool
  params:
    shape: box
    size:
    - 0.16
    - 0.03
    - 0.015
  parts: []
- id: toy_block
  category: toy
  params:
    shape: box
    size:
    - 0.05
    - 0.05
    - 0.05
  parts: []
- id: filing_cabinet
  category: filing_cabinet
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: filing_cabinet_lateral
  category: filing_cabinet
  words:
  - wide
  params:
    n_drawers: 2
    width: 0.6
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: filing_cabinet_short
  category: filing_cabinet
  words:
  - short
  params:
    n_drawers: 2
    drawer_height: 0.16
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: filing_cabinet_blue
  category: filing_cabinet
  words:
  - blue
  params:
    color:
    - 0.25
    - 0.35
    - 0.55
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: filing_cabinet_tall
  category: filing_cabinet
  words:
  - tall
  params:
    n_drawers: 4
    drawer_height: 0.13
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: tool_chest
  category: tool_chest
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: tool_chest_narrow
  category: tool_chest
  words:
  - narrow
  params:
    width: 0.46
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: tool_chest_black
  category: tool_chest
  words:
  - black
  params:
    n_drawers: 3
    color:
    - 0.12
    - 0.12
    - 0.13
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: tool_chest_wide
  category: tool_chest
  words:
  - wide
  params:
    width: 0.76
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: kitchen_drawers
  category: kitchen_drawers
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: kitchen_drawers_oak
  category: kitchen_drawers
  words:
  - oak
  params:
    width: 0.5
    color:
    - 0.62
    - 0.47
    - 0.3
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: kitchen_drawers_deep
  category: kitchen_drawers
  words:
  - deep
  params:
    n_drawers: 2
    drawer_height: 0.16
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: kitchen_drawers_white
  category: kitchen_drawers
  words:
  - white
  params:
    color:
    - 0.96
    - 0.96
    - 0.96
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: dishwasher
  category: dishwasher
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: dishwasher_slim
  category: dishwasher
  words:
  - slim
  params:
    width: 0.46
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: dishwasher_black
  category: dishwasher
  words:
  - black
  params:
    color:
    - 0.15
    - 0.15
    - 0.16
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: washing_machine
  category: washing_machine
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: washing_machine_grey
  category: washing_machine
  words:
  - grey
  params:
    color:
    - 0.6
    - 0.62
    - 0.64
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: washing_machine_right
  category: washing_machine
  words:
  - compact
  params:
    width: 0.5
    height: 0.5
    hinge: right
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: wardrobe
  category: wardrobe
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: wardrobe_white
  category: wardrobe
  words:
  - white
  params:
    color:
    - 0.93
    - 0.93
    - 0.92
    hinge: right
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: wardrobe_narrow
  category: wardrobe
  words:
  - narrow
  params:
    width: 0.48
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: wall_cabinet
  category: wall_cabinet
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: wall_cabinet_left
  category: wall_cabinet
  words:
  - green
  params:
    hinge: left
    color:
    - 0.45
    - 0.6
    - 0.45
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: wall_cabinet_wide
  category: wall_cabinet
  words:
  - wide
  params:
    width: 0.56
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: bread_box
  category: bread_box
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: bread_box_small
  category: bread_box
  words:
  - small
  params:
    width: 0.32
    height: 0.15
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: bread_box_red
  category: bread_box
  words:
  - red
  params:
    color:
    - 0.7
    - 0.15
    - 0.12
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: storage_bench
  category: storage_bench
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: storage_bench_short
  category: storage_bench
  words:
  - short
  params:
    width: 0.56
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: storage_bench_grey
  category: storage_bench
  words:
  - grey
  params:
    color:
    - 0.55
    - 0.56
    - 0.58
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: printer
  category: printer
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: printer_black
  category: printer
  words:
  - black
  params:
    color:
    - 0.16
    - 0.16
    - 0.17
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: printer_small
  category: printer
  words:
  - small
  params:
    width: 0.36
    height: 0.14
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: chest
  category: chest
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: chest_pine
  category: chest
  words:
  - pine
  params:
    color:
    - 0.8
    - 0.65
    - 0.42
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: chest_small
  category: chest
  words:
  - small
  params:
    width: 0.44
    height: 0.18
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: desk_pedestal_oak
  category: desk_pedestal
  words:
  - oak
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: desk_pedestal_white
  category: desk_pedestal
  words:
  - white
  params:
    color:
    - 0.92
    - 0.92
    - 0.9
    handle: knob
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: desk_pedestal_four
  category: desk_pedestal
  words:
  - tall
  params:
    n_drawers: 4
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: desk_pedestal_black
  category: desk_pedestal
  words:
  - black
  params:
    n_drawers: 4
    color:
    - 0.14
    - 0.14
    - 0.15
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: desk_pedestal_pine
  category: desk_pedestal
  words:
  - pine
  params:
    n_drawers: 4
    width: 0.5
    color:
    - 0.8
    - 0.65
    - 0.42
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: organizer_white
  category: organizer
  words:
  - white
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: organizer_grey
  category: organizer
  words:
  - grey
  params:
    n_drawers: 2
    color:
    - 0.55
    - 0.56
    - 0.58
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: organizer_tall
  category: organizer
  words:
  - tall
  params:
    n_drawers: 4
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: organizer_black
  category: organizer
  words:
  - black
  params:
    n_drawers: 4
    color:
    - 0.14
    - 0.14
    - 0.15
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: organizer_pine
  category: organizer
  words:
  - pine
  params:
    color:
    - 0.8
    - 0.65
    - 0.42
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: parts_cabinet_blue
  category: parts_cabinet
  words:
  - blue
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: parts_cabinet_red
  category: parts_cabinet
  words:
  - red
  params:
    color:
    - 0.7
    - 0.15
    - 0.12
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: parts_cabinet_tall
  category: parts_cabinet
  words:
  - tall
  params:
    n_drawers: 4
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: parts_cabinet_green
  category: parts_cabinet
  words:
  - green
  params:
    n_drawers: 4
    color:
    - 0.25
    - 0.5
    - 0.3
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: dresser_walnut
  category: dresser
  words:
  - walnut
  params: {}
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: dresser_white
  category: dresser
  words:
  - white
  params:
    color:
    - 0.92
    - 0.92
    - 0.9
    n_drawers: 4
    drawer_height: 0.13
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: dresser_grey
  category: dresser
  words:
  - grey
  params:
    n_drawers: 4
    drawer_height: 0.13
    color:
    - 0.55
    - 0.56
    - 0.58
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: upper_middle
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: lower_middle
    joint: drawer_2_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_3_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: dresser_low
  category: dresser
  words:
  - low
  params:
    n_drawers: 2
    width: 0.72
  parts:
  - id: top
    joint: drawer_0_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
  - id: bottom
    joint: drawer_1_joint
    articulation: prismatic
    axis:
    - 1
    - 0
    - 0
- id: toaster_oven_black
  category: toaster_oven
  words:
  - black
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: toaster_oven_silver
  category: toaster_oven
  words:
  - silver
  params:
    color:
    - 0.75
    - 0.75
    - 0.77
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: toaster_oven_red
  category: toaster_oven
  words:
  - red
  params:
    color:
    - 0.7
    - 0.15
    - 0.12
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: toaster_oven_large
  category: toaster_oven
  words:
  - large
  params:
    width: 0.52
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: toaster_oven_white
  category: toaster_oven
  words:
  - white
  params:
    color:
    - 0.93
    - 0.93
    - 0.92
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: kettle_steel
  category: kettle
  words:
  - steel
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: kettle_white
  category: kettle
  words:
  - white
  params:
    color:
    - 0.93
    - 0.93
    - 0.92
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: kettle_black
  category: kettle
  words:
  - black
  params:
    color:
    - 0.12
    - 0.12
    - 0.13
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: kettle_red
  category: kettle
  words:
  - red
  params:
    color:
    - 0.7
    - 0.15
    - 0.12
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: kettle_small
  category: kettle
  words:
  - small
  params:
    width: 0.16
    height: 0.18
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: safe_grey
  category: safe
  words:
  - grey
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: safe_black
  category: safe
  words:
  - black
  params:
    hinge: left
    color:
    - 0.12
    - 0.12
    - 0.13
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: safe_small
  category: safe
  words:
  - small
  params:
    size: 0.32
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: safe_green
  category: safe
  words:
  - green
  params:
    color:
    - 0.25
    - 0.4
    - 0.3
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: suitcase_blue
  category: suitcase
  words:
  - blue
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: suitcase_red
  category: suitcase
  words:
  - red
  params:
    color:
    - 0.65
    - 0.12
    - 0.12
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: suitcase_black
  category: suitcase
  words:
  - black
  params:
    color:
    - 0.12
    - 0.12
    - 0.13
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: suitcase_small
  category: suitcase
  words:
  - small
  params:
    width: 0.42
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: suitcase_green
  category: suitcase
  words:
  - green
  params:
    color:
    - 0.25
    - 0.45
    - 0.3
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: cooler_blue
  category: cooler
  words:
  - blue
  params: {}
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: cooler_red
  category: cooler
  words:
  - red
  params:
    color:
    - 0.75
    - 0.15
    - 0.12
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: cooler_white
  category: cooler
  words:
  - white
  params:
    color:
    - 0.95
    - 0.95
    - 0.95
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: cooler_large
  category: cooler
  words:
  - large
  params:
    width: 0.56
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: cooler_green
  category: cooler
  words:
  - green
  params:
    color:
    - 0.25
    - 0.5
    - 0.3
  parts:
  - id: lid
    joint: lid_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: mailbox_green
  category: mailbox
  words:
  - green
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: mailbox_red
  category: mailbox
  words:
  - red
  params:
    color:
    - 0.7
    - 0.15
    - 0.12
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: mailbox_black
  category: mailbox
  words:
  - black
  params:
    color:
    - 0.12
    - 0.12
    - 0.13
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: mailbox_wide
  category: mailbox
  words:
  - wide
  params:
    width: 0.44
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 1
    - 0
- id: tool_cabinet_grey
  category: tool_cabinet
  words:
  - grey
  params: {}
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: tool_cabinet_red
  category: tool_cabinet
  words:
  - red
  params:
    hinge: right
    color:
    - 0.7
    - 0.15
    - 0.12
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: tool_cabinet_tall
  category: tool_cabinet
  words:
  - tall
  params:
    height: 0.95
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: tool_cabinet_blue
  category: tool_cabinet
  words:
  - blue
  params:
    color:
    - 0.25
    - 0.35
    - 0.55
  parts:
  - id: door
    joint: door_joint
    articulation: revolute
    axis:
    - 0
    - 0
    - 1
- id: tea_bag
  category: food
  params:
    shape: box
    size:
    - 0.06
    - 0.04
    - 0.02
  parts: []
- id: juice_box
  category: food
  params:
    shape: box
    size:
    - 0.06
    - 0.04
    - 0.08
  parts: []
- id: ball
  category: toy
  params:
    shape: sphere
    size:
    - 0.03
  parts: []
- id: screwdriver
  category: tool
  params:
    shape: cylinder
    size:
    - 0.012
    - 0.15
  parts: []
- id: stapler
  category: stationery
  params:
    shape: box
    size:
    - 0.12
    - 0.035
    - 0.04
  parts: []
- id: bottle
  category: trash
  params:
    shape: cylinder
    size:
    - 0.025
    - 0.12
  parts: []
tasks:
- id: open_drawer
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: open_drawer2
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: open_oven
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: open_box
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: close_drawer
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: close_laptop
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: close_microwave
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: close_fridge
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: close_cabinet2
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: open_drawer_small
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: open_drawer_long
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: close_cabinet5
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: close_microwave2
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: open_trashcan
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: open_toilet
  horizon: short
  steps:
  - primitive: open
    target: articulated
- id: close_toilet
  horizon: short
  steps:
  - primitive: close
    target: articulated
- id: bin_dispose_trash
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
- id: oven_place_food
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
- id: drawer_store_stationery
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
- id: toolbox_store_tools
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
- id: box_store_toy
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
  - primitive: close
    target: articulated
- id: microwave_heat_food
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
  - primitive: close
    target: articulated
- id: cabinet_store_can
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
  - primitive: close
    target: articulated
- id: drawer_tidy_and_close
  horizon: long
  steps:
  - primitive: open
    target: articulated
  - primitive: pick
    target: item
  - primitive: place
    target: articulated
  - primitive: close
    target: articulated
- id: open_filing_cabinet
  horizon: short
  steps: &id002
  - primitive: open
    target: articulated
- id: close_filing_cabinet
  horizon: short
  steps: &id003
  - primitive: close
    target: articulated
- id: open_filing_cabinet_lateral
  horizon: short
  steps: *id002
- id: close_filing_cabinet_lateral
  horizon: short
  steps: *id003
- id: open_filing_cabinet_short
  horizon: short
  steps: *id002
- id: close_filing_cabinet_short
  horizon: short
  steps: *id003
- id: open_filing_cabinet_blue
  horizon: short
  steps: *id002
- id: close_filing_cabinet_blue
  horizon: short
  steps: *id003
- id: open_filing_cabinet_tall
  horizon: short
  steps: *id002
- id: close_filing_cabinet_tall
  horizon: short
  steps: *id003
- id: open_tool_chest
  horizon: short
  steps: *id002
- id: close_tool_chest
  horizon: short
  steps: *id003
- id: open_tool_chest_narrow
  horizon: short
  steps: *id002
- id: close_tool_chest_narrow
  horizon: short
  steps: *id003
- id: open_tool_chest_black
  horizon: short
  steps: *id002
- id: close_tool_chest_black
  horizon: short
  steps: *id003
- id: open_tool_chest_wide
  horizon: short
  steps: *id002
- id: close_tool_chest_wide
  horizon: short
  steps: *id003
- id: open_kitchen_drawers
  horizon: short
  steps: *id002
- id: close_kitchen_drawers
  horizon: short
  steps: *id003
- id: open_kitchen_drawers_oak
  horizon: short
  steps: *id002
- id: close_kitchen_drawers_oak
  horizon: short
  steps: *id003
- id: open_kitchen_drawers_deep
  horizon: short
  steps: *id002
- id: close_kitchen_drawers_deep
  horizon: short
  steps: *id003
- id: open_kitchen_drawers_white
  horizon: short
  steps: *id002
- id: close_kitchen_drawers_white
  horizon: short
  steps: *id003
- id: open_dishwasher
  horizon: short
  steps: *id002
- id: open_dishwasher_slim
  horizon: short
  steps: *id002
- id: open_dishwasher_black
  horizon: short
  steps: *id002
- id: open_washing_machine
  horizon: short
  steps: *id002
- id: close_washing_machine
  horizon: short
  steps: *id003
- id: open_washing_machine_grey
  horizon: short
  steps: *id002
- id: close_washing_machine_grey
  horizon: short
  steps: *id003
- id: open_washing_machine_right
  horizon: short
  steps: *id002
- id: close_washing_machine_right
  horizon: short
  steps: *id003
- id: open_wardrobe
  horizon: short
  steps: *id002
- id: close_wardrobe
  horizon: short
  steps: *id003
- id: open_wardrobe_white
  horizon: short
  steps: *id002
- id: close_wardrobe_white
  horizon: short
  steps: *id003
- id: open_wardrobe_narrow
  horizon: short
  steps: *id002
- id: close_wardrobe_narrow
  horizon: short
  steps: *id003
- id: open_wall_cabinet
  horizon: short
  steps: *id002
- id: close_wall_cabinet
  horizon: short
  steps: *id003
- id: open_wall_cabinet_left
  horizon: short
  steps: *id002
- id: close_wall_cabinet_left
  horizon: short
  steps: *id003
- id: open_wall_cabinet_wide
  horizon: short
  steps: *id002
- id: close_wall_cabinet_wide
  horizon: short
  steps: *id003
- id: open_bread_box
  horizon: short
  steps: *id002
- id: close_bread_box
  horizon: short
  steps: *id003
- id: open_bread_box_small
  horizon: short
  steps: *id002
- id: close_bread_box_small
  horizon: short
  steps: *id003
- id: open_bread_box_red
  horizon: short
  steps: *id002
- id: close_bread_box_red
  horizon: short
  steps: *id003
- id: open_storage_bench
  horizon: short
  steps: *id002
- id: open_storage_bench_short
  horizon: short
  steps: *id002
- id: open_storage_bench_grey
  horizon: short
  steps: *id002
- id: open_printer
  horizon: short
  steps: *id002
- id: close_printer
  horizon: short
  steps: *id003
- id: open_printer_black
  horizon: short
  steps: *id002
- id: close_printer_black
  horizon: short
  steps: *id003
- id: open_printer_small
  horizon: short
  steps: *id002
- id: close_printer_small
  horizon: short
  steps: *id003
- id: open_chest
  horizon: short
  steps: *id002
- id: open_chest_pine
  horizon: short
  steps: *id002
- id: open_chest_small
  horizon: short
  steps: *id002
- id: open_desk_pedestal
  horizon: short
  steps: *id002
- id: close_desk_pedestal
  horizon: short
  steps: *id003
- id: open_organizer
  horizon: short
  steps: *id002
- id: close_organizer
  horizon: short
  steps: *id003
- id: open_parts_cabinet
  horizon: short
  steps: *id002
- id: close_parts_cabinet
  horizon: short
  steps: *id003
- id: open_dresser
  horizon: short
  steps: *id002
- id: close_dresser
  horizon: short
  steps: *id003
- id: open_toaster_oven
  horizon: short
  steps: *id002
- id: open_kettle
  horizon: short
  steps: *id002
- id: close_kettle
  horizon: short
  steps: *id003
- id: close_safe
  horizon: short
  steps: *id003
- id: open_suitcase
  horizon: short
  steps: *id002
- id: open_cooler
  horizon: short
  steps: *id002
- id: open_mailbox
  horizon: short
  steps: *id002
- id: open_tool_cabinet
  horizon: short
  steps: *id002
- id: close_tool_cabinet
  horizon: short
  steps: *id003
- id: bread_box_store_food
  horizon: long
  steps: &id007
  - &id004
    primitive: open
    target: articulated
  - &id005
    primitive: pick
    target: item
  - &id006
    primitive: place
    target: articulated
- id: bread_box_store_food_and_close
  horizon: long
  steps: &id008
  - *id004
  - *id005
  - *id006
  - primitive: close
    target: articulated
- id: kettle_store_tea
  horizon: long
  steps: *id007
- id: kettle_store_tea_and_close
  horizon: long
  steps: *id008
- id: chest_store_toy
  horizon: long
  steps: *id007
- id: chest_store_toy_and_close
  horizon: long
  steps: *id008
- id: storage_bench_store_toy
  horizon: long
  steps: *id007
- id: storage_bench_store_toy_and_close
  horizon: long
  steps: *id008
- id: suitcase_store_items
  horizon: long
  steps: *id007
- id: suitcase_store_items_and_close
  horizon: long
  steps: *id008
- id: cooler_store_food
  horizon: long
  steps: *id007
- id: cooler_store_food_and_close
  horizon: long
  steps: *id008
- id: filing_cabinet_store_stationery
  horizon: long
  steps: *id007
- id: filing_cabinet_store_stationery_and_close
  horizon: long
  steps: *id008
- id: desk_pedestal_store_stationery
  horizon: long
  steps: *id007
- id: desk_pedestal_store_stationery_and_close
  horizon: long
  steps: *id008
- id: kitchen_drawers_store_food
  horizon: long
  steps: *id007
- id: kitchen_drawers_store_food_and_close
  horizon: long
  steps: *id008
- id: dresser_store_toy
  horizon: long
  steps: *id007
- id: dresser_store_toy_and_close
  horizon: long
  steps: *id008
- id: tool_chest_store_tools
  horizon: long
  steps: *id007
- id: tool_chest_store_tools_and_close
  horizon: long
  steps: *id008
- id: trashcan_store_trash
  horizon: long
  steps: *id007
- id: trashcan_store_trash_and_close
  horizon: long
  steps: *id008
- id: toolbox_store_tools_and_close
  horizon: long
  steps: *id008
- id: bin_store_trash_and_close
  horizon: long
  steps: *id008
variations:
- id: open_drawer/drawer/top
  task: open_drawer
  instance: drawer
  part: top
  split: train
  instructions:
  - open the top drawer
  - pull the top drawer open
  - slide out the top drawer
- id: open_drawer/drawer/bottom
  task: open_drawer
  instance: drawer
  part: bottom
  split: train
  instructions:
  - open the bottom drawer
  - pull the bottom drawer open
  - slide out the lowest drawer
- id: open_drawer2/drawer2/top
  task: open_drawer2
  instance: drawer2
  part: top
  split: train
  instructions:
  - open the top drawer of the grey cabinet
  - pull out the grey cabinet's top drawer
- id: open_drawer2/drawer2/bottom
  task: open_drawer2
  instance: drawer2
  part: bottom
  split: train
  instructions:
  - open the bottom drawer of the grey cabinet
  - pull out the grey cabinet's bottom drawer
- id: open_oven/oven3/door
  task: open_oven
  instance: oven3
  part: door
  split: train
  instructions:
  - open the oven
  - pull the oven door down
  - open the oven door
- id: open_box/box/lid
  task: open_box
  instance: box
  part: lid
  split: train
  instructions:
  - open the box
  - lift the lid of the box
  - flip the box lid open
- id: close_drawer/drawer/top
  task: close_drawer
  instance: drawer
  part: top
  split: train
  instructions:
  - close the top drawer
  - push the top drawer shut
  - slide the top drawer in
- id: close_drawer/drawer/bottom
  task: close_drawer
  instance: drawer
  part: bottom
  split: train
  instructions:
  - close the bottom drawer
  - push the bottom drawer shut
  - slide the lowest drawer in
- id: close_laptop/laptop/lid
  task: close_laptop
  instance: laptop
  part: lid
  split: train
  instructions:
  - close the laptop
  - fold the laptop lid down
  - shut the laptop
- id: close_microwave/microwave/door
  task: close_microwave
  instance: microwave
  part: door
  split: train
  instructions:
  - close the microwave
  - shut the microwave door
  - push the microwave door closed
- id: close_fridge/fridge/door
  task: close_fridge
  instance: fridge
  part: door
  split: train
  instructions:
  - close the fridge
  - shut the fridge door
  - swing the fridge door closed
- id: close_cabinet2/cabinet2/door
  task: close_cabinet2
  instance: cabinet2
  part: door
  split: train
  instructions:
  - close the cabinet
  - shut the cabinet door
  - swing the cabinet door closed
- id: open_filing_cabinet/filing_cabinet/top
  task: open_filing_cabinet
  instance: filing_cabinet
  part: top
  split: train
  instructions:
  - open the top drawer of the filing cabinet
  - open the filing cabinet's top drawer
- id: close_filing_cabinet/filing_cabinet/bottom
  task: close_filing_cabinet
  instance: filing_cabinet
  part: bottom
  split: train
  instructions:
  - close the bottom drawer of the filing cabinet
  - close the filing cabinet's bottom drawer
- id: open_tool_chest/tool_chest/top
  task: open_tool_chest
  instance: tool_chest
  part: top
  split: train
  instructions:
  - open the top drawer of the tool chest
  - open the tool chest's top drawer
- id: close_tool_chest/tool_chest/bottom
  task: close_tool_chest
  instance: tool_chest
  part: bottom
  split: train
  instructions:
  - close the bottom drawer of the tool chest
  - close the tool chest's bottom drawer
- id: open_kitchen_drawers/kitchen_drawers/top
  task: open_kitchen_drawers
  instance: kitchen_drawers
  part: top
  split: train
  instructions:
  - open the top drawer of the drawer unit
  - open the drawer unit's top drawer
- id: close_kitchen_drawers/kitchen_drawers/top
  task: close_kitchen_drawers
  instance: kitchen_drawers
  part: top
  split: train
  instructions:
  - close the top drawer of the drawer unit
  - close the drawer unit's top drawer
- id: open_dishwasher/dishwasher/door
  task: open_dishwasher
  instance: dishwasher
  part: door
  split: train
  instructions:
  - open the dishwasher
  - open up the dishwasher
- id: open_washing_machine/washing_machine/door
  task: open_washing_machine
  instance: washing_machine
  part: door
  split: train
  instructions:
  - open the washing machine
  - open up the washing machine
- id: close_washing_machine/washing_machine/door
  task: close_washing_machine
  instance: washing_machine
  part: door
  split: train
  instructions:
  - close the washing machine
  - shut the washing machine
- id: open_wardrobe/wardrobe/door
  task: open_wardrobe
  instance: wardrobe
  part: door
  split: train
  instructions:
  - open the wardrobe
  - open up the wardrobe
- id: close_wardrobe/wardrobe/door
  task: close_wardrobe
  instance: wardrobe
  part: door
  split: train
  instructions:
  - close the wardrobe
  - shut the wardrobe
- id: open_wall_cabinet/wall_cabinet/door
  task: open_wall_cabinet
  instance: wall_cabinet
  part: door
  split: train
  instructions:
  - open the wall cabinet
  - open up the wall cabinet
- id: close_wall_cabinet/wall_cabinet/door
  task: close_wall_cabinet
  instance: wall_cabinet
  part: door
  split: train
  instructions:
  - close the wall cabinet
  - shut the wall cabinet
- id: open_bread_box/bread_box/lid
  task: open_bread_box
  instance: bread_box
  part: lid
  split: train
  instructions:
  - open the bread box
  - open up the bread box
- id: close_bread_box/bread_box/lid
  task: close_bread_box
  instance: bread_box
  part: lid
  split: train
  instructions:
  - close the bread box
  - shut the bread box
- id: open_storage_bench/storage_bench/lid
  task: open_storage_bench
  instance: storage_bench
  part: lid
  split: train
  instructions:
  - open the storage bench
  - open up the storage bench
- id: open_printer/printer/lid
  task: open_printer
  instance: printer
  part: lid
  split: train
  instructions:
  - open the printer
  - open up the printer
- id: close_printer/printer/lid
  task: close_printer
  instance: printer
  part: lid
  split: train
  instructions:
  - close the printer
  - shut the printer
- id: open_chest/chest/lid
  task: open_chest
  instance: chest
  part: lid
  split: train
  instructions:
  - open the chest
  - open up the chest
- id: open_drawer/drawer/top@L0
  base: open_drawer/drawer/top
  split: test
  level: L0
- id: open_drawer/drawer/bottom@L0
  base: open_drawer/drawer/bottom
  split: test
  level: L0
- id: open_drawer2/drawer2/top@L0
  base: open_drawer2/drawer2/top
  split: test
  level: L0
- id: open_drawer2/drawer2/bottom@L0
  base: open_drawer2/drawer2/bottom
  split: test
  level: L0
- id: open_oven/oven3/door@L0
  base: open_oven/oven3/door
  split: test
  level: L0
- id: open_box/box/lid@L0
  base: open_box/box/lid
  split: test
  level: L0
- id: close_drawer/drawer/top@L0
  base: close_drawer/drawer/top
  split: test
  level: L0
- id: close_drawer/drawer/bottom@L0
  base: close_drawer/drawer/bottom
  split: test
  level: L0
- id: close_laptop/laptop/lid@L0
  base: close_laptop/laptop/lid
  split: test
  level: L0
- id: close_microwave/microwave/door@L0
  base: close_microwave/microwave/door
  split: test
  level: L0
- id: close_fridge/fridge/door@L0
  base: close_fridge/fridge/door
  split: test
  level: L0
- id: close_cabinet2/cabinet2/door@L0
  base: close_cabinet2/cabinet2/door
  split: test
  level: L0
- id: open_filing_cabinet/filing_cabinet/top@L0
  base: open_filing_cabinet/filing_cabinet/top
  split: test
  level: L0
- id: close_filing_cabinet/filing_cabinet/bottom@L0
  base: close_filing_cabinet/filing_cabinet/bottom
  split: test
  level: L0
- id: open_tool_chest/tool_chest/top@L0
  base: open_tool_chest/tool_chest/top
  split: test
  level: L0
- id: close_tool_chest/tool_chest/bottom@L0
  base: close_tool_chest/tool_chest/bottom
  split: test
  level: L0
- id: open_kitchen_drawers/kitchen_drawers/top@L0
  base: open_kitchen_drawers/kitchen_drawers/top
  split: test
  level: L0
- id: close_kitchen_drawers/kitchen_drawers/top@L0
  base: close_kitchen_drawers/kitchen_drawers/top
  split: test
  level: L0
- id: open_dishwasher/dishwasher/door@L0
  base: open_dishwasher/dishwasher/door
  split: test
  level: L0
- id: open_washing_machine/washing_machine/door@L0
  base: open_washing_machine/washing_machine/door
  split: test
  level: L0
- id: close_washing_machine/washing_machine/door@L0
  base: close_washing_machine/washing_machine/door
  split: test
  level: L0
- id: open_wardrobe/wardrobe/door@L0
  base: open_wardrobe/wardrobe/door
  split: test
  level: L0
- id: close_wardrobe/wardrobe/door@L0
  base: close_wardrobe/wardrobe/door
  split: test
  level: L0
- id: open_wall_cabinet/wall_cabinet/door@L0
  base: open_wall_cabinet/wall_cabinet/door
  split: test
  level: L0
- id: close_wall_cabinet/wall_cabinet/door@L0
  base: close_wall_cabinet/wall_cabinet/door
  split: test
  level: L0
- id: open_bread_box/bread_box/lid@L0
  base: open_bread_box/bread_box/lid
  split: test
  level: L0
- id: close_bread_box/bread_box/lid@L0
  base: close_bread_box/bread_box/lid
  split: test
  level: L0
- id: open_storage_bench/storage_bench/lid@L0
  base: open_storage_bench/storage_bench/lid
  split: test
  level: L0
- id: open_printer/printer/lid@L0
  base: open_printer/printer/lid
  split: test
  level: L0
- id: close_printer/printer/lid@L0
  base: close_printer/printer/lid
  split: test
  level: L0
- id: open_chest/chest/lid@L0
  base: open_chest/chest/lid
  split: test
  level: L0
- id: open_drawer/drawer/middle
  task: open_drawer
  instance: drawer
  part: middle
  split: test
  level: L1
  instructions:
  - open the middle drawer
  - pull the middle drawer open
- id: open_drawer2/drawer2/middle
  task: open_drawer2
  instance: drawer2
  part: middle
  split: test
  level: L1
  instructions:
  - open the middle drawer of the grey cabinet
  - pull out the grey cabinet's middle drawer
- id: close_drawer/drawer/middle
  task: close_drawer
  instance: drawer
  part: middle
  split: test
  level: L1
  instructions:
  - close the middle drawer
  - push the middle drawer shut
- id: open_filing_cabinet/filing_cabinet/middle
  task: open_filing_cabinet
  instance: filing_cabinet
  part: middle
  split: test
  level: L1
  instructions:
  - open the middle drawer of the filing cabinet
  - open the filing cabinet's middle drawer
- id: close_filing_cabinet/filing_cabinet/middle
  task: close_filing_cabinet
  instance: filing_cabinet
  part: middle
  split: test
  level: L1
  instructions:
  - close the middle drawer of the filing cabinet
  - close the filing cabinet's middle drawer
- id: open_tool_chest/tool_chest/upper_middle
  task: open_tool_chest
  instance: tool_chest
  part: upper_middle
  split: test
  level: L1
  instructions:
  - open the second drawer from the top of the tool chest
  - open the tool chest's second drawer from the top
- id: open_tool_chest/tool_chest/lower_middle
  task: open_tool_chest
  instance: tool_chest
  part: lower_middle
  split: test
  level: L1
  instructions:
  - open the third drawer from the top of the tool chest
  - open the tool chest's third drawer from the top
- id: close_tool_chest/tool_chest/upper_middle
  task: close_tool_chest
  instance: tool_chest
  part: upper_middle
  split: test
  level: L1
  instructions:
  - close the second drawer from the top of the tool chest
  - close the tool chest's second drawer from the top
- id: close_tool_chest/tool_chest/lower_middle
  task: close_tool_chest
  instance: tool_chest
  part: lower_middle
  split: test
  level: L1
  instructions:
  - close the third drawer from the top of the tool chest
  - close the tool chest's third drawer from the top
- id: open_kitchen_drawers/kitchen_drawers/middle
  task: open_kitchen_drawers
  instance: kitchen_drawers
  part: middle
  split: test
  level: L1
  instructions:
  - open the middle drawer of the drawer unit
  - open the drawer unit's middle drawer
- id: open_kitchen_drawers/kitchen_drawers/bottom
  task: open_kitchen_drawers
  instance: kitchen_drawers
  part: bottom
  split: test
  level: L1
  instructions:
  - open the bottom drawer of the drawer unit
  - open the drawer unit's bottom drawer
- id: close_kitchen_drawers/kitchen_drawers/middle
  task: close_kitchen_drawers
  instance: kitchen_drawers
  part: middle
  split: test
  level: L1
  instructions:
  - close the middle drawer of the drawer unit
  - close the drawer unit's middle drawer
- id: close_kitchen_drawers/kitchen_drawers/bottom
  task: close_kitchen_drawers
  instance: kitchen_drawers
  part: bottom
  split: test
  level: L1
  instructions:
  - close the bottom drawer of the drawer unit
  - close the drawer unit's bottom drawer
- id: open_drawer_small/drawer_small/top
  task: open_drawer_small
  instance: drawer_small
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the small cabinet
  - pull the small top drawer open
- id: open_drawer_long/drawer_long/top
  task: open_drawer_long
  instance: drawer_long
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the long cabinet
  - pull the wide top drawer open
- id: close_cabinet5/cabinet5/door
  task: close_cabinet5
  instance: cabinet5
  part: door
  split: test
  level: L2
  instructions:
  - close the tall cabinet
  - shut the tall cabinet's door
- id: close_microwave2/microwave2/door
  task: close_microwave2
  instance: microwave2
  part: door
  split: test
  level: L2
  instructions:
  - close the large microwave
  - shut the big microwave's door
- id: open_filing_cabinet_lateral/filing_cabinet_lateral/top
  task: open_filing_cabinet_lateral
  instance: filing_cabinet_lateral
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the wide filing cabinet
  - open the wide filing cabinet's top drawer
- id: open_filing_cabinet_lateral/filing_cabinet_lateral/bottom
  task: open_filing_cabinet_lateral
  instance: filing_cabinet_lateral
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the wide filing cabinet
  - open the wide filing cabinet's bottom drawer
- id: close_filing_cabinet_lateral/filing_cabinet_lateral/top
  task: close_filing_cabinet_lateral
  instance: filing_cabinet_lateral
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the wide filing cabinet
  - close the wide filing cabinet's top drawer
- id: close_filing_cabinet_lateral/filing_cabinet_lateral/bottom
  task: close_filing_cabinet_lateral
  instance: filing_cabinet_lateral
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the wide filing cabinet
  - close the wide filing cabinet's bottom drawer
- id: open_filing_cabinet_short/filing_cabinet_short/top
  task: open_filing_cabinet_short
  instance: filing_cabinet_short
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the short filing cabinet
  - open the short filing cabinet's top drawer
- id: open_filing_cabinet_short/filing_cabinet_short/bottom
  task: open_filing_cabinet_short
  instance: filing_cabinet_short
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the short filing cabinet
  - open the short filing cabinet's bottom drawer
- id: close_filing_cabinet_short/filing_cabinet_short/top
  task: close_filing_cabinet_short
  instance: filing_cabinet_short
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the short filing cabinet
  - close the short filing cabinet's top drawer
- id: close_filing_cabinet_short/filing_cabinet_short/bottom
  task: close_filing_cabinet_short
  instance: filing_cabinet_short
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the short filing cabinet
  - close the short filing cabinet's bottom drawer
- id: open_filing_cabinet_blue/filing_cabinet_blue/top
  task: open_filing_cabinet_blue
  instance: filing_cabinet_blue
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the blue filing cabinet
  - open the blue filing cabinet's top drawer
- id: open_filing_cabinet_blue/filing_cabinet_blue/middle
  task: open_filing_cabinet_blue
  instance: filing_cabinet_blue
  part: middle
  split: test
  level: L2
  instructions:
  - open the middle drawer of the blue filing cabinet
  - open the blue filing cabinet's middle drawer
- id: open_filing_cabinet_blue/filing_cabinet_blue/bottom
  task: open_filing_cabinet_blue
  instance: filing_cabinet_blue
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the blue filing cabinet
  - open the blue filing cabinet's bottom drawer
- id: close_filing_cabinet_blue/filing_cabinet_blue/top
  task: close_filing_cabinet_blue
  instance: filing_cabinet_blue
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the blue filing cabinet
  - close the blue filing cabinet's top drawer
- id: close_filing_cabinet_blue/filing_cabinet_blue/middle
  task: close_filing_cabinet_blue
  instance: filing_cabinet_blue
  part: middle
  split: test
  level: L2
  instructions:
  - close the middle drawer of the blue filing cabinet
  - close the blue filing cabinet's middle drawer
- id: close_filing_cabinet_blue/filing_cabinet_blue/bottom
  task: close_filing_cabinet_blue
  instance: filing_cabinet_blue
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the blue filing cabinet
  - close the blue filing cabinet's bottom drawer
- id: open_filing_cabinet_tall/filing_cabinet_tall/top
  task: open_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the tall filing cabinet
  - open the tall filing cabinet's top drawer
- id: open_filing_cabinet_tall/filing_cabinet_tall/upper_middle
  task: open_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: upper_middle
  split: test
  level: L2
  instructions:
  - open the second drawer from the top of the tall filing cabinet
  - open the tall filing cabinet's second drawer from the top
- id: open_filing_cabinet_tall/filing_cabinet_tall/lower_middle
  task: open_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: lower_middle
  split: test
  level: L2
  instructions:
  - open the third drawer from the top of the tall filing cabinet
  - open the tall filing cabinet's third drawer from the top
- id: open_filing_cabinet_tall/filing_cabinet_tall/bottom
  task: open_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the tall filing cabinet
  - open the tall filing cabinet's bottom drawer
- id: close_filing_cabinet_tall/filing_cabinet_tall/top
  task: close_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the tall filing cabinet
  - close the tall filing cabinet's top drawer
- id: close_filing_cabinet_tall/filing_cabinet_tall/upper_middle
  task: close_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: upper_middle
  split: test
  level: L2
  instructions:
  - close the second drawer from the top of the tall filing cabinet
  - close the tall filing cabinet's second drawer from the top
- id: close_filing_cabinet_tall/filing_cabinet_tall/lower_middle
  task: close_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: lower_middle
  split: test
  level: L2
  instructions:
  - close the third drawer from the top of the tall filing cabinet
  - close the tall filing cabinet's third drawer from the top
- id: close_filing_cabinet_tall/filing_cabinet_tall/bottom
  task: close_filing_cabinet_tall
  instance: filing_cabinet_tall
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the tall filing cabinet
  - close the tall filing cabinet's bottom drawer
- id: open_tool_chest_narrow/tool_chest_narrow/top
  task: open_tool_chest_narrow
  instance: tool_chest_narrow
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the narrow tool chest
  - open the narrow tool chest's top drawer
- id: open_tool_chest_narrow/tool_chest_narrow/upper_middle
  task: open_tool_chest_narrow
  instance: tool_chest_narrow
  part: upper_middle
  split: test
  level: L2
  instructions:
  - open the second drawer from the top of the narrow tool chest
  - open the narrow tool chest's second drawer from the top
- id: open_tool_chest_narrow/tool_chest_narrow/lower_middle
  task: open_tool_chest_narrow
  instance: tool_chest_narrow
  part: lower_middle
  split: test
  level: L2
  instructions:
  - open the third drawer from the top of the narrow tool chest
  - open the narrow tool chest's third drawer from the top
- id: open_tool_chest_narrow/tool_chest_narrow/bottom
  task: open_tool_chest_narrow
  instance: tool_chest_narrow
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the narrow tool chest
  - open the narrow tool chest's bottom drawer
- id: close_tool_chest_narrow/tool_chest_narrow/top
  task: close_tool_chest_narrow
  instance: tool_chest_narrow
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the narrow tool chest
  - close the narrow tool chest's top drawer
- id: close_tool_chest_narrow/tool_chest_narrow/upper_middle
  task: close_tool_chest_narrow
  instance: tool_chest_narrow
  part: upper_middle
  split: test
  level: L2
  instructions:
  - close the second drawer from the top of the narrow tool chest
  - close the narrow tool chest's second drawer from the top
- id: close_tool_chest_narrow/tool_chest_narrow/lower_middle
  task: close_tool_chest_narrow
  instance: tool_chest_narrow
  part: lower_middle
  split: test
  level: L2
  instructions:
  - close the third drawer from the top of the narrow tool chest
  - close the narrow tool chest's third drawer from the top
- id: close_tool_chest_narrow/tool_chest_narrow/bottom
  task: close_tool_chest_narrow
  instance: tool_chest_narrow
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the narrow tool chest
  - close the narrow tool chest's bottom drawer
- id: open_tool_chest_black/tool_chest_black/top
  task: open_tool_chest_black
  instance: tool_chest_black
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the black tool chest
  - open the black tool chest's top drawer
- id: open_tool_chest_black/tool_chest_black/middle
  task: open_tool_chest_black
  instance: tool_chest_black
  part: middle
  split: test
  level: L2
  instructions:
  - open the middle drawer of the black tool chest
  - open the black tool chest's middle drawer
- id: open_tool_chest_black/tool_chest_black/bottom
  task: open_tool_chest_black
  instance: tool_chest_black
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the black tool chest
  - open the black tool chest's bottom drawer
- id: close_tool_chest_black/tool_chest_black/top
  task: close_tool_chest_black
  instance: tool_chest_black
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the black tool chest
  - close the black tool chest's top drawer
- id: close_tool_chest_black/tool_chest_black/middle
  task: close_tool_chest_black
  instance: tool_chest_black
  part: middle
  split: test
  level: L2
  instructions:
  - close the middle drawer of the black tool chest
  - close the black tool chest's middle drawer
- id: close_tool_chest_black/tool_chest_black/bottom
  task: close_tool_chest_black
  instance: tool_chest_black
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the black tool chest
  - close the black tool chest's bottom drawer
- id: open_tool_chest_wide/tool_chest_wide/top
  task: open_tool_chest_wide
  instance: tool_chest_wide
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the wide tool chest
  - open the wide tool chest's top drawer
- id: open_tool_chest_wide/tool_chest_wide/upper_middle
  task: open_tool_chest_wide
  instance: tool_chest_wide
  part: upper_middle
  split: test
  level: L2
  instructions:
  - open the second drawer from the top of the wide tool chest
  - open the wide tool chest's second drawer from the top
- id: open_tool_chest_wide/tool_chest_wide/lower_middle
  task: open_tool_chest_wide
  instance: tool_chest_wide
  part: lower_middle
  split: test
  level: L2
  instructions:
  - open the third drawer from the top of the wide tool chest
  - open the wide tool chest's third drawer from the top
- id: open_tool_chest_wide/tool_chest_wide/bottom
  task: open_tool_chest_wide
  instance: tool_chest_wide
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the wide tool chest
  - open the wide tool chest's bottom drawer
- id: close_tool_chest_wide/tool_chest_wide/top
  task: close_tool_chest_wide
  instance: tool_chest_wide
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the wide tool chest
  - close the wide tool chest's top drawer
- id: close_tool_chest_wide/tool_chest_wide/upper_middle
  task: close_tool_chest_wide
  instance: tool_chest_wide
  part: upper_middle
  split: test
  level: L2
  instructions:
  - close the second drawer from the top of the wide tool chest
  - close the wide tool chest's second drawer from the top
- id: close_tool_chest_wide/tool_chest_wide/lower_middle
  task: close_tool_chest_wide
  instance: tool_chest_wide
  part: lower_middle
  split: test
  level: L2
  instructions:
  - close the third drawer from the top of the wide tool chest
  - close the wide tool chest's third drawer from the top
- id: close_tool_chest_wide/tool_chest_wide/bottom
  task: close_tool_chest_wide
  instance: tool_chest_wide
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the wide tool chest
  - close the wide tool chest's bottom drawer
- id: open_kitchen_drawers_oak/kitchen_drawers_oak/top
  task: open_kitchen_drawers_oak
  instance: kitchen_drawers_oak
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the oak drawer unit
  - open the oak drawer unit's top drawer
- id: open_kitchen_drawers_oak/kitchen_drawers_oak/middle
  task: open_kitchen_drawers_oak
  instance: kitchen_drawers_oak
  part: middle
  split: test
  level: L2
  instructions:
  - open the middle drawer of the oak drawer unit
  - open the oak drawer unit's middle drawer
- id: open_kitchen_drawers_oak/kitchen_drawers_oak/bottom
  task: open_kitchen_drawers_oak
  instance: kitchen_drawers_oak
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the oak drawer unit
  - open the oak drawer unit's bottom drawer
- id: close_kitchen_drawers_oak/kitchen_drawers_oak/top
  task: close_kitchen_drawers_oak
  instance: kitchen_drawers_oak
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the oak drawer unit
  - close the oak drawer unit's top drawer
- id: close_kitchen_drawers_oak/kitchen_drawers_oak/middle
  task: close_kitchen_drawers_oak
  instance: kitchen_drawers_oak
  part: middle
  split: test
  level: L2
  instructions:
  - close the middle drawer of the oak drawer unit
  - close the oak drawer unit's middle drawer
- id: close_kitchen_drawers_oak/kitchen_drawers_oak/bottom
  task: close_kitchen_drawers_oak
  instance: kitchen_drawers_oak
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the oak drawer unit
  - close the oak drawer unit's bottom drawer
- id: open_kitchen_drawers_deep/kitchen_drawers_deep/top
  task: open_kitchen_drawers_deep
  instance: kitchen_drawers_deep
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the deep drawer unit
  - open the deep drawer unit's top drawer
- id: open_kitchen_drawers_deep/kitchen_drawers_deep/bottom
  task: open_kitchen_drawers_deep
  instance: kitchen_drawers_deep
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the deep drawer unit
  - open the deep drawer unit's bottom drawer
- id: close_kitchen_drawers_deep/kitchen_drawers_deep/top
  task: close_kitchen_drawers_deep
  instance: kitchen_drawers_deep
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the deep drawer unit
  - close the deep drawer unit's top drawer
- id: close_kitchen_drawers_deep/kitchen_drawers_deep/bottom
  task: close_kitchen_drawers_deep
  instance: kitchen_drawers_deep
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the deep drawer unit
  - close the deep drawer unit's bottom drawer
- id: open_kitchen_drawers_white/kitchen_drawers_white/top
  task: open_kitchen_drawers_white
  instance: kitchen_drawers_white
  part: top
  split: test
  level: L2
  instructions:
  - open the top drawer of the white drawer unit
  - open the white drawer unit's top drawer
- id: open_kitchen_drawers_white/kitchen_drawers_white/middle
  task: open_kitchen_drawers_white
  instance: kitchen_drawers_white
  part: middle
  split: test
  level: L2
  instructions:
  - open the middle drawer of the white drawer unit
  - open the white drawer unit's middle drawer
- id: open_kitchen_drawers_white/kitchen_drawers_white/bottom
  task: open_kitchen_drawers_white
  instance: kitchen_drawers_white
  part: bottom
  split: test
  level: L2
  instructions:
  - open the bottom drawer of the white drawer unit
  - open the white drawer unit's bottom drawer
- id: close_kitchen_drawers_white/kitchen_drawers_white/top
  task: close_kitchen_drawers_white
  instance: kitchen_drawers_white
  part: top
  split: test
  level: L2
  instructions:
  - close the top drawer of the white drawer unit
  - close the white drawer unit's top drawer
- id: close_kitchen_drawers_white/kitchen_drawers_white/middle
  task: close_kitchen_drawers_white
  instance: kitchen_drawers_white
  part: middle
  split: test
  level: L2
  instructions:
  - close the middle drawer of the white drawer unit
  - close the white drawer unit's middle drawer
- id: close_kitchen_drawers_white/kitchen_drawers_white/bottom
  task: close_kitchen_drawers_white
  instance: kitchen_drawers_white
  part: bottom
  split: test
  level: L2
  instructions:
  - close the bottom drawer of the white drawer unit
  - close the white drawer unit's bottom drawer
- id: open_dishwasher_slim/dishwasher_slim/door
  task: open_dishwasher_slim
  instance: dishwasher_slim
  part: door
  split: test
  level: L2
  instructions:
  - open the slim dishwasher
  - open up the slim dishwasher
- id: open_dishwasher_black/dishwasher_black/door
  task: open_dishwasher_black
  instance: dishwasher_black
  part: door
  split: test
  level: L2
  instructions:
  - open the black dishwasher
  - open up the black dishwasher
- id: open_washing_machine_grey/washing_machine_grey/door
  task: open_washing_machine_grey
  instance: washing_machine_grey
  part: door
  split: test
  level: L2
  instructions:
  - open the grey washing machine
  - open up the grey washing machine
- id: close_washing_machine_grey/washing_machine_grey/door
  task: close_washing_machine_grey
  instance: washing_machine_grey
  part: door
  split: test
  level: L2
  instructions:
  - close the grey washing machine
  - shut the grey washing machine
- id: open_washing_machine_right/washing_machine_right/door
  task: open_washing_machine_right
  instance: washing_machine_right
  part: door
  split: test
  level: L2
  instructions:
  - open the compact washing machine
  - open up the compact washing machine
- id: close_washing_machine_right/washing_machine_right/door
  task: close_washing_machine_right
  instance: washing_machine_right
  part: door
  split: test
  level: L2
  instructions:
  - close the compact washing machine
  - shut the compact washing machine
- id: open_wardrobe_white/wardrobe_white/door
  task: open_wardrobe_white
  instance: wardrobe_white
  part: door
  split: test
  level: L2
  instructions:
  - open the white wardrobe
  - open up the white wardrobe
- id: close_wardrobe_white/wardrobe_white/door
  task: close_wardrobe_white
  instance: wardrobe_white
  part: door
  split: test
  level: L2
  instructions:
  - close the white wardrobe
  - shut the white wardrobe
- id: open_wardrobe_narrow/wardrobe_narrow/door
  task: open_wardrobe_narrow
  instance: wardrobe_narrow
  part: door
  split: test
  level: L2
  instructions:
  - open the narrow wardrobe
  - open up the narrow wardrobe
- id: close_wardrobe_narrow/wardrobe_narrow/door
  task: close_wardrobe_narrow
  instance: wardrobe_narrow
  part: door
  split: test
  level: L2
  instructions:
  - close the narrow wardrobe
  - shut the narrow wardrobe
- id: open_wall_cabinet_left/wall_cabinet_left/door
  task: open_wall_cabinet_left
  instance: wall_cabinet_left
  part: door
  split: test
  level: L2
  instructions:
  - open the green wall cabinet
  - open up the green wall cabinet
- id: close_wall_cabinet_left/wall_cabinet_left/door
  task: close_wall_cabinet_left
  instance: wall_cabinet_left
  part: door
  split: test
  level: L2
  instructions:
  - close the green wall cabinet
  - shut the green wall cabinet
- id: open_wall_cabinet_wide/wall_cabinet_wide/door
  task: open_wall_cabinet_wide
  instance: wall_cabinet_wide
  part: door
  split: test
  level: L2
  instructions:
  - open the wide wall cabinet
  - open up the wide wall cabinet
- id: close_wall_cabinet_wide/wall_cabinet_wide/door
  task: close_wall_cabinet_wide
  instance: wall_cabinet_wide
  part: door
  split: test
  level: L2
  instructions:
  - close the wide wall cabinet
  - shut the wide wall cabinet
- id: open_bread_box_small/bread_box_small/lid
  task: open_bread_box_small
  instance: bread_box_small
  part: lid
  split: test
  level: L2
  instructions:
  - open the small bread box
  - open up the small bread box
- id: close_bread_box_small/bread_box_small/lid
  task: close_bread_box_small
  instance: bread_box_small
  part: lid
  split: test
  level: L2
  instructions:
  - close the small bread box
  - shut the small bread box
- id: open_bread_box_red/bread_box_red/lid
  task: open_bread_box_red
  instance: bread_box_red
  part: lid
  split: test
  level: L2
  instructions:
  - open the red bread box
  - open up the red bread box
- id: close_bread_box_red/bread_box_red/lid
  task: close_bread_box_red
  instance: bread_box_red
  part: lid
  split: test
  level: L2
  instructions:
  - close the red bread box
  - shut the red bread box
- id: open_storage_bench_short/storage_bench_short/lid
  task: open_storage_bench_short
  instance: storage_bench_short
  part: lid
  split: test
  level: L2
  instructions:
  - open the short storage bench
  - open up the short storage bench
- id: open_storage_bench_grey/storage_bench_grey/lid
  task: open_storage_bench_grey
  instance: storage_bench_grey
  part: lid
  split: test
  level: L2
  instructions:
  - open the grey storage bench
  - open up the grey storage bench
- id: open_printer_black/printer_black/lid
  task: open_printer_black
  instance: printer_black
  part: lid
  split: test
  level: L2
  instructions:
  - open the black printer
  - open up the black printer
- id: close_printer_black/printer_black/lid
  task: close_printer_black
  instance: printer_black
  part: lid
  split: test
  level: L2
  instructions:
  - close the black printer
  - shut the black printer
- id: open_printer_small/printer_small/lid
  task: open_printer_small
  instance: printer_small
  part: lid
  split: test
  level: L2
  instructions:
  - open the small printer
  - open up the small printer
- id: close_printer_small/printer_small/lid
  task: close_printer_small
  instance: printer_small
  part: lid
  split: test
  level: L2
  instructions:
  - close the small printer
  - shut the small printer
- id: open_chest_pine/chest_pine/lid
  task: open_chest_pine
  instance: chest_pine
  part: lid
  split: test
  level: L2
  instructions:
  - open the pine chest
  - open up the pine chest
- id: open_chest_small/chest_small/lid
  task: open_chest_small
  instance: chest_small
  part: lid
  split: test
  level: L2
  instructions:
  - open the small chest
  - open up the small chest
- id: open_trashcan/trashcan/lid
  task: open_trashcan
  instance: trashcan
  part: lid
  split: test
  level: L3
  instructions:
  - open the trash can
  - lift the trash can lid
- id: open_toilet/toilet/lid
  task: open_toilet
  instance: toilet
  part: lid
  split: test
  level: L3
  instructions:
  - open the toilet lid
  - lift the toilet lid
- id: close_toilet/toilet/seat
  task: close_toilet
  instance: toilet
  part: seat
  split: test
  level: L3
  instructions:
  - put the toilet seat down
  - close the toilet seat
- id: open_desk_pedestal/desk_pedestal_oak/top
  task: open_desk_pedestal
  instance: desk_pedestal_oak
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the oak desk
  - open the oak desk's top drawer
- id: open_desk_pedestal/desk_pedestal_oak/middle
  task: open_desk_pedestal
  instance: desk_pedestal_oak
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the oak desk
  - open the oak desk's middle drawer
- id: open_desk_pedestal/desk_pedestal_oak/bottom
  task: open_desk_pedestal
  instance: desk_pedestal_oak
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the oak desk
  - open the oak desk's bottom drawer
- id: close_desk_pedestal/desk_pedestal_oak/top
  task: close_desk_pedestal
  instance: desk_pedestal_oak
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the oak desk
  - close the oak desk's top drawer
- id: close_desk_pedestal/desk_pedestal_oak/middle
  task: close_desk_pedestal
  instance: desk_pedestal_oak
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the oak desk
  - close the oak desk's middle drawer
- id: close_desk_pedestal/desk_pedestal_oak/bottom
  task: close_desk_pedestal
  instance: desk_pedestal_oak
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the oak desk
  - close the oak desk's bottom drawer
- id: open_desk_pedestal/desk_pedestal_white/top
  task: open_desk_pedestal
  instance: desk_pedestal_white
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the white desk
  - open the white desk's top drawer
- id: open_desk_pedestal/desk_pedestal_white/middle
  task: open_desk_pedestal
  instance: desk_pedestal_white
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the white desk
  - open the white desk's middle drawer
- id: open_desk_pedestal/desk_pedestal_white/bottom
  task: open_desk_pedestal
  instance: desk_pedestal_white
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the white desk
  - open the white desk's bottom drawer
- id: close_desk_pedestal/desk_pedestal_white/top
  task: close_desk_pedestal
  instance: desk_pedestal_white
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the white desk
  - close the white desk's top drawer
- id: close_desk_pedestal/desk_pedestal_white/middle
  task: close_desk_pedestal
  instance: desk_pedestal_white
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the white desk
  - close the white desk's middle drawer
- id: close_desk_pedestal/desk_pedestal_white/bottom
  task: close_desk_pedestal
  instance: desk_pedestal_white
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the white desk
  - close the white desk's bottom drawer
- id: open_desk_pedestal/desk_pedestal_four/top
  task: open_desk_pedestal
  instance: desk_pedestal_four
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the tall desk
  - open the tall desk's top drawer
- id: open_desk_pedestal/desk_pedestal_four/upper_middle
  task: open_desk_pedestal
  instance: desk_pedestal_four
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the tall desk
  - open the tall desk's second drawer from the top
- id: open_desk_pedestal/desk_pedestal_four/lower_middle
  task: open_desk_pedestal
  instance: desk_pedestal_four
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the tall desk
  - open the tall desk's third drawer from the top
- id: open_desk_pedestal/desk_pedestal_four/bottom
  task: open_desk_pedestal
  instance: desk_pedestal_four
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the tall desk
  - open the tall desk's bottom drawer
- id: close_desk_pedestal/desk_pedestal_four/top
  task: close_desk_pedestal
  instance: desk_pedestal_four
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the tall desk
  - close the tall desk's top drawer
- id: close_desk_pedestal/desk_pedestal_four/upper_middle
  task: close_desk_pedestal
  instance: desk_pedestal_four
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the tall desk
  - close the tall desk's second drawer from the top
- id: close_desk_pedestal/desk_pedestal_four/lower_middle
  task: close_desk_pedestal
  instance: desk_pedestal_four
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the tall desk
  - close the tall desk's third drawer from the top
- id: close_desk_pedestal/desk_pedestal_four/bottom
  task: close_desk_pedestal
  instance: desk_pedestal_four
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the tall desk
  - close the tall desk's bottom drawer
- id: open_desk_pedestal/desk_pedestal_black/top
  task: open_desk_pedestal
  instance: desk_pedestal_black
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the black desk
  - open the black desk's top drawer
- id: open_desk_pedestal/desk_pedestal_black/upper_middle
  task: open_desk_pedestal
  instance: desk_pedestal_black
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the black desk
  - open the black desk's second drawer from the top
- id: open_desk_pedestal/desk_pedestal_black/lower_middle
  task: open_desk_pedestal
  instance: desk_pedestal_black
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the black desk
  - open the black desk's third drawer from the top
- id: open_desk_pedestal/desk_pedestal_black/bottom
  task: open_desk_pedestal
  instance: desk_pedestal_black
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the black desk
  - open the black desk's bottom drawer
- id: close_desk_pedestal/desk_pedestal_black/top
  task: close_desk_pedestal
  instance: desk_pedestal_black
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the black desk
  - close the black desk's top drawer
- id: close_desk_pedestal/desk_pedestal_black/upper_middle
  task: close_desk_pedestal
  instance: desk_pedestal_black
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the black desk
  - close the black desk's second drawer from the top
- id: close_desk_pedestal/desk_pedestal_black/lower_middle
  task: close_desk_pedestal
  instance: desk_pedestal_black
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the black desk
  - close the black desk's third drawer from the top
- id: close_desk_pedestal/desk_pedestal_black/bottom
  task: close_desk_pedestal
  instance: desk_pedestal_black
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the black desk
  - close the black desk's bottom drawer
- id: open_desk_pedestal/desk_pedestal_pine/top
  task: open_desk_pedestal
  instance: desk_pedestal_pine
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the pine desk
  - open the pine desk's top drawer
- id: open_desk_pedestal/desk_pedestal_pine/upper_middle
  task: open_desk_pedestal
  instance: desk_pedestal_pine
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the pine desk
  - open the pine desk's second drawer from the top
- id: open_desk_pedestal/desk_pedestal_pine/lower_middle
  task: open_desk_pedestal
  instance: desk_pedestal_pine
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the pine desk
  - open the pine desk's third drawer from the top
- id: open_desk_pedestal/desk_pedestal_pine/bottom
  task: open_desk_pedestal
  instance: desk_pedestal_pine
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the pine desk
  - open the pine desk's bottom drawer
- id: close_desk_pedestal/desk_pedestal_pine/top
  task: close_desk_pedestal
  instance: desk_pedestal_pine
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the pine desk
  - close the pine desk's top drawer
- id: close_desk_pedestal/desk_pedestal_pine/upper_middle
  task: close_desk_pedestal
  instance: desk_pedestal_pine
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the pine desk
  - close the pine desk's second drawer from the top
- id: close_desk_pedestal/desk_pedestal_pine/lower_middle
  task: close_desk_pedestal
  instance: desk_pedestal_pine
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the pine desk
  - close the pine desk's third drawer from the top
- id: close_desk_pedestal/desk_pedestal_pine/bottom
  task: close_desk_pedestal
  instance: desk_pedestal_pine
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the pine desk
  - close the pine desk's bottom drawer
- id: open_organizer/organizer_white/top
  task: open_organizer
  instance: organizer_white
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the white organizer
  - open the white organizer's top drawer
- id: open_organizer/organizer_white/middle
  task: open_organizer
  instance: organizer_white
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the white organizer
  - open the white organizer's middle drawer
- id: open_organizer/organizer_white/bottom
  task: open_organizer
  instance: organizer_white
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the white organizer
  - open the white organizer's bottom drawer
- id: close_organizer/organizer_white/top
  task: close_organizer
  instance: organizer_white
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the white organizer
  - close the white organizer's top drawer
- id: close_organizer/organizer_white/middle
  task: close_organizer
  instance: organizer_white
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the white organizer
  - close the white organizer's middle drawer
- id: close_organizer/organizer_white/bottom
  task: close_organizer
  instance: organizer_white
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the white organizer
  - close the white organizer's bottom drawer
- id: open_organizer/organizer_grey/top
  task: open_organizer
  instance: organizer_grey
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the grey organizer
  - open the grey organizer's top drawer
- id: open_organizer/organizer_grey/bottom
  task: open_organizer
  instance: organizer_grey
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the grey organizer
  - open the grey organizer's bottom drawer
- id: close_organizer/organizer_grey/top
  task: close_organizer
  instance: organizer_grey
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the grey organizer
  - close the grey organizer's top drawer
- id: close_organizer/organizer_grey/bottom
  task: close_organizer
  instance: organizer_grey
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the grey organizer
  - close the grey organizer's bottom drawer
- id: open_organizer/organizer_tall/top
  task: open_organizer
  instance: organizer_tall
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the tall organizer
  - open the tall organizer's top drawer
- id: open_organizer/organizer_tall/upper_middle
  task: open_organizer
  instance: organizer_tall
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the tall organizer
  - open the tall organizer's second drawer from the top
- id: open_organizer/organizer_tall/lower_middle
  task: open_organizer
  instance: organizer_tall
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the tall organizer
  - open the tall organizer's third drawer from the top
- id: open_organizer/organizer_tall/bottom
  task: open_organizer
  instance: organizer_tall
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the tall organizer
  - open the tall organizer's bottom drawer
- id: close_organizer/organizer_tall/top
  task: close_organizer
  instance: organizer_tall
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the tall organizer
  - close the tall organizer's top drawer
- id: close_organizer/organizer_tall/upper_middle
  task: close_organizer
  instance: organizer_tall
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the tall organizer
  - close the tall organizer's second drawer from the top
- id: close_organizer/organizer_tall/lower_middle
  task: close_organizer
  instance: organizer_tall
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the tall organizer
  - close the tall organizer's third drawer from the top
- id: close_organizer/organizer_tall/bottom
  task: close_organizer
  instance: organizer_tall
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the tall organizer
  - close the tall organizer's bottom drawer
- id: open_organizer/organizer_black/top
  task: open_organizer
  instance: organizer_black
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the black organizer
  - open the black organizer's top drawer
- id: open_organizer/organizer_black/upper_middle
  task: open_organizer
  instance: organizer_black
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the black organizer
  - open the black organizer's second drawer from the top
- id: open_organizer/organizer_black/lower_middle
  task: open_organizer
  instance: organizer_black
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the black organizer
  - open the black organizer's third drawer from the top
- id: open_organizer/organizer_black/bottom
  task: open_organizer
  instance: organizer_black
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the black organizer
  - open the black organizer's bottom drawer
- id: close_organizer/organizer_black/top
  task: close_organizer
  instance: organizer_black
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the black organizer
  - close the black organizer's top drawer
- id: close_organizer/organizer_black/upper_middle
  task: close_organizer
  instance: organizer_black
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the black organizer
  - close the black organizer's second drawer from the top
- id: close_organizer/organizer_black/lower_middle
  task: close_organizer
  instance: organizer_black
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the black organizer
  - close the black organizer's third drawer from the top
- id: close_organizer/organizer_black/bottom
  task: close_organizer
  instance: organizer_black
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the black organizer
  - close the black organizer's bottom drawer
- id: open_organizer/organizer_pine/top
  task: open_organizer
  instance: organizer_pine
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the pine organizer
  - open the pine organizer's top drawer
- id: open_organizer/organizer_pine/middle
  task: open_organizer
  instance: organizer_pine
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the pine organizer
  - open the pine organizer's middle drawer
- id: open_organizer/organizer_pine/bottom
  task: open_organizer
  instance: organizer_pine
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the pine organizer
  - open the pine organizer's bottom drawer
- id: close_organizer/organizer_pine/top
  task: close_organizer
  instance: organizer_pine
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the pine organizer
  - close the pine organizer's top drawer
- id: close_organizer/organizer_pine/middle
  task: close_organizer
  instance: organizer_pine
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the pine organizer
  - close the pine organizer's middle drawer
- id: close_organizer/organizer_pine/bottom
  task: close_organizer
  instance: organizer_pine
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the pine organizer
  - close the pine organizer's bottom drawer
- id: open_parts_cabinet/parts_cabinet_blue/top
  task: open_parts_cabinet
  instance: parts_cabinet_blue
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the blue parts cabinet
  - open the blue parts cabinet's top drawer
- id: open_parts_cabinet/parts_cabinet_blue/middle
  task: open_parts_cabinet
  instance: parts_cabinet_blue
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the blue parts cabinet
  - open the blue parts cabinet's middle drawer
- id: open_parts_cabinet/parts_cabinet_blue/bottom
  task: open_parts_cabinet
  instance: parts_cabinet_blue
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the blue parts cabinet
  - open the blue parts cabinet's bottom drawer
- id: close_parts_cabinet/parts_cabinet_blue/top
  task: close_parts_cabinet
  instance: parts_cabinet_blue
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the blue parts cabinet
  - close the blue parts cabinet's top drawer
- id: close_parts_cabinet/parts_cabinet_blue/middle
  task: close_parts_cabinet
  instance: parts_cabinet_blue
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the blue parts cabinet
  - close the blue parts cabinet's middle drawer
- id: close_parts_cabinet/parts_cabinet_blue/bottom
  task: close_parts_cabinet
  instance: parts_cabinet_blue
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the blue parts cabinet
  - close the blue parts cabinet's bottom drawer
- id: open_parts_cabinet/parts_cabinet_red/top
  task: open_parts_cabinet
  instance: parts_cabinet_red
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the red parts cabinet
  - open the red parts cabinet's top drawer
- id: open_parts_cabinet/parts_cabinet_red/middle
  task: open_parts_cabinet
  instance: parts_cabinet_red
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the red parts cabinet
  - open the red parts cabinet's middle drawer
- id: open_parts_cabinet/parts_cabinet_red/bottom
  task: open_parts_cabinet
  instance: parts_cabinet_red
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the red parts cabinet
  - open the red parts cabinet's bottom drawer
- id: close_parts_cabinet/parts_cabinet_red/top
  task: close_parts_cabinet
  instance: parts_cabinet_red
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the red parts cabinet
  - close the red parts cabinet's top drawer
- id: close_parts_cabinet/parts_cabinet_red/middle
  task: close_parts_cabinet
  instance: parts_cabinet_red
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the red parts cabinet
  - close the red parts cabinet's middle drawer
- id: close_parts_cabinet/parts_cabinet_red/bottom
  task: close_parts_cabinet
  instance: parts_cabinet_red
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the red parts cabinet
  - close the red parts cabinet's bottom drawer
- id: open_parts_cabinet/parts_cabinet_tall/top
  task: open_parts_cabinet
  instance: parts_cabinet_tall
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the tall parts cabinet
  - open the tall parts cabinet's top drawer
- id: open_parts_cabinet/parts_cabinet_tall/upper_middle
  task: open_parts_cabinet
  instance: parts_cabinet_tall
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the tall parts cabinet
  - open the tall parts cabinet's second drawer from the top
- id: open_parts_cabinet/parts_cabinet_tall/lower_middle
  task: open_parts_cabinet
  instance: parts_cabinet_tall
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the tall parts cabinet
  - open the tall parts cabinet's third drawer from the top
- id: open_parts_cabinet/parts_cabinet_tall/bottom
  task: open_parts_cabinet
  instance: parts_cabinet_tall
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the tall parts cabinet
  - open the tall parts cabinet's bottom drawer
- id: close_parts_cabinet/parts_cabinet_tall/top
  task: close_parts_cabinet
  instance: parts_cabinet_tall
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the tall parts cabinet
  - close the tall parts cabinet's top drawer
- id: close_parts_cabinet/parts_cabinet_tall/upper_middle
  task: close_parts_cabinet
  instance: parts_cabinet_tall
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the tall parts cabinet
  - close the tall parts cabinet's second drawer from the top
- id: close_parts_cabinet/parts_cabinet_tall/lower_middle
  task: close_parts_cabinet
  instance: parts_cabinet_tall
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the tall parts cabinet
  - close the tall parts cabinet's third drawer from the top
- id: close_parts_cabinet/parts_cabinet_tall/bottom
  task: close_parts_cabinet
  instance: parts_cabinet_tall
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the tall parts cabinet
  - close the tall parts cabinet's bottom drawer
- id: open_parts_cabinet/parts_cabinet_green/top
  task: open_parts_cabinet
  instance: parts_cabinet_green
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the green parts cabinet
  - open the green parts cabinet's top drawer
- id: open_parts_cabinet/parts_cabinet_green/upper_middle
  task: open_parts_cabinet
  instance: parts_cabinet_green
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the green parts cabinet
  - open the green parts cabinet's second drawer from the top
- id: open_parts_cabinet/parts_cabinet_green/lower_middle
  task: open_parts_cabinet
  instance: parts_cabinet_green
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the green parts cabinet
  - open the green parts cabinet's third drawer from the top
- id: open_parts_cabinet/parts_cabinet_green/bottom
  task: open_parts_cabinet
  instance: parts_cabinet_green
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the green parts cabinet
  - open the green parts cabinet's bottom drawer
- id: close_parts_cabinet/parts_cabinet_green/top
  task: close_parts_cabinet
  instance: parts_cabinet_green
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the green parts cabinet
  - close the green parts cabinet's top drawer
- id: close_parts_cabinet/parts_cabinet_green/upper_middle
  task: close_parts_cabinet
  instance: parts_cabinet_green
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the green parts cabinet
  - close the green parts cabinet's second drawer from the top
- id: close_parts_cabinet/parts_cabinet_green/lower_middle
  task: close_parts_cabinet
  instance: parts_cabinet_green
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the green parts cabinet
  - close the green parts cabinet's third drawer from the top
- id: close_parts_cabinet/parts_cabinet_green/bottom
  task: close_parts_cabinet
  instance: parts_cabinet_green
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the green parts cabinet
  - close the green parts cabinet's bottom drawer
- id: open_dresser/dresser_walnut/top
  task: open_dresser
  instance: dresser_walnut
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the walnut dresser
  - open the walnut dresser's top drawer
- id: open_dresser/dresser_walnut/middle
  task: open_dresser
  instance: dresser_walnut
  part: middle
  split: test
  level: L3
  instructions:
  - open the middle drawer of the walnut dresser
  - open the walnut dresser's middle drawer
- id: open_dresser/dresser_walnut/bottom
  task: open_dresser
  instance: dresser_walnut
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the walnut dresser
  - open the walnut dresser's bottom drawer
- id: close_dresser/dresser_walnut/top
  task: close_dresser
  instance: dresser_walnut
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the walnut dresser
  - close the walnut dresser's top drawer
- id: close_dresser/dresser_walnut/middle
  task: close_dresser
  instance: dresser_walnut
  part: middle
  split: test
  level: L3
  instructions:
  - close the middle drawer of the walnut dresser
  - close the walnut dresser's middle drawer
- id: close_dresser/dresser_walnut/bottom
  task: close_dresser
  instance: dresser_walnut
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the walnut dresser
  - close the walnut dresser's bottom drawer
- id: open_dresser/dresser_white/top
  task: open_dresser
  instance: dresser_white
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the white dresser
  - open the white dresser's top drawer
- id: open_dresser/dresser_white/upper_middle
  task: open_dresser
  instance: dresser_white
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the white dresser
  - open the white dresser's second drawer from the top
- id: open_dresser/dresser_white/lower_middle
  task: open_dresser
  instance: dresser_white
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the white dresser
  - open the white dresser's third drawer from the top
- id: open_dresser/dresser_white/bottom
  task: open_dresser
  instance: dresser_white
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the white dresser
  - open the white dresser's bottom drawer
- id: close_dresser/dresser_white/top
  task: close_dresser
  instance: dresser_white
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the white dresser
  - close the white dresser's top drawer
- id: close_dresser/dresser_white/upper_middle
  task: close_dresser
  instance: dresser_white
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the white dresser
  - close the white dresser's second drawer from the top
- id: close_dresser/dresser_white/lower_middle
  task: close_dresser
  instance: dresser_white
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the white dresser
  - close the white dresser's third drawer from the top
- id: close_dresser/dresser_white/bottom
  task: close_dresser
  instance: dresser_white
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the white dresser
  - close the white dresser's bottom drawer
- id: open_dresser/dresser_grey/top
  task: open_dresser
  instance: dresser_grey
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the grey dresser
  - open the grey dresser's top drawer
- id: open_dresser/dresser_grey/upper_middle
  task: open_dresser
  instance: dresser_grey
  part: upper_middle
  split: test
  level: L3
  instructions:
  - open the second drawer from the top of the grey dresser
  - open the grey dresser's second drawer from the top
- id: open_dresser/dresser_grey/lower_middle
  task: open_dresser
  instance: dresser_grey
  part: lower_middle
  split: test
  level: L3
  instructions:
  - open the third drawer from the top of the grey dresser
  - open the grey dresser's third drawer from the top
- id: open_dresser/dresser_grey/bottom
  task: open_dresser
  instance: dresser_grey
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the grey dresser
  - open the grey dresser's bottom drawer
- id: close_dresser/dresser_grey/top
  task: close_dresser
  instance: dresser_grey
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the grey dresser
  - close the grey dresser's top drawer
- id: close_dresser/dresser_grey/upper_middle
  task: close_dresser
  instance: dresser_grey
  part: upper_middle
  split: test
  level: L3
  instructions:
  - close the second drawer from the top of the grey dresser
  - close the grey dresser's second drawer from the top
- id: close_dresser/dresser_grey/lower_middle
  task: close_dresser
  instance: dresser_grey
  part: lower_middle
  split: test
  level: L3
  instructions:
  - close the third drawer from the top of the grey dresser
  - close the grey dresser's third drawer from the top
- id: close_dresser/dresser_grey/bottom
  task: close_dresser
  instance: dresser_grey
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the grey dresser
  - close the grey dresser's bottom drawer
- id: open_dresser/dresser_low/top
  task: open_dresser
  instance: dresser_low
  part: top
  split: test
  level: L3
  instructions:
  - open the top drawer of the low dresser
  - open the low dresser's top drawer
- id: open_dresser/dresser_low/bottom
  task: open_dresser
  instance: dresser_low
  part: bottom
  split: test
  level: L3
  instructions:
  - open the bottom drawer of the low dresser
  - open the low dresser's bottom drawer
- id: close_dresser/dresser_low/top
  task: close_dresser
  instance: dresser_low
  part: top
  split: test
  level: L3
  instructions:
  - close the top drawer of the low dresser
  - close the low dresser's top drawer
- id: close_dresser/dresser_low/bottom
  task: close_dresser
  instance: dresser_low
  part: bottom
  split: test
  level: L3
  instructions:
  - close the bottom drawer of the low dresser
  - close the low dresser's bottom drawer
- id: open_toaster_oven/toaster_oven_black/door
  task: open_toaster_oven
  instance: toaster_oven_black
  part: door
  split: test
  level: L3
  instructions:
  - open the black toaster oven
  - open up the black toaster oven
- id: open_toaster_oven/toaster_oven_silver/door
  task: open_toaster_oven
  instance: toaster_oven_silver
  part: door
  split: test
  level: L3
  instructions:
  - open the silver toaster oven
  - open up the silver toaster oven
- id: open_toaster_oven/toaster_oven_red/door
  task: open_toaster_oven
  instance: toaster_oven_red
  part: door
  split: test
  level: L3
  instructions:
  - open the red toaster oven
  - open up the red toaster oven
- id: open_toaster_oven/toaster_oven_large/door
  task: open_toaster_oven
  instance: toaster_oven_large
  part: door
  split: test
  level: L3
  instructions:
  - open the large toaster oven
  - open up the large toaster oven
- id: open_toaster_oven/toaster_oven_white/door
  task: open_toaster_oven
  instance: toaster_oven_white
  part: door
  split: test
  level: L3
  instructions:
  - open the white toaster oven
  - open up the white toaster oven
- id: open_kettle/kettle_steel/lid
  task: open_kettle
  instance: kettle_steel
  part: lid
  split: test
  level: L3
  instructions:
  - open the steel kettle
  - open up the steel kettle
- id: close_kettle/kettle_steel/lid
  task: close_kettle
  instance: kettle_steel
  part: lid
  split: test
  level: L3
  instructions:
  - close the steel kettle
  - shut the steel kettle
- id: open_kettle/kettle_white/lid
  task: open_kettle
  instance: kettle_white
  part: lid
  split: test
  level: L3
  instructions:
  - open the white kettle
  - open up the white kettle
- id: close_kettle/kettle_white/lid
  task: close_kettle
  instance: kettle_white
  part: lid
  split: test
  level: L3
  instructions:
  - close the white kettle
  - shut the white kettle
- id: open_kettle/kettle_black/lid
  task: open_kettle
  instance: kettle_black
  part: lid
  split: test
  level: L3
  instructions:
  - open the black kettle
  - open up the black kettle
- id: close_kettle/kettle_black/lid
  task: close_kettle
  instance: kettle_black
  part: lid
  split: test
  level: L3
  instructions:
  - close the black kettle
  - shut the black kettle
- id: open_kettle/kettle_red/lid
  task: open_kettle
  instance: kettle_red
  part: lid
  split: test
  level: L3
  instructions:
  - open the red kettle
  - open up the red kettle
- id: close_kettle/kettle_red/lid
  task: close_kettle
  instance: kettle_red
  part: lid
  split: test
  level: L3
  instructions:
  - close the red kettle
  - shut the red kettle
- id: open_kettle/kettle_small/lid
  task: open_kettle
  instance: kettle_small
  part: lid
  split: test
  level: L3
  instructions:
  - open the small kettle
  - open up the small kettle
- id: close_kettle/kettle_small/lid
  task: close_kettle
  instance: kettle_small
  part: lid
  split: test
  level: L3
  instructions:
  - close the small kettle
  - shut the small kettle
- id: close_safe/safe_grey/door
  task: close_safe
  instance: safe_grey
  part: door
  split: test
  level: L3
  instructions:
  - close the grey safe
  - shut the grey safe
- id: close_safe/safe_black/door
  task: close_safe
  instance: safe_black
  part: door
  split: test
  level: L3
  instructions:
  - close the black safe
  - shut the black safe
- id: close_safe/safe_small/door
  task: close_safe
  instance: safe_small
  part: door
  split: test
  level: L3
  instructions:
  - close the small safe
  - shut the small safe
- id: close_safe/safe_green/door
  task: close_safe
  instance: safe_green
  part: door
  split: test
  level: L3
  instructions:
  - close the green safe
  - shut the green safe
- id: open_suitcase/suitcase_blue/lid
  task: open_suitcase
  instance: suitcase_blue
  part: lid
  split: test
  level: L3
  instructions:
  - open the blue suitcase
  - open up the blue suitcase
- id: open_suitcase/suitcase_red/lid
  task: open_suitcase
  instance: suitcase_red
  part: lid
  split: test
  level: L3
  instructions:
  - open the red suitcase
  - open up the red suitcase
- id: open_suitcase/suitcase_black/lid
  task: open_suitcase
  instance: suitcase_black
  part: lid
  split: test
  level: L3
  instructions:
  - open the black suitcase
  - open up the black suitcase
- id: open_suitcase/suitcase_small/lid
  task: open_suitcase
  instance: suitcase_small
  part: lid
  split: test
  level: L3
  instructions:
  - open the small suitcase
  - open up the small suitcase
- id: open_suitcase/suitcase_green/lid
  task: open_suitcase
  instance: suitcase_green
  part: lid
  split: test
  level: L3
  instructions:
  - open the green suitcase
  - open up the green suitcase
- id: open_cooler/cooler_blue/lid
  task: open_cooler
  instance: cooler_blue
  part: lid
  split: test
  level: L3
  instructions:
  - open the blue cooler
  - open up the blue cooler
- id: open_cooler/cooler_red/lid
  task: open_cooler
  instance: cooler_red
  part: lid
  split: test
  level: L3
  instructions:
  - open the red cooler
  - open up the red cooler
- id: open_cooler/cooler_white/lid
  task: open_cooler
  instance: cooler_white
  part: lid
  split: test
  level: L3
  instructions:
  - open the white cooler
  - open up the white cooler
- id: open_cooler/cooler_large/lid
  task: open_cooler
  instance: cooler_large
  part: lid
  split: test
  level: L3
  instructions:
  - open the large cooler
  - open up the large cooler
- id: open_cooler/cooler_green/lid
  task: open_cooler
  instance: cooler_green
  part: lid
  split: test
  level: L3
  instructions:
  - open the green cooler
  - open up the green cooler
- id: open_mailbox/mailbox_green/door
  task: open_mailbox
  instance: mailbox_green
  part: door
  split: test
  level: L3
  instructions:
  - open the green mailbox
  - open up the green mailbox
- id: open_mailbox/mailbox_red/door
  task: open_mailbox
  instance: mailbox_red
  part: door
  split: test
  level: L3
  instructions:
  - open the red mailbox
  - open up the red mailbox
- id: open_mailbox/mailbox_black/door
  task: open_mailbox
  instance: mailbox_black
  part: door
  split: test
  level: L3
  instructions:
  - open the black mailbox
  - open up the black mailbox
- id: open_mailbox/mailbox_wide/door
  task: open_mailbox
  instance: mailbox_wide
  part: door
  split: test
  level: L3
  instructions:
  - open the wide mailbox
  - open up the wide mailbox
- id: open_tool_cabinet/tool_cabinet_grey/door
  task: open_tool_cabinet
  instance: tool_cabinet_grey
  part: door
  split: test
  level: L3
  instructions:
  - open the grey tool cabinet
  - open up the grey tool cabinet
- id: close_tool_cabinet/tool_cabinet_grey/door
  task: close_tool_cabinet
  instance: tool_cabinet_grey
  part: door
  split: test
  level: L3
  instructions:
  - close the grey tool cabinet
  - shut the grey tool cabinet
- id: open_tool_cabinet/tool_cabinet_red/door
  task: open_tool_cabinet
  instance: tool_cabinet_red
  part: door
  split: test
  level: L3
  instructions:
  - open the red tool cabinet
  - open up the red tool cabinet
- id: close_tool_cabinet/tool_cabinet_red/door
  task: close_tool_cabinet
  instance: tool_cabinet_red
  part: door
  split: test
  level: L3
  instructions:
  - close the red tool cabinet
  - shut the red tool cabinet
- id: open_tool_cabinet/tool_cabinet_tall/door
  task: open_tool_cabinet
  instance: tool_cabinet_tall
  part: door
  split: test
  level: L3
  instructions:
  - open the tall tool cabinet
  - open up the tall tool cabinet
- id: close_tool_cabinet/tool_cabinet_tall/door
  task: close_tool_cabinet
  instance: tool_cabinet_tall
  part: door
  split: test
  level: L3
  instructions:
  - close the tall tool cabinet
  - shut the tall tool cabinet
- id: open_tool_cabinet/tool_cabinet_blue/door
  task: open_tool_cabinet
  instance: tool_cabinet_blue
  part: door
  split: test
  level: L3
  instructions:
  - open the blue tool cabinet
  - open up the blue tool cabinet
- id: close_tool_cabinet/tool_cabinet_blue/door
  task: close_tool_cabinet
  instance: tool_cabinet_blue
  part: door
  split: test
  level: L3
  instructions:
  - close the blue tool cabinet
  - shut the blue tool cabinet
- id: bin_dispose_trash/bin/paper_ball
  task: bin_dispose_trash
  instance: bin
  part: lid
  items:
  - paper_ball
  split: test
  level: L4
  instructions:
  - throw the paper ball in the bin
  - dispose of the paper ball in the bin
- id: bin_dispose_trash/bin/can
  task: bin_dispose_trash
  instance: bin
  part: lid
  items:
  - can
  split: test
  level: L4
  instructions:
  - throw the can in the bin
  - dispose of the can in the bin
- id: oven_place_food/oven3/bread
  task: oven_place_food
  instance: oven3
  part: door
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the oven
  - place the bread inside the oven
- id: oven_place_food/oven3/apple
  task: oven_place_food
  instance: oven3
  part: door
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the oven
  - place the apple inside the oven
- id: drawer_store_stationery/drawer/top/pen
  task: drawer_store_stationery
  instance: drawer
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer
  - store the pen in the top drawer
- id: drawer_store_stationery/drawer/middle/eraser
  task: drawer_store_stationery
  instance: drawer
  part: middle
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the middle drawer
- id: drawer_store_stationery/drawer2/top/notebook
  task: drawer_store_stationery
  instance: drawer2
  part: top
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the grey cabinet's top drawer
- id: toolbox_store_tools/toolbox/wrench
  task: toolbox_store_tools
  instance: toolbox
  part: lid
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the toolbox
  - store the wrench in the toolbox
- id: box_store_toy/box/toy_block
  task: box_store_toy
  instance: box
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the box and close it
- id: box_store_toy/box/apple
  task: box_store_toy
  instance: box
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the box and close it
- id: microwave_heat_food/microwave/bread
  task: microwave_heat_food
  instance: microwave
  part: door
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the microwave and close it
- id: microwave_heat_food/microwave/apple
  task: microwave_heat_food
  instance: microwave
  part: door
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the microwave and close it
- id: cabinet_store_can/cabinet2/can
  task: cabinet_store_can
  instance: cabinet2
  part: door
  items:
  - can
  split: test
  level: L4
  instructions:
  - put the can in the cabinet and close the door
- id: drawer_tidy_and_close/drawer/bottom/eraser
  task: drawer_tidy_and_close
  instance: drawer
  part: bottom
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the bottom drawer and close it
- id: bread_box_store_food/bread_box/apple
  task: bread_box_store_food
  instance: bread_box
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the bread box
  - place the apple inside the bread box
- id: bread_box_store_food/bread_box/tea_bag
  task: bread_box_store_food
  instance: bread_box
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the bread box
  - place the tea bag inside the bread box
- id: bread_box_store_food/bread_box_small/apple
  task: bread_box_store_food
  instance: bread_box_small
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the small bread box
  - place the apple inside the small bread box
- id: bread_box_store_food/bread_box_small/tea_bag
  task: bread_box_store_food
  instance: bread_box_small
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the small bread box
  - place the tea bag inside the small bread box
- id: bread_box_store_food/bread_box_red/apple
  task: bread_box_store_food
  instance: bread_box_red
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the red bread box
  - place the apple inside the red bread box
- id: bread_box_store_food/bread_box_red/tea_bag
  task: bread_box_store_food
  instance: bread_box_red
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the red bread box
  - place the tea bag inside the red bread box
- id: bread_box_store_food_and_close/bread_box/apple
  task: bread_box_store_food_and_close
  instance: bread_box
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the bread box and close it
- id: bread_box_store_food_and_close/bread_box/tea_bag
  task: bread_box_store_food_and_close
  instance: bread_box
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the bread box and close it
- id: bread_box_store_food_and_close/bread_box_small/apple
  task: bread_box_store_food_and_close
  instance: bread_box_small
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the small bread box and close it
- id: bread_box_store_food_and_close/bread_box_small/tea_bag
  task: bread_box_store_food_and_close
  instance: bread_box_small
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the small bread box and close it
- id: bread_box_store_food_and_close/bread_box_red/apple
  task: bread_box_store_food_and_close
  instance: bread_box_red
  part: lid
  items:
  - apple
  split: test
  level: L4
  instructions:
  - put the apple in the red bread box and close it
- id: bread_box_store_food_and_close/bread_box_red/tea_bag
  task: bread_box_store_food_and_close
  instance: bread_box_red
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the red bread box and close it
- id: kettle_store_tea/kettle_steel/tea_bag
  task: kettle_store_tea
  instance: kettle_steel
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the steel kettle
  - place the tea bag inside the steel kettle
- id: kettle_store_tea/kettle_white/tea_bag
  task: kettle_store_tea
  instance: kettle_white
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the white kettle
  - place the tea bag inside the white kettle
- id: kettle_store_tea/kettle_black/tea_bag
  task: kettle_store_tea
  instance: kettle_black
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the black kettle
  - place the tea bag inside the black kettle
- id: kettle_store_tea/kettle_red/tea_bag
  task: kettle_store_tea
  instance: kettle_red
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the red kettle
  - place the tea bag inside the red kettle
- id: kettle_store_tea/kettle_small/tea_bag
  task: kettle_store_tea
  instance: kettle_small
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the small kettle
  - place the tea bag inside the small kettle
- id: kettle_store_tea_and_close/kettle_steel/tea_bag
  task: kettle_store_tea_and_close
  instance: kettle_steel
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the steel kettle and close it
- id: kettle_store_tea_and_close/kettle_white/tea_bag
  task: kettle_store_tea_and_close
  instance: kettle_white
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the white kettle and close it
- id: kettle_store_tea_and_close/kettle_black/tea_bag
  task: kettle_store_tea_and_close
  instance: kettle_black
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the black kettle and close it
- id: kettle_store_tea_and_close/kettle_red/tea_bag
  task: kettle_store_tea_and_close
  instance: kettle_red
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the red kettle and close it
- id: kettle_store_tea_and_close/kettle_small/tea_bag
  task: kettle_store_tea_and_close
  instance: kettle_small
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the small kettle and close it
- id: chest_store_toy/chest/toy_block
  task: chest_store_toy
  instance: chest
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the chest
  - place the toy block inside the chest
- id: chest_store_toy/chest/ball
  task: chest_store_toy
  instance: chest
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the chest
  - place the ball inside the chest
- id: chest_store_toy/chest_pine/toy_block
  task: chest_store_toy
  instance: chest_pine
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the pine chest
  - place the toy block inside the pine chest
- id: chest_store_toy/chest_pine/ball
  task: chest_store_toy
  instance: chest_pine
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the pine chest
  - place the ball inside the pine chest
- id: chest_store_toy/chest_small/toy_block
  task: chest_store_toy
  instance: chest_small
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the small chest
  - place the toy block inside the small chest
- id: chest_store_toy/chest_small/ball
  task: chest_store_toy
  instance: chest_small
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the small chest
  - place the ball inside the small chest
- id: chest_store_toy_and_close/chest/toy_block
  task: chest_store_toy_and_close
  instance: chest
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the chest and close it
- id: chest_store_toy_and_close/chest/ball
  task: chest_store_toy_and_close
  instance: chest
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the chest and close it
- id: chest_store_toy_and_close/chest_pine/toy_block
  task: chest_store_toy_and_close
  instance: chest_pine
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the pine chest and close it
- id: chest_store_toy_and_close/chest_pine/ball
  task: chest_store_toy_and_close
  instance: chest_pine
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the pine chest and close it
- id: chest_store_toy_and_close/chest_small/toy_block
  task: chest_store_toy_and_close
  instance: chest_small
  part: lid
  items:
  - toy_block
  split: test
  level: L4
  instructions:
  - put the toy block in the small chest and close it
- id: chest_store_toy_and_close/chest_small/ball
  task: chest_store_toy_and_close
  instance: chest_small
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the small chest and close it
- id: storage_bench_store_toy/storage_bench/ball
  task: storage_bench_store_toy
  instance: storage_bench
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the storage bench
  - place the ball inside the storage bench
- id: storage_bench_store_toy/storage_bench_short/ball
  task: storage_bench_store_toy
  instance: storage_bench_short
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the short storage bench
  - place the ball inside the short storage bench
- id: storage_bench_store_toy/storage_bench_grey/ball
  task: storage_bench_store_toy
  instance: storage_bench_grey
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the grey storage bench
  - place the ball inside the grey storage bench
- id: storage_bench_store_toy_and_close/storage_bench/ball
  task: storage_bench_store_toy_and_close
  instance: storage_bench
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the storage bench and close it
- id: storage_bench_store_toy_and_close/storage_bench_short/ball
  task: storage_bench_store_toy_and_close
  instance: storage_bench_short
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the short storage bench and close it
- id: storage_bench_store_toy_and_close/storage_bench_grey/ball
  task: storage_bench_store_toy_and_close
  instance: storage_bench_grey
  part: lid
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the grey storage bench and close it
- id: suitcase_store_items/suitcase_blue/notebook
  task: suitcase_store_items
  instance: suitcase_blue
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the blue suitcase
  - place the notebook inside the blue suitcase
- id: suitcase_store_items/suitcase_red/notebook
  task: suitcase_store_items
  instance: suitcase_red
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the red suitcase
  - place the notebook inside the red suitcase
- id: suitcase_store_items/suitcase_black/notebook
  task: suitcase_store_items
  instance: suitcase_black
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the black suitcase
  - place the notebook inside the black suitcase
- id: suitcase_store_items/suitcase_small/notebook
  task: suitcase_store_items
  instance: suitcase_small
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the small suitcase
  - place the notebook inside the small suitcase
- id: suitcase_store_items/suitcase_green/notebook
  task: suitcase_store_items
  instance: suitcase_green
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the green suitcase
  - place the notebook inside the green suitcase
- id: suitcase_store_items_and_close/suitcase_blue/notebook
  task: suitcase_store_items_and_close
  instance: suitcase_blue
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the blue suitcase and close it
- id: suitcase_store_items_and_close/suitcase_red/notebook
  task: suitcase_store_items_and_close
  instance: suitcase_red
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the red suitcase and close it
- id: suitcase_store_items_and_close/suitcase_black/notebook
  task: suitcase_store_items_and_close
  instance: suitcase_black
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the black suitcase and close it
- id: suitcase_store_items_and_close/suitcase_small/notebook
  task: suitcase_store_items_and_close
  instance: suitcase_small
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the small suitcase and close it
- id: suitcase_store_items_and_close/suitcase_green/notebook
  task: suitcase_store_items_and_close
  instance: suitcase_green
  part: lid
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the green suitcase and close it
- id: cooler_store_food/cooler_blue/juice_box
  task: cooler_store_food
  instance: cooler_blue
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the blue cooler
  - place the juice box inside the blue cooler
- id: cooler_store_food/cooler_red/juice_box
  task: cooler_store_food
  instance: cooler_red
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the red cooler
  - place the juice box inside the red cooler
- id: cooler_store_food/cooler_white/juice_box
  task: cooler_store_food
  instance: cooler_white
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the white cooler
  - place the juice box inside the white cooler
- id: cooler_store_food/cooler_large/juice_box
  task: cooler_store_food
  instance: cooler_large
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the large cooler
  - place the juice box inside the large cooler
- id: cooler_store_food/cooler_green/juice_box
  task: cooler_store_food
  instance: cooler_green
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the green cooler
  - place the juice box inside the green cooler
- id: cooler_store_food_and_close/cooler_blue/juice_box
  task: cooler_store_food_and_close
  instance: cooler_blue
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the blue cooler and close it
- id: cooler_store_food_and_close/cooler_red/juice_box
  task: cooler_store_food_and_close
  instance: cooler_red
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the red cooler and close it
- id: cooler_store_food_and_close/cooler_white/juice_box
  task: cooler_store_food_and_close
  instance: cooler_white
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the white cooler and close it
- id: cooler_store_food_and_close/cooler_large/juice_box
  task: cooler_store_food_and_close
  instance: cooler_large
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the large cooler and close it
- id: cooler_store_food_and_close/cooler_green/juice_box
  task: cooler_store_food_and_close
  instance: cooler_green
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the green cooler and close it
- id: filing_cabinet_store_stationery/filing_cabinet/bottom/notebook
  task: filing_cabinet_store_stationery
  instance: filing_cabinet
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the filing cabinet
  - place the notebook inside the bottom drawer of the filing cabinet
- id: filing_cabinet_store_stationery/filing_cabinet_lateral/bottom/notebook
  task: filing_cabinet_store_stationery
  instance: filing_cabinet_lateral
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the wide filing cabinet
  - place the notebook inside the bottom drawer of the wide filing cabinet
- id: filing_cabinet_store_stationery/filing_cabinet_short/bottom/notebook
  task: filing_cabinet_store_stationery
  instance: filing_cabinet_short
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the short filing cabinet
  - place the notebook inside the bottom drawer of the short filing cabinet
- id: filing_cabinet_store_stationery/filing_cabinet_blue/bottom/notebook
  task: filing_cabinet_store_stationery
  instance: filing_cabinet_blue
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the blue filing cabinet
  - place the notebook inside the bottom drawer of the blue filing cabinet
- id: filing_cabinet_store_stationery/filing_cabinet_tall/bottom/notebook
  task: filing_cabinet_store_stationery
  instance: filing_cabinet_tall
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the tall filing cabinet
  - place the notebook inside the bottom drawer of the tall filing cabinet
- id: filing_cabinet_store_stationery_and_close/filing_cabinet/bottom/notebook
  task: filing_cabinet_store_stationery_and_close
  instance: filing_cabinet
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the filing cabinet and close it
- id: filing_cabinet_store_stationery_and_close/filing_cabinet_lateral/bottom/notebook
  task: filing_cabinet_store_stationery_and_close
  instance: filing_cabinet_lateral
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the wide filing cabinet and close it
- id: filing_cabinet_store_stationery_and_close/filing_cabinet_short/bottom/notebook
  task: filing_cabinet_store_stationery_and_close
  instance: filing_cabinet_short
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the short filing cabinet and close it
- id: filing_cabinet_store_stationery_and_close/filing_cabinet_blue/bottom/notebook
  task: filing_cabinet_store_stationery_and_close
  instance: filing_cabinet_blue
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the blue filing cabinet and close it
- id: filing_cabinet_store_stationery_and_close/filing_cabinet_tall/bottom/notebook
  task: filing_cabinet_store_stationery_and_close
  instance: filing_cabinet_tall
  part: bottom
  items:
  - notebook
  split: test
  level: L4
  instructions:
  - put the notebook in the bottom drawer of the tall filing cabinet and close it
- id: desk_pedestal_store_stationery/desk_pedestal_oak/top/pen
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_oak
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the oak desk
  - place the pen inside the top drawer of the oak desk
- id: desk_pedestal_store_stationery/desk_pedestal_oak/top/eraser
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_oak
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the oak desk
  - place the eraser inside the top drawer of the oak desk
- id: desk_pedestal_store_stationery/desk_pedestal_white/top/pen
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_white
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the white desk
  - place the pen inside the top drawer of the white desk
- id: desk_pedestal_store_stationery/desk_pedestal_white/top/eraser
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_white
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the white desk
  - place the eraser inside the top drawer of the white desk
- id: desk_pedestal_store_stationery/desk_pedestal_four/top/pen
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_four
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the tall desk
  - place the pen inside the top drawer of the tall desk
- id: desk_pedestal_store_stationery/desk_pedestal_four/top/eraser
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_four
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the tall desk
  - place the eraser inside the top drawer of the tall desk
- id: desk_pedestal_store_stationery/desk_pedestal_black/top/pen
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_black
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the black desk
  - place the pen inside the top drawer of the black desk
- id: desk_pedestal_store_stationery/desk_pedestal_black/top/eraser
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_black
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the black desk
  - place the eraser inside the top drawer of the black desk
- id: desk_pedestal_store_stationery/desk_pedestal_pine/top/pen
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_pine
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the pine desk
  - place the pen inside the top drawer of the pine desk
- id: desk_pedestal_store_stationery/desk_pedestal_pine/top/eraser
  task: desk_pedestal_store_stationery
  instance: desk_pedestal_pine
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the pine desk
  - place the eraser inside the top drawer of the pine desk
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_oak/top/pen
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_oak
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the oak desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_oak/top/eraser
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_oak
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the oak desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_white/top/pen
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_white
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the white desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_white/top/eraser
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_white
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the white desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_four/top/pen
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_four
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the tall desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_four/top/eraser
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_four
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the tall desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_black/top/pen
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_black
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the black desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_black/top/eraser
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_black
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the black desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_pine/top/pen
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_pine
  part: top
  items:
  - pen
  split: test
  level: L4
  instructions:
  - put the pen in the top drawer of the pine desk and close it
- id: desk_pedestal_store_stationery_and_close/desk_pedestal_pine/top/eraser
  task: desk_pedestal_store_stationery_and_close
  instance: desk_pedestal_pine
  part: top
  items:
  - eraser
  split: test
  level: L4
  instructions:
  - put the eraser in the top drawer of the pine desk and close it
- id: kitchen_drawers_store_food/kitchen_drawers/bottom/bread
  task: kitchen_drawers_store_food
  instance: kitchen_drawers
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the drawer unit
  - place the bread inside the bottom drawer of the drawer unit
- id: kitchen_drawers_store_food/kitchen_drawers_oak/bottom/bread
  task: kitchen_drawers_store_food
  instance: kitchen_drawers_oak
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the oak drawer unit
  - place the bread inside the bottom drawer of the oak drawer unit
- id: kitchen_drawers_store_food/kitchen_drawers_deep/bottom/bread
  task: kitchen_drawers_store_food
  instance: kitchen_drawers_deep
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the deep drawer unit
  - place the bread inside the bottom drawer of the deep drawer unit
- id: kitchen_drawers_store_food/kitchen_drawers_white/bottom/bread
  task: kitchen_drawers_store_food
  instance: kitchen_drawers_white
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the white drawer unit
  - place the bread inside the bottom drawer of the white drawer unit
- id: kitchen_drawers_store_food_and_close/kitchen_drawers/bottom/bread
  task: kitchen_drawers_store_food_and_close
  instance: kitchen_drawers
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the drawer unit and close it
- id: kitchen_drawers_store_food_and_close/kitchen_drawers_oak/bottom/bread
  task: kitchen_drawers_store_food_and_close
  instance: kitchen_drawers_oak
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the oak drawer unit and close it
- id: kitchen_drawers_store_food_and_close/kitchen_drawers_deep/bottom/bread
  task: kitchen_drawers_store_food_and_close
  instance: kitchen_drawers_deep
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the deep drawer unit and close it
- id: kitchen_drawers_store_food_and_close/kitchen_drawers_white/bottom/bread
  task: kitchen_drawers_store_food_and_close
  instance: kitchen_drawers_white
  part: bottom
  items:
  - bread
  split: test
  level: L4
  instructions:
  - put the bread in the bottom drawer of the white drawer unit and close it
- id: dresser_store_toy/dresser_walnut/bottom/ball
  task: dresser_store_toy
  instance: dresser_walnut
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the walnut dresser
  - place the ball inside the bottom drawer of the walnut dresser
- id: dresser_store_toy/dresser_white/bottom/ball
  task: dresser_store_toy
  instance: dresser_white
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the white dresser
  - place the ball inside the bottom drawer of the white dresser
- id: dresser_store_toy/dresser_grey/bottom/ball
  task: dresser_store_toy
  instance: dresser_grey
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the grey dresser
  - place the ball inside the bottom drawer of the grey dresser
- id: dresser_store_toy/dresser_low/bottom/ball
  task: dresser_store_toy
  instance: dresser_low
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the low dresser
  - place the ball inside the bottom drawer of the low dresser
- id: dresser_store_toy_and_close/dresser_walnut/bottom/ball
  task: dresser_store_toy_and_close
  instance: dresser_walnut
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the walnut dresser and close it
- id: dresser_store_toy_and_close/dresser_white/bottom/ball
  task: dresser_store_toy_and_close
  instance: dresser_white
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the white dresser and close it
- id: dresser_store_toy_and_close/dresser_grey/bottom/ball
  task: dresser_store_toy_and_close
  instance: dresser_grey
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the grey dresser and close it
- id: dresser_store_toy_and_close/dresser_low/bottom/ball
  task: dresser_store_toy_and_close
  instance: dresser_low
  part: bottom
  items:
  - ball
  split: test
  level: L4
  instructions:
  - put the ball in the bottom drawer of the low dresser and close it
- id: tool_chest_store_tools/tool_chest/bottom/wrench
  task: tool_chest_store_tools
  instance: tool_chest
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the tool chest
  - place the wrench inside the bottom drawer of the tool chest
- id: tool_chest_store_tools/tool_chest/bottom/screwdriver
  task: tool_chest_store_tools
  instance: tool_chest
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the tool chest
  - place the screwdriver inside the bottom drawer of the tool chest
- id: tool_chest_store_tools/tool_chest_narrow/bottom/wrench
  task: tool_chest_store_tools
  instance: tool_chest_narrow
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the narrow tool chest
  - place the wrench inside the bottom drawer of the narrow tool chest
- id: tool_chest_store_tools/tool_chest_narrow/bottom/screwdriver
  task: tool_chest_store_tools
  instance: tool_chest_narrow
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the narrow tool chest
  - place the screwdriver inside the bottom drawer of the narrow tool chest
- id: tool_chest_store_tools/tool_chest_black/bottom/wrench
  task: tool_chest_store_tools
  instance: tool_chest_black
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the black tool chest
  - place the wrench inside the bottom drawer of the black tool chest
- id: tool_chest_store_tools/tool_chest_black/bottom/screwdriver
  task: tool_chest_store_tools
  instance: tool_chest_black
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the black tool chest
  - place the screwdriver inside the bottom drawer of the black tool chest
- id: tool_chest_store_tools/tool_chest_wide/bottom/wrench
  task: tool_chest_store_tools
  instance: tool_chest_wide
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the wide tool chest
  - place the wrench inside the bottom drawer of the wide tool chest
- id: tool_chest_store_tools/tool_chest_wide/bottom/screwdriver
  task: tool_chest_store_tools
  instance: tool_chest_wide
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the wide tool chest
  - place the screwdriver inside the bottom drawer of the wide tool chest
- id: tool_chest_store_tools_and_close/tool_chest/bottom/wrench
  task: tool_chest_store_tools_and_close
  instance: tool_chest
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest/bottom/screwdriver
  task: tool_chest_store_tools_and_close
  instance: tool_chest
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest_narrow/bottom/wrench
  task: tool_chest_store_tools_and_close
  instance: tool_chest_narrow
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the narrow tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest_narrow/bottom/screwdriver
  task: tool_chest_store_tools_and_close
  instance: tool_chest_narrow
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the narrow tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest_black/bottom/wrench
  task: tool_chest_store_tools_and_close
  instance: tool_chest_black
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the black tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest_black/bottom/screwdriver
  task: tool_chest_store_tools_and_close
  instance: tool_chest_black
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the black tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest_wide/bottom/wrench
  task: tool_chest_store_tools_and_close
  instance: tool_chest_wide
  part: bottom
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the bottom drawer of the wide tool chest and close it
- id: tool_chest_store_tools_and_close/tool_chest_wide/bottom/screwdriver
  task: tool_chest_store_tools_and_close
  instance: tool_chest_wide
  part: bottom
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the bottom drawer of the wide tool chest and close it
- id: trashcan_store_trash/trashcan/paper_ball
  task: trashcan_store_trash
  instance: trashcan
  part: lid
  items:
  - paper_ball
  split: test
  level: L4
  instructions:
  - put the paper ball in the trash can
  - place the paper ball inside the trash can
- id: trashcan_store_trash/trashcan/bottle
  task: trashcan_store_trash
  instance: trashcan
  part: lid
  items:
  - bottle
  split: test
  level: L4
  instructions:
  - put the bottle in the trash can
  - place the bottle inside the trash can
- id: trashcan_store_trash/trashcan/juice_box
  task: trashcan_store_trash
  instance: trashcan
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the trash can
  - place the juice box inside the trash can
- id: trashcan_store_trash/trashcan/tea_bag
  task: trashcan_store_trash
  instance: trashcan
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the trash can
  - place the tea bag inside the trash can
- id: trashcan_store_trash_and_close/trashcan/paper_ball
  task: trashcan_store_trash_and_close
  instance: trashcan
  part: lid
  items:
  - paper_ball
  split: test
  level: L4
  instructions:
  - put the paper ball in the trash can and close it
- id: trashcan_store_trash_and_close/trashcan/bottle
  task: trashcan_store_trash_and_close
  instance: trashcan
  part: lid
  items:
  - bottle
  split: test
  level: L4
  instructions:
  - put the bottle in the trash can and close it
- id: trashcan_store_trash_and_close/trashcan/juice_box
  task: trashcan_store_trash_and_close
  instance: trashcan
  part: lid
  items:
  - juice_box
  split: test
  level: L4
  instructions:
  - put the juice box in the trash can and close it
- id: trashcan_store_trash_and_close/trashcan/tea_bag
  task: trashcan_store_trash_and_close
  instance: trashcan
  part: lid
  items:
  - tea_bag
  split: test
  level: L4
  instructions:
  - put the tea bag in the trash can and close it
- id: toolbox_store_tools_and_close/toolbox/wrench
  task: toolbox_store_tools_and_close
  instance: toolbox
  part: lid
  items:
  - wrench
  split: test
  level: L4
  instructions:
  - put the wrench in the toolbox and close it
- id: toolbox_store_tools_and_close/toolbox/screwdriver
  task: toolbox_store_tools_and_close
  instance: toolbox
  part: lid
  items:
  - screwdriver
  split: test
  level: L4
  instructions:
  - put the screwdriver in the toolbox and close it
- id: bin_store_trash_and_close/bin/paper_ball
  task: bin_store_trash_and_close
  instance: bin
  part: lid
  items:
  - paper_ball
  split: test
  level: L4
  instructions:
  - put the paper ball in the bin and close it
- id: bin_store_trash_and_close/bin/can
  task: bin_store_trash_and_close
  instance: bin
  part: lid
  items:
  - can
  split: test
  level: L4
  instructions:
  - put the can in the bin and close it
- id: bin_store_trash_and_close/bin/bottle
  task: bin_store_trash_and_close
  instance: bin
  part: lid
  items:
  - bottle
  split: test
  level: L4
  instructions:
  - put the bottle in the bin and close it
scenery:
  kitchen: kitchen
  storage: storage
  office: office
  tool: tool
