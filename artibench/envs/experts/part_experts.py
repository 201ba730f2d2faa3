"""The tuned versions of the part experts, registered by id (``name@version``, stored with every demo).

Each expert class registers its first version itself (``@register_expert``); a later version is the
same class with another config, registered here. The long-horizon ``chain`` expert composes these.
"""

from dataclasses import replace

from artibench.envs.experts.base import register_expert
from artibench.envs.experts.drawer_expert import DrawerExpert, DrawerExpertConfig
from artibench.envs.experts.hinge_expert import HingeExpertConfig, HingePushExpert
from artibench.envs.experts.hinge_pull import HingePullConfig, HingePullExpert

# the configs that later versions change one or two settings of
_PULL = HingePullConfig(finger_axis=1.0, posture_restarts=16)
_SIDE_PULL = HingePullConfig(finger_axis=1.0, posture_restarts=16, ik_restarts=24, target_fraction=0.65,
                             min_fraction=0.55, hand_turn=0.5, arc_step_deg=1.0, retreat_home=(0.5, 1.0, 2.0))
_DRAWER_CLOSE = DrawerExpertConfig(target_fraction=-0.02, approach_pitch_deg=35.0, finger_axis=-1.0,
                                   posture_restarts=16, release_at_end=True)
_DOOR_PUSH = HingeExpertConfig(ik_restarts=12, clear_door_margin=0.02)
_TILTED_PUSH = HingeExpertConfig(ik_restarts=12, lid_press_pitch_deg=40.0)

#: expert id → (class, config) of each tuned version
VERSIONS = {
    # the finger axis fixed (TCP y down): every demo in the same wrist mode, which a policy can
    # learn; @1 splits demos between two wrist modes by the random initial pose (docs/TRAINING.md)
    "drawer_ik@2": (DrawerExpert, DrawerExpertConfig(finger_axis=-1.0)),
    # the suite's drawer opening: @2's finger axis, approached 35° downward, the pre-grasp in the
    # posture nearest the rest pose. @2 held its fixed sign but its IK, seeded at the random pose,
    # clamped bottom handles at joint 5's limit and split them across it (±2.9 rad); 35° keeps
    # joint 5 off its limit (docs/TUNING.md, "Experts")
    "drawer_ik@3": (DrawerExpert, DrawerExpertConfig(finger_axis=-1.0, approach_pitch_deg=35.0,
                                                            posture_restarts=16)),
    # pushes 2 % past home so the drawer seats against its limit; approaches 30° downward, which keeps
    # joint 6 inside its range for handles near the base (steeper, the fingers slip; docs/TUNING.md,
    # "Experts")
    "drawer_close_ik@1": (DrawerExpert, DrawerExpertConfig(target_fraction=-0.02, approach_pitch_deg=30.0)),
    # the suite's drawer closing: @1 with drawer_ik@3's hand (finger axis down, 35°, the pre-grasp
    # posture nearest rest): one wrist mode per task (@1 split its demos in two; bench/suite_experts.py)
    "drawer_close_ik@2": (DrawerExpert, DrawerExpertConfig(target_fraction=-0.02, approach_pitch_deg=35.0,
                                                                  finger_axis=-1.0, posture_restarts=16)),
    # @2 letting go of the handle once the drawer is shut: the closed fingers could lever a bottom
    # drawer back open (docs/BENCHMARKS.md, "Other expert choices")
    "drawer_close_ik@3": (DrawerExpert, _DRAWER_CLOSE),
    # @3 approached 20° downward, not 35°, for handles 0.6 m high or more (suite_envs.HIGH_DRAWER): the
    # push of a deep unit's top drawer (0.68 m high, 0.67 m out) left the arm's reach at 35°
    # (organizer 27/50 and 32/50, parts cabinet 37/50 and 42/50); also every filing cabinet drawer,
    # whose bottom one slipped out of @3's fingers (suite_envs.CATEGORY_EXPERT; docs/TUNING.md, "Experts")
    "drawer_close_ik@4": (DrawerExpert, replace(_DRAWER_CLOSE, approach_pitch_deg=20.0)),
    # @1 plus perturbed IK seeds where both plain seeds fail (the suite's door and lid closing)
    "hinge_push@2": (HingePushExpert, HingeExpertConfig(ik_restarts=12)),
    # the suite's lid closing (the laptop): @2 with the finger axis fixed (along world x, the hand
    # pressing from above), so every demo holds one wrist mode (@2 picked the sign nearest the random
    # initial hand, which split the demos in two; bench/suite_experts.py)
    "hinge_push@4": (HingePushExpert, HingeExpertConfig(ik_restarts=12, finger_axis=1.0)),
    # version 2, its move to the pre-push pose routed round the door where the direct move would
    # strike it and swing the door open (docs/BENCHMARKS.md, "Other expert choices")
    "hinge_push@3": (HingePushExpert, _DOOR_PUSH),
    # @3 pressing a side door no higher than 0.55 m (not 0.65 m): a wall cabinet's door hangs from
    # 0.45 m up, and @3's press at 0.65 m left the arm's reach near the end of the arc (40–46/50,
    # ik_unreachable:push; suite_envs.CATEGORY_EXPERT, docs/TUNING.md "Experts")
    "hinge_push@5": (HingePushExpert, replace(_DOOR_PUSH, push_height=(0.35, 0.55))),
    # @2 with the hand tilted 40° off vertical when pressing a lid (a raised toilet seat's front
    # rim stands beyond a straight-down hand's reach)
    "hinge_push_tilted@1": (HingePushExpert, _TILTED_PUSH),
    # @1 pressing a lid at 80 % of its depth from the hinge, not 60 %: nearer its front edge the press
    # has the leverage to seat a lid on a block (small printer 7/50 with @1, its lid stopping short of
    # shut; suite_envs.LID_TILT_HEIGHT, docs/TUNING.md "Experts")
    "hinge_push_tilted@2": (HingePushExpert, replace(_TILTED_PUSH, width_fraction=0.8)),
    # a chain's oven door, which the pull leaves 55–60 % open (where the arm passing to the item
    # and back over the door struck its top edge), pressed down by its outer face to 95 %
    "hinge_press_open@1": (HingePushExpert, HingeExpertConfig(ik_restarts=12, press_open_to=0.95)),
    # the suite's door and lid opening: the finger axis tilted up and the pre-grasp in the posture
    # nearest the rest pose, so every demo of a task holds one wrist mode (@1: two, by the random
    # initial pose; bench/suite_experts.py, docs/BENCHMARKS.md "One wrist mode per task")
    "hinge_pull@2": (HingePullExpert, _PULL),
    # @2 approached 45° downward about the bar, not 30°: the dishwasher's door slipped out of @2's
    # fingers as it fell open (26–47/50, grasp_lost); neutral on the oven, toaster oven and mailbox
    # (16/16 each either way; suite_envs.CATEGORY_EXPERT, docs/TUNING.md "Experts")
    "hinge_pull@3": (HingePullExpert, replace(_PULL, approach_pitch_deg=45.0)),
    # a chain's lid opening: to 60 % of the range (a lid opened further stands so high that taking
    # its tab again to close it is out of reach), and the arc may end from 52 % where the arm runs
    # out of reach (revolute_open@1 asks for 50 %; a long lid such as the toolbox's needs it)
    "hinge_pull_reach@1": (HingePullExpert, HingePullConfig(target_fraction=0.6, min_fraction=0.52)),
    # a chain closes the lid it opened by taking the tab again and swinging it back down its arc,
    # 3 % into the stop (hinge_push@1 presses lids from above, out of reach once they stand open)
    "hinge_close_pull@1": (HingePullExpert, HingePullConfig(closing=True, target_fraction=-0.03,
                                                                   min_fraction=0.05)),
    # a chain's side door (microwave, cabinet): @2's hand (the finger axis toward the free edge, the
    # approach turned 30° toward it) to 65 % of the range, the arc allowed to end from 55 % (the
    # pushing expert below shuts it again from there; opened wider, its outer face is out of reach);
    # the hand turns by half the door's turn along the arc: a fixed hand lets the pull drag the bar
    # toward one finger until the grasp is lost, a rigid grasp (all of the turn) leaves the retreat
    # out of reach (bench/suite_experts.py counts both)
    "hinge_pull_side@1": (HingePullExpert, HingePullConfig(finger_axis=1.0, posture_restarts=16, ik_restarts=24,
                                                                  target_fraction=0.65, min_fraction=0.55,
                                                                  hand_turn=0.5)),
    # version 2: the arc at 1° per step instead of 2° (at 2°, a wide cabinet door's load on the bar
    # left one finger without contact force near half open, and the grasp read lost); where backing
    # off the handle along the approach axis leaves the arm's reach (a body standing far aside),
    # backing off turned toward the arm's base. docs/BENCHMARKS.md "Side-door chains"
    "hinge_pull_side@2": (HingePullExpert, _SIDE_PULL),
    # the suite's right-hinged side doors: @2 approached 45° toward the free edge (not 30°) with the
    # finger axis turned away from it. On them @2's grasp put the wrist flex (joint 6) at its limit,
    # 3.75 rad, so the arc's first step was out of reach: washing machine 19/50, wardrobe 27/50
    # (suite_envs.SIDE_DOOR_PULL; docs/TUNING.md, "Experts")
    "hinge_pull_side@3": (HingePullExpert, replace(_SIDE_PULL, finger_axis=-1.0, approach_pitch_deg=45.0)),
    # the suite's left-hinged side doors: @2 approached 45° toward the free edge, not 30° (the finger
    # axis still toward it): @2's arc left the arm's reach on 4–16 % of seeds (washing machine 42/50,
    # tool cabinet 43/50; suite_envs.SIDE_DOOR_PULL, docs/TUNING.md "Experts")
    "hinge_pull_side@4": (HingePullExpert, replace(_SIDE_PULL, approach_pitch_deg=45.0)),
    # a chain's side door, shut after the item went in: the hand starts inside the opening, so its
    # move to the door's outer face goes round the free edge, 20 cm beyond it; pressed at 75 % of
    # the width from the hinge and from 6 cm off it, where the pre-push pose beside a door 65° open
    # stays in reach (nearer the hinge or further off, it can leave it). docs/BENCHMARKS.md
    # "Side-door chains"
    "hinge_push_side@1": (HingePushExpert, HingeExpertConfig(ik_restarts=12, round_free_edge=0.2,
                                                                    width_fraction=0.75, pre_distance=0.06)),
}

for _id, (_cls, _config) in VERSIONS.items():
    register_expert(_id, _config)(_cls)
