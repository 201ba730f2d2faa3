"""Write ``artibench/datasets/suites/artibench.yaml``, the paper-scale suite, from ArtiBench-S and
the tables below.

    python scripts/make_artibench_suite.py [--check]

ArtiBench-S's categories, instances, tasks and variations are copied as they are (same ids), and
the generated categories (``artibench/envs/assets/generators.py``) add the rest. The tables name
each category's instances (parameter sets), its parts, the primitives its part experts perform at
or near 95 % (docs/SUITE.md, "ArtiBench") and its level. ``--check`` exits non-zero when the
committed file differs from what the tables make (a test runs it).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from artibench.envs.assets.generators import GENERATORS, expand

ROOT = Path(__file__).resolve().parents[1]
SUITES = ROOT / "artibench" / "datasets" / "suites"
OUT = SUITES / "artibench.yaml"
DRAWER_PARTS = {2: ["top", "bottom"], 3: ["top", "middle", "bottom"],
                4: ["top", "upper_middle", "lower_middle", "bottom"]}
SHORT = {p: [{"primitive": p, "target": "articulated"}] for p in ("open", "close")}
STORE = [{"primitive": "open", "target": "articulated"}, {"primitive": "pick", "target": "item"},
         {"primitive": "place", "target": "articulated"}]
STORE_CLOSE = [*STORE, {"primitive": "close", "target": "articulated"}]

# category → (nouns, primitives the experts do, training instance's params or None for a test-only
# (L3) category, {instance suffix: (words, params)} of the other instances)
CATEGORIES: dict[str, tuple[list[str], list[str], dict | None, dict[str, tuple[list[str], dict]]]] = {
    # ------------------------------------------------ trained categories (L0, L1 and L2)
    "filing_cabinet": (["filing cabinet", "cabinet"], ["open", "close"], {}, {
        "lateral": (["wide"], {"n_drawers": 2, "width": 0.60}),
        "short": (["short"], {"n_drawers": 2, "drawer_height": 0.16}),
        "blue": (["blue"], {"color": [0.25, 0.35, 0.55]}),
        "tall": (["tall"], {"n_drawers": 4, "drawer_height": 0.13})}),
    "tool_chest": (["tool chest", "chest"], ["open", "close"], {}, {
        "narrow": (["narrow"], {"width": 0.46}),
        "black": (["black"], {"n_drawers": 3, "color": [0.12, 0.12, 0.13]}),
        "wide": (["wide"], {"width": 0.76})}),
    "kitchen_drawers": (["drawer unit", "kitchen unit"], ["open", "close"], {}, {
        "oak": (["oak"], {"width": 0.50, "color": [0.62, 0.47, 0.30]}),
        "deep": (["deep"], {"n_drawers": 2, "drawer_height": 0.16}),
        "white": (["white"], {"color": [0.96, 0.96, 0.96]})}),
    "dishwasher": (["dishwasher"], ["open"], {}, {
        "slim": (["slim"], {"width": 0.46}),
        "black": (["black"], {"color": [0.15, 0.15, 0.16]})}),
    "washing_machine": (["washing machine", "washer"], ["open", "close"], {}, {
        "grey": (["grey"], {"color": [0.60, 0.62, 0.64]}),
        "right": (["compact"], {"width": 0.50, "height": 0.50, "hinge": "right"})}),
    "wardrobe": (["wardrobe", "closet"], ["open", "close"], {}, {
        "white": (["white"], {"color": [0.93, 0.93, 0.92], "hinge": "right"}),
        "narrow": (["narrow"], {"width": 0.48})}),
    "wall_cabinet": (["wall cabinet", "cupboard"], ["open", "close"], {}, {
        "left": (["green"], {"hinge": "left", "color": [0.45, 0.60, 0.45]}),
        "wide": (["wide"], {"width": 0.56})}),
    "bread_box": (["bread box", "bread bin"], ["open", "close"], {}, {
        "small": (["small"], {"width": 0.32, "height": 0.15}),
        "red": (["red"], {"color": [0.70, 0.15, 0.12]})}),
    "storage_bench": (["storage bench", "bench"], ["open"], {}, {
        "short": (["short"], {"width": 0.56}),
        "grey": (["grey"], {"color": [0.55, 0.56, 0.58]})}),
    "printer": (["printer"], ["open", "close"], {}, {
        "black": (["black"], {"color": [0.16, 0.16, 0.17]}),
        "small": (["small"], {"width": 0.36, "height": 0.14})}),
    "chest": (["chest", "trunk"], ["open"], {}, {
        "pine": (["pine"], {"color": [0.80, 0.65, 0.42]}),
        "small": (["small"], {"width": 0.44, "height": 0.18})}),
    # ------------------------------------------------ test-only categories (L3)
    "desk_pedestal": (["desk", "pedestal"], ["open", "close"], None, {
        "oak": (["oak"], {}), "white": (["white"], {"color": [0.92, 0.92, 0.90], "handle": "knob"}),
        "four": (["tall"], {"n_drawers": 4}),
        "black": (["black"], {"n_drawers": 4, "color": [0.14, 0.14, 0.15]}),
        "pine": (["pine"], {"n_drawers": 4, "width": 0.50, "color": [0.80, 0.65, 0.42]})}),
    "organizer": (["organizer", "organiser"], ["open", "close"], None, {
        "white": (["white"], {}), "grey": (["grey"], {"n_drawers": 2, "color": [0.55, 0.56, 0.58]}),
        "tall": (["tall"], {"n_drawers": 4}),
        "black": (["black"], {"n_drawers": 4, "color": [0.14, 0.14, 0.15]}),
        "pine": (["pine"], {"color": [0.80, 0.65, 0.42]})}),
    "parts_cabinet": (["parts cabinet", "cabinet"], ["open", "close"], None, {
        "blue": (["blue"], {}), "red": (["red"], {"color": [0.70, 0.15, 0.12]}),
        "tall": (["tall"], {"n_drawers": 4}),
        "green": (["green"], {"n_drawers": 4, "color": [0.25, 0.50, 0.30]})}),
    "dresser": (["dresser", "chest of drawers"], ["open", "close"], None, {
        "walnut": (["walnut"], {}), "white": (["white"], {"color": [0.92, 0.92, 0.90], "n_drawers": 4,
                                                           "drawer_height": 0.13}),
        "grey": (["grey"], {"n_drawers": 4, "drawer_height": 0.13, "color": [0.55, 0.56, 0.58]}),
        "low": (["low"], {"n_drawers": 2, "width": 0.72})}),
    "toaster_oven": (["toaster oven", "toaster"], ["open"], None, {
        "black": (["black"], {}), "silver": (["silver"], {"color": [0.75, 0.75, 0.77]}),
        "red": (["red"], {"color": [0.70, 0.15, 0.12]}), "large": (["large"], {"width": 0.52}),
        "white": (["white"], {"color": [0.93, 0.93, 0.92]})}),
    "kettle": (["kettle"], ["open", "close"], None, {
        "steel": (["steel"], {}), "white": (["white"], {"color": [0.93, 0.93, 0.92]}),
        "black": (["black"], {"color": [0.12, 0.12, 0.13]}), "red": (["red"], {"color": [0.70, 0.15, 0.12]}),
        "small": (["small"], {"width": 0.16, "height": 0.18})}),
    "safe": (["safe"], ["close"], None, {
        "grey": (["grey"], {}), "black": (["black"], {"hinge": "left", "color": [0.12, 0.12, 0.13]}),
        "small": (["small"], {"size": 0.32}), "green": (["green"], {"color": [0.25, 0.40, 0.30]})}),
    "suitcase": (["suitcase", "case"], ["open"], None, {
        "blue": (["blue"], {}), "red": (["red"], {"color": [0.65, 0.12, 0.12]}),
        "black": (["black"], {"color": [0.12, 0.12, 0.13]}), "small": (["small"], {"width": 0.42}),
        "green": (["green"], {"color": [0.25, 0.45, 0.30]})}),
    "cooler": (["cooler", "cool box"], ["open"], None, {
        "blue": (["blue"], {}), "red": (["red"], {"color": [0.75, 0.15, 0.12]}),
        "white": (["white"], {"color": [0.95, 0.95, 0.95]}), "large": (["large"], {"width": 0.56}),
        "green": (["green"], {"color": [0.25, 0.50, 0.30]})}),
    "mailbox": (["mailbox", "letter box"], ["open"], None, {
        "green": (["green"], {}), "red": (["red"], {"color": [0.70, 0.15, 0.12]}),
        "black": (["black"], {"color": [0.12, 0.12, 0.13]}), "wide": (["wide"], {"width": 0.44})}),
    "tool_cabinet": (["tool cabinet", "cabinet"], ["open", "close"], None, {
        "grey": (["grey"], {}), "red": (["red"], {"hinge": "right", "color": [0.70, 0.15, 0.12]}),
        "tall": (["tall"], {"height": 0.95}), "blue": (["blue"], {"color": [0.25, 0.35, 0.55]})}),
}
#: the part a training instance's training variation uses, per primitive (the rest are L1)
TRAIN_PARTS = {"filing_cabinet": {"open": "top", "close": "bottom"},
               "tool_chest": {"open": "top", "close": "bottom"},
               "kitchen_drawers": {"open": "top", "close": "top"}}
#: rigid items the chains add to ArtiBench-S's (graspable: under the Panda's 8 cm)
ITEMS = {"tea_bag": ("food", {"shape": "box", "size": [0.06, 0.04, 0.02]}),
         "juice_box": ("food", {"shape": "box", "size": [0.06, 0.04, 0.08]}),
         "ball": ("toy", {"shape": "sphere", "size": [0.03]}),
         "screwdriver": ("tool", {"shape": "cylinder", "size": [0.012, 0.15]}),
         "stapler": ("stationery", {"shape": "box", "size": [0.12, 0.035, 0.04]}),
         "bottle": ("trash", {"shape": "cylinder", "size": [0.025, 0.12]})}
#: long-horizon chains, two tasks per container category (store; store and close): its instances,
#: the parts an item goes into (all, for a lidded one) and the items. Side and bottom doors are left
#: out: chain@1 fell below 95 % on the generated ones (docs/SUITE.md, "ArtiBench")
CHAINS: dict[str, tuple[str, list[str] | None, list[str], tuple[bool, ...]]] = {
    "bread_box": ("food", None, ["apple", "tea_bag"], (False, True)),
    "kettle": ("tea", None, ["tea_bag"], (False, True)),
    "chest": ("toy", None, ["toy_block", "ball"], (False, True)),
    "storage_bench": ("toy", None, ["ball"], (False, True)),
    "suitcase": ("items", None, ["notebook"], (False, True)),
    "cooler": ("food", None, ["juice_box"], (False, True)),
    "filing_cabinet": ("stationery", ["bottom"], ["notebook"], (False, True)),
    "desk_pedestal": ("stationery", ["top"], ["pen", "eraser"], (False, True)),
    "kitchen_drawers": ("food", ["bottom"], ["bread"], (False, True)),
    "dresser": ("toy", ["bottom"], ["ball"], (False, True)),
    "tool_chest": ("tools", ["bottom"], ["wrench", "screwdriver"], (False, True)),
    "trashcan": ("trash", None, ["paper_ball", "bottle", "juice_box", "tea_bag"], (False, True)),
    # ArtiBench-S's toolbox and bin, stored into and closed (S stores into them only)
    "toolbox": ("tools", None, ["wrench", "screwdriver"], (True,)),
    "bin": ("trash", None, ["paper_ball", "can", "bottle"], (True,)),
}


def _parts(cat: str, params: dict) -> list[dict]:
    builder, full = expand(cat, params)
    if builder == "drawer_cabinet":
        return [{"id": name, "joint": f"drawer_{k}_joint", "articulation": "prismatic", "axis": [1, 0, 0]}
                for k, name in enumerate(DRAWER_PARTS[full["n_drawers"]])]
    part = "lid" if full["hinge"] == "back_top" else "door"
    axis = [0, 0, 1] if full["hinge"] in ("left", "right") else [0, 1, 0]
    return [{"id": part, "joint": f"{part}_joint", "articulation": "revolute", "axis": axis}]


def _instruction(primitive: str, part: str, words: list[str], noun: str, parts: list[dict]) -> list[str]:
    obj = " ".join([*words, noun])
    if len(parts) == 1:
        verb = {"open": ["open the", "open up the"], "close": ["close the", "shut the"]}[primitive]
        return [f"{v} {obj}" for v in verb]
    # a stack's inner drawers by their place from the top: "lower" alone reads as a motion ("lower the lid")
    inner = {"upper_middle": "second drawer from the top", "lower_middle": "third drawer from the top"}
    drawer = inner.get(part, f"{part} drawer")
    return [f"{primitive} the {drawer} of the {obj}", f"{primitive} the {obj}'s {drawer}"]


def build() -> dict:
    doc = yaml.safe_load((SUITES / "artibench-s.yaml").read_text())
    doc["suite"] = "artibench"
    train, l0, l1, l2, l3, long_ = [], [], [], [], [], []
    tasks: set[str] = set()
    for v in doc["variations"]:
        (train if v["split"] == "train" else long_ if v.get("level") == "L4" else
         l0 if v.get("level") == "L0" else {"L1": l1, "L2": l2, "L3": l3}[v["level"]]).append(v)
    for cat, (nouns, prims, train_params, others) in CATEGORIES.items():
        drawers = GENERATORS[cat].builder == "drawer_cabinet"
        # a drawer unit is also called by its drawers ("open the top drawer"), as ArtiBench-S's cabinets are
        doc["categories"].append({"id": cat, "asset": cat, "articulation": "prismatic" if drawers else "revolute",
                                  "domain": GENERATORS[cat].domain, "nouns": nouns + ["drawer"] * drawers})
        instances = ([(cat, [], train_params)] if train_params is not None else []) + \
                    [(f"{cat}_{k}", words, p) for k, (words, p) in others.items()]
        for iid, words, params in instances:
            parts = _parts(cat, params)
            doc["instances"].append({"id": iid, "category": cat, **({"words": words} if words else {}),
                                     "params": params, "parts": parts})
            trained = train_params is not None and iid == cat
            for prim in prims:
                # a trained category's tasks are one per instance, as ArtiBench-S's are; a test-only
                # category's, one per primitive over its instances
                task = f"{prim}_{iid}" if train_params is not None else f"{prim}_{cat}"
                if task not in tasks:
                    tasks.add(task)
                    doc["tasks"].append({"id": task, "horizon": "short", "steps": SHORT[prim]})
                chosen = TRAIN_PARTS.get(cat, {}).get(prim, parts[0]["id"])
                for part in parts:
                    vid = f"{task}/{iid}/{part['id']}"
                    entry = {"id": vid, "task": task, "instance": iid, "part": part["id"]}
                    instr = _instruction(prim, part["id"], words, nouns[0], parts)
                    if trained and part["id"] == chosen:
                        train.append({**entry, "split": "train", "instructions": instr})
                        l0.append({"id": f"{vid}@L0", "base": vid, "split": "test", "level": "L0"})
                    else:
                        level = "L1" if trained else "L2" if train_params is not None else "L3"
                        {"L1": l1, "L2": l2, "L3": l3}[level].append(
                            {**entry, "split": "test", "level": level, "instructions": instr})
    long_ += _chains(doc)
    # an L1 part is one no training variation uses, whatever the primitive
    used = {(v["instance"], v["part"]) for v in train}
    l1 = [v for v in l1 if (v["instance"], v["part"]) not in used]
    doc["variations"] = train + l0 + l1 + l2 + l3 + long_
    # every scene in its domain's room (ArtiBench-S's stand on the bare floor)
    doc["scenery"] = {"kitchen": "kitchen", "storage": "storage", "office": "office", "tool": "tool"}
    return doc


def _chains(doc: dict) -> list[dict]:
    """The chain tasks of ``CHAINS`` (appended to ``doc``'s) and their variations."""
    for iid, (cat, params) in ITEMS.items():
        doc["instances"].append({"id": iid, "category": cat, "params": params, "parts": []})
    instances = {i["id"]: i for i in doc["instances"]}
    nouns = {c["id"]: (c.get("nouns") or [c["id"].replace("_", " ")])[0] for c in doc["categories"]}
    out = []
    for cat, (what, parts, items, closes) in CHAINS.items():
        for close in closes:
            task = f"{cat}_store_{what}" + ("_and_close" if close else "")
            doc["tasks"].append({"id": task, "horizon": "long", "steps": STORE_CLOSE if close else STORE})
            for inst in (i for i in doc["instances"] if i["category"] == cat):
                obj = " ".join([*inst.get("words", []), nouns[cat]])
                for part in [p["id"] for p in inst["parts"] if parts is None or p["id"] in parts]:
                    into = f"the {part.replace('_', ' ')} drawer of the {obj}" if parts else f"the {obj}"
                    for item in items:
                        noun = item.replace("_", " ")
                        instr = ([f"put the {noun} in {into} and close it"] if close else
                                 [f"put the {noun} in {into}", f"place the {noun} inside {into}"])
                        vid = f"{task}/{inst['id']}" + (f"/{part}" if parts else "") + f"/{item}"
                        assert item in instances, item
                        out.append({"id": vid, "task": task, "instance": inst["id"], "part": part, "items": [item],
                                    "split": "test", "level": "L4", "instructions": instr})
    return out


def render(doc: dict) -> str:
    head = ("# ArtiBench: the paper-scale suite, written by scripts/make_artibench_suite.py from\n"
            "# artibench-s.yaml and the script's tables; edit those, not this file.\n")
    return head + yaml.safe_dump(doc, sort_keys=False, width=120, allow_unicode=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if the committed file is not what the tables make")
    args = ap.parse_args()
    text = render(build())
    if args.check:
        if not OUT.is_file() or OUT.read_text() != text:
            sys.exit(f"{OUT}: differs from what scripts/make_artibench_suite.py makes; rerun it")
        return
    OUT.write_text(text)
    from artibench.datasets.suite import load_suite

    c = load_suite(OUT).counts()
    print(f"{OUT}: " + ", ".join(f"{k} {n}" for k, n in c.items()))


if __name__ == "__main__":
    main()
