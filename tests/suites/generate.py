#!/usr/bin/env python3
"""Generated operator commands for the AquaChat planner, written FROM plans.

A seeded, deterministic generator (Python 3, standard library only). For each case it draws a plan
(1-5 steps: inspect a net region with optional pattern / standoff / detail / capture spacing and
defect detection, capture, hold, move to base / point / region / cage, report, surface), renders it
in one operator voice (one function `v_<name>` each, registered in VOICES) and writes a JSON line
    {"id":"g0001","type":"generated","source":"<voice>","command":"...","expect":[...]}
where "expect" lists only what the words determine (the site of config/sim.toml, the plan
vocabulary of DESIGN.md, the scoring rules of tests/suites/check_plans.py);
about 15% are "expect":"reject" (beyond limits, missing tools, unknown cages, pose-relative, off-topic).

Run (from the repository root):
    python3 tests/suites/generate.py [--seed 1] [--count 2000] > tests/suites/generated-commands.jsonl

It must stay blind to the planner: written from the brief only; never read, import or tune it against
actors/src/planner or the other suites. If the planner fails a case, fix the planner (or a rule here,
only where the case is wrong for a human pilot). A self-check asserts every accepted case is within
the site limits and every reject case clearly breaks one.
"""
import argparse, json, math, random, re, sys, types  # noqa: E401
from collections import Counter

def W(text):
    """A phrase list written as 'one|two|three'."""
    return text.split("|")

FT = 0.3048
FACES = ["north", "east", "south", "west"]
BANDS = ["top", "middle", "bottom"]
# Site limits (config/sim.toml, as given in the brief).
STANDOFF = (0.5, 10.0)
MAX_HOLD, MAX_DEPTH, FENCE, NET_R, NET_BOTTOM = 600, 20.0, 50.0, 2.5, 5.0
CLEAR = 3.5  # accepted points stay at least this far from the pen centre (net radius 2.5)
BAD_CAGES = ["cage 3", "cage 2", "pen B", "cage-4", "pen 2", "the second pen"]

# ------------------------------------------------------------------ numbers and units
ONES = ("zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
        "fifteen sixteen seventeen eighteen nineteen").split()
TENS = "- - twenty thirty forty fifty sixty seventy eighty ninety".split()
NUMBERISH = re.compile(r"^(\d|zero|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|"
                       r"twenty|thirty|forty|fifty|sixty|seventy|eighty|ninety|half|a$|niner)")

def fmt(x):
    return ("%.2f" % x).rstrip("0").rstrip(".")

def int_words(n):
    if n < 20:
        return ONES[n]
    if n < 100:
        return TENS[n // 10] + ("" if n % 10 == 0 else "-" + ONES[n % 10])
    return ONES[n // 100] + " hundred" + ("" if n % 100 == 0 else " and " + int_words(n % 100))

def words(rng, x):
    i = int(x)
    if x == i:
        return int_words(i)
    if round(x - i, 2) == 0.5 and i >= 1 and rng.random() < 0.6:
        return int_words(i) + " and a half"
    return int_words(i) + " point " + " ".join(ONES[int(d)] for d in fmt(x).split(".")[1])

def radio(rng, x):
    """Radio digits: 30 -> 'three zero', 1.5 -> 'one point five'."""
    nine = rng.choice(["niner", "nine"])
    return " ".join("point" if c == "." else nine if c == "9" else ONES[int(c)] for c in fmt(x))

def Style(num="digits", feet=0.0, short=False, abbrev=0.3, kv=False, rich=1.0, cage=0.08):
    """How a voice says things. num: digits|words|radio|comma|mixed; feet: share of lengths said in feet;
    short: compass shorthand (N/E/S/W); abbrev: share of 'm'/'s'/'ft'; kv: key-value lists; rich: how often
    inspect options (pattern, standoff, ...) are drawn; cage: share of 'of cage 1' mentions."""
    return types.SimpleNamespace(**locals())

def num_mode(rng, st):
    return {"mixed": rng.choice(["digits", "digits", "words"]),
            "radio": rng.choice(["radio", "radio", "digits"])}.get(st.num, st.num)

def say_n(rng, x, mode):  # digits "1.5", words "one and a half", radio "one point five", comma "1,5"
    return {"words": words, "radio": radio}[mode](rng, x) if mode in ("words", "radio") else \
        fmt(x).replace(".", ",") if mode == "comma" else fmt(x)

def say_len(rng, q, st, mode=None):
    (n, unit), mode = q, mode or num_mode(rng, st)
    abbr = mode in ("digits", "comma") and rng.random() < st.abbrev
    if unit == "ft":
        return f"{say_n(rng, n, mode)} {'ft' if abbr else 'foot' if n == 1 else 'feet'}"
    special = {0.5: "half a metre", 1.5: "a metre and a half", 1: "a metre"}
    if mode == "words" and n in special and rng.random() < 0.5:
        return special[n]
    if abbr:
        return say_n(rng, n, mode) + rng.choice([" m", "m"])
    return f"{say_n(rng, n, mode)} {rng.choice(['metre', 'meter'])}{'' if n == 1 else 's'}"

def say_dur(rng, s, st, mode=None):
    mode = mode or num_mode(rng, st)
    if s == 3600 and rng.random() < 0.5:
        return "an hour"
    if s >= 60 and s % 30 == 0 and (rng.random() < 0.6 or s >= 900):  # in minutes
        m = s / 60
        if mode in ("words", "radio"):
            if m in (1, 1.5) and rng.random() < 0.6:
                return "a minute" if m == 1 else "a minute and a half"
            return words(rng, m) + (" minute" if m == 1 else " minutes")
        return f"{say_n(rng, m, mode)} {'minute' if m == 1 else rng.choice(['minutes', 'minutes', 'min', 'mins'])}"
    if s == 30 and mode == "words" and rng.random() < 0.3:
        return "half a minute"
    if mode in ("digits", "comma") and rng.random() < st.abbrev:
        return f"{s}{rng.choice([' s', 's', ' sec', ' secs'])}"
    return f"{say_n(rng, s, mode)} seconds"

# ------------------------------------------------------------------ drawing plans
LENGTHS = {  # (metres, feet) choices
    "standoff": ([0.75, 1, 1, 1.5, 2, 2, 2.5, 3, 4, 5, 6, 8], [2, 3, 4, 5, 6, 10, 15, 20, 25]),
    "spacing": ([0.25, 0.5, 0.5, 1, 1, 1.5, 2], [1, 2, 3]),
    "depth": ([1, 1.5, 2, 2, 2.5, 3, 4, 5, 6, 8, 10, 12, 15, 18], [5, 10, 15, 20, 30, 40, 50]),
    "bad_standoff": ([0.1, 0.2, 0.25, 0.3, 11, 12, 15, 20], [1, 40, 50]),
    "bad_depth": ([22, 25, 30, 40, 50], [80, 100]),
}
HOLDS = [10, 15, 20, 30, 45, 60, 60, 90, 120, 120, 150, 180, 240, 300, 300, 360, 420, 480, 540]
BAD_HOLDS = [660, 720, 900, 900, 1200, 1800, 3600, 700, 1000]
PATTERNS = ["helix", "zigzag", "orbit", "auto"]
DEFECT_W = {"hole": ["holes", "tears", "rips", "holes", "any tears"],
            "biofouling": ["fouling", "growth", "biofouling", "marine growth"],
            "vegetation": ["seaweed", "algae", "kelp"],
            "any": ["damage", "any damage", "issues", "defects", "anything wrong", "any defects"]}

def draw_len(rng, what, st):
    m_opts, ft_opts = LENGTHS[what]
    return (rng.choice(ft_opts), "ft") if rng.random() < st.feet else (rng.choice(m_opts), "m")

def metres(q):
    return q[0] if q[1] == "m" else round(q[0] * FT, 4)

def draw_region(rng, allow_all=True):
    face = "all" if allow_all and rng.random() < 0.3 else rng.choice(FACES)
    band = rng.choice(BANDS) if rng.random() < 0.35 else None
    part = rng.choice(["left", "center", "right"]) if face != "all" and rng.random() < 0.2 else None
    return dict(face=face, band=band, part=part)

def draw_defects(rng):
    if rng.random() < 0.25:
        return [("any", rng.choice(DEFECT_W["any"]))]
    kinds = rng.sample(["hole", "biofouling", "vegetation"], rng.choice([1, 1, 1, 2, 2, 3]))
    return [(k, rng.choice(DEFECT_W[k])) for k in kinds]

def new_inspect(rng, st, allow_all=True):
    p = lambda x: rng.random() < min(0.9, x * st.rich)
    r = draw_region(rng, allow_all)
    pattern_w = [3, 2, 4, 1] if r["face"] == "all" else [1, 5, 1, 1]
    return dict(k="inspect", region=r, excl=None, corr=None,
                pattern=rng.choices(PATTERNS, pattern_w)[0] if p(0.3) else None,
                standoff=draw_len(rng, "standoff", st) if p(0.3) else None,
                detail=("high" if rng.random() < 0.85 else "normal") if p(0.2) else None,
                spacing=draw_len(rng, "spacing", st) if p(0.12) else None,
                defects=draw_defects(rng) if rng.random() < 0.55 else None,
                cage=rng.choice(["cage 1", "cage-1", "the pen"]) if rng.random() < st.cage else None)

def draw_point(rng, st, bad=None):
    """A point outside the net and inside the geofence, or one that breaks a limit (bad)."""
    ft = rng.random() < st.feet
    step, lim = (5, rng.choice([50, 145])) if ft else (1, rng.choice([15, 45]))
    x = y = 0
    while math.hypot(*point_m(dict(x=x, y=y, z=0, unit="ft" if ft else "m"))[:2]) < CLEAR:
        x, y = rng.randrange(-lim, lim + 1, step), rng.randrange(-lim, lim + 1, step)
    z = rng.choice(LENGTHS["depth"][ft])
    if bad == "fence":
        big = rng.choice([200, 250, 300] if ft else [55, 60, 70, 80, 100]) * rng.choice([1, -1])
        x, y = (big, y) if rng.random() < 0.5 else (x, big)
    elif bad == "depth":
        z = rng.choice(LENGTHS["bad_depth"][ft])
    elif bad == "inside":
        x, y = rng.choice([(0, 0), (3, 0), (0, 3), (5, 0), (0, -5)] if ft else
                          [(0, 0), (1, 0), (0, 1), (1, 1), (-1, 0), (0, -1), (1, -1), (2, 0), (0, 2)])
        z = rng.choice([5, 10] if ft else [1, 2, 3, 4])
    return dict(k="point", x=x, y=y, z=z, unit="ft" if ft else "m")

def point_m(s):
    c = (lambda v: round(v * FT, 4)) if s["unit"] == "ft" else (lambda v: v)
    return c(s["x"]), c(s["y"]), c(s["z"])

KINDS = {"inspect": 36, "hold": 12, "capture": 10, "point": 7, "region": 5, "cage": 3, "base": 9, "report": 11,
         "surface": 7}
TERMINAL = ("report", "surface", "base")

def new_step(rng, k, st):
    return {"inspect": lambda: new_inspect(rng, st), "point": lambda: draw_point(rng, st),
            "hold": lambda: dict(k="hold", secs=rng.choice(HOLDS), corr=None),
            "region": lambda: dict(k="region", region=draw_region(rng, allow_all=False))}.get(k, lambda: dict(k=k))()

def draw_plan(rng, st):
    """1-5 steps; report / surface / return to base at most once each, and last."""
    n, steps = rng.choices([1, 2, 3, 4, 5], [18, 30, 26, 16, 10])[0], []
    for _ in range(60):
        k = rng.choices(list(KINDS), list(KINDS.values()))[0]
        if len(steps) >= n or (k in TERMINAL and any(s["k"] == k for s in steps)) or (n == 1 and k == "report"):
            continue
        steps.append(new_step(rng, k, st))
    steps = [s for s in steps if s["k"] not in TERMINAL] + [s for s in steps if s["k"] in TERMINAL]
    # A report needs something seen: with no inspection or picture before it, a pilot has
    # nothing to report (and the planner rightly refuses), so such plans are not drawn.
    if not any(s["k"] in ("inspect", "capture") for s in steps):
        steps = [s for s in steps if s["k"] != "report"]
    return [s for i, s in enumerate(steps) if i == 0 or s["k"] == "inspect" or s["k"] != steps[i - 1]["k"]]

def insert_work(rng, steps, s):
    """Insert a step somewhere before the closing report / surface / return to base."""
    steps.insert(rng.randint(0, sum(x["k"] not in TERMINAL for x in steps)), s)
    return s

def find_or_add(rng, steps, k, st):
    have = [s for s in steps if s["k"] == k and s.get("cage") not in BAD_CAGES]
    return rng.choice(have) if have else insert_work(rng, steps, new_step(rng, k, st))

TOOLS = W("cut the kelp off {F}|clean the fouling off {F}|scrub {F}|repair the hole in {F}|patch the tear on {F}|"
          "grab the loose rope near {F}|take a water sample|collect a sample of the growth on {F}|feed the fish|"
          "cut away the seaweed on {F}")
RELATIVE = W("move two metres to your left|go 3 m to your right|inspect the starboard side|check the port side of "
             "the net|have a look at the other side|turn around and take a photo|back up a couple of metres|"
             "go forward five metres|check the side behind you")
OFFTOPIC = W("tell me a joke|check the weather forecast for tomorrow|order more feed for next week|book the service "
             "boat for Friday|play some music|send the invoice to accounts|look up the salmon price for today|"
             "write a poem about fish")
REJECT_W = {"standoff": 14, "hold": 14, "depth": 10, "fence": 10, "inside": 8, "tool": 14, "cage": 10,
            "relative": 12, "offtopic": 8}

def inject_reject(rng, steps, st):
    """Make the plan one the planner must refuse; returns the kind."""
    kind = rng.choices(list(REJECT_W), list(REJECT_W.values()))[0]
    if kind == "offtopic":
        steps[:] = [dict(k="offtopic", text=rng.choice(OFFTOPIC))]
    elif kind == "standoff":
        find_or_add(rng, steps, "inspect", st)["standoff"] = draw_len(rng, "bad_standoff", st)
    elif kind == "hold":
        find_or_add(rng, steps, "hold", st)["secs"] = rng.choice(BAD_HOLDS)
    elif kind in ("depth", "fence", "inside"):
        find_or_add(rng, steps, "point", st).update(draw_point(rng, st, bad=kind))
    elif kind == "cage":  # "the north face of cage 3"
        insert_work(rng, steps, new_inspect(rng, st, allow_all=rng.random() < 0.3))["cage"] = rng.choice(BAD_CAGES)
    else:
        text = rng.choice(TOOLS if kind == "tool" else RELATIVE).replace("{F}", say_face(rng, rng.choice(FACES), st))
        insert_work(rng, steps, dict(k=kind, text=text))
    return kind


# ------------------------------------------------------------------ rendering
BAND_ADJ = {"top": W("top|upper"), "middle": W("mid-depth"), "bottom": W("bottom|lower")}
BAND_NOUN = {"top": W("top band|upper band|collar|top section"),
             "middle": W("middle band|mid-depth band|mid-depth section"),
             "bottom": W("bottom band|lower band|bottom section|lower part")}
BAND_X = {"top": W("top|upper|collar"), "middle": W("middle|mid-depth"), "bottom": W("bottom|lower")}
PART_W = {"left": W("left|left-hand"), "center": W("centre|center|central"), "right": W("right|right-hand")}
ALL_NET = W("the whole net|the entire net|all four faces|the net all the way round|every face of the net|"
            "all sides of the net|all around the net")
MARKERS = W("actually make it|no wait,|sorry, I mean|correction,|scratch that,|no, make that|I mean")
PATTERN_W = {"helix": W("in a spiral|in a helix|using a helical pattern|spiral pattern|spiralling down"),
             "zigzag": W("in a zigzag|lawnmower pattern|going back and forth|using a back-and-forth pattern|"
                         "zig-zag pattern|lawnmower style"),
             "orbit": W("in an orbit|orbit pattern|circling around|circling"),
             "auto": W("auto pattern|with the pattern on auto|pattern auto")}
PATTERN_KV = {"helix": W("helix|spiral"), "zigzag": W("zigzag|lawnmower"), "orbit": W("orbit"), "auto": W("auto")}
DETAIL_W = {"high": W("in high detail|at high detail|with high detail"),
            "normal": W("at normal detail|standard detail|normal detail level")}
STANDOFF_W = W("from {d} away|at a {d} standoff|keeping {d} off the net|standoff {d}|staying {d} from the netting|"
               "{d} off the net|with a standoff of {d}|at a standoff of {d}")
SPACING_W = W("taking a photo every {d}|with photos every {d}|capturing every {d}|snapping a picture every {d}|"
              "capture spacing {d}")
VERBS = W("inspect|check|survey|look at|examine|scan|have a look at|go over|do a pass on|look over")
HIGH_VERBS = W("take a close look at|do a detailed inspection of|closely inspect|do a high-detail survey of")
HOLD_V = W("hold {d}|hold position for {d}|hover for {d}|hold station for {d}|stay there for {d}|wait {d}|"
           "loiter for {d}|pause for {d}|stay put for {d}")
DETECT_W = W(", looking for {d}| and check for {d}|, then look for {d} in the imagery| and run detection for {d}")
MOVE_V = W("go to|move to|head to|transit to|proceed to|fly to|navigate to")
FIXED = {"capture": W("take a photo|take a picture|snap a photo|capture an image|take a still|get a photo|"
                      "take a snapshot"),
         "base": W("return to base|go home|come back|head back to the dock|go back to the launch point|return home|"
                   "come back to base|head home"),
         "cage": W("go to the net|head over to the pen|move to cage 1|approach the cage|go to cage-1"),
         "report": W("report|report your findings|let me know what you find|send me a summary|give me a report|"
                     "send a report|tell me what you find"),
         "surface": W("surface|come up to the surface|surface the vehicle|come up|bring it up to the surface")}

def say_face(rng, f, st, cage=None):
    if st.short and rng.random() < 0.6:
        out = f"the {f[0].upper()} {rng.choice(['face', 'side'])}"
    else:
        noun = rng.choice(["face", "face", "side", "wall", "side of the net", "face of the net", "netting"])
        out = f"the {f + 'ern' if rng.random() < 0.2 else f} {noun}"
    if cage:
        out = out.replace(" of the net", "") + f" of {cage}"
    return out

def say_region(rng, r, st, cage=None):
    f, b, p = r["face"], r["band"], r.get("part")
    if f == "all":
        cage = cage if cage in BAD_CAGES else None  # "the whole of cage 3"; cage 1 needs no mention
        whole = f"the whole of {cage}" if cage else rng.choice(ALL_NET)
        if not b:
            return whole
        return rng.choice([f"the {rng.choice(BAND_NOUN[b])} all the way round" if not cage else
                           f"the {rng.choice(BAND_NOUN[b])} of {cage}",
                           f"{whole}, {rng.choice(BAND_NOUN[b])}",
                           f"the {rng.choice(BAND_ADJ[b])} part of {whole.replace('all around', 'all of')}"])
    F = say_face(rng, f, st, cage)
    if b and p:
        pw, pn = rng.choice(PART_W[p]), rng.choice(["part", "section"])
        return rng.choice([f"the {rng.choice(BAND_ADJ[b])} {pw} {pn} of {F}",
                           f"{F}, {rng.choice(BAND_NOUN[b])}, {pw} {pn}"])
    if b:
        opts = [f"the {rng.choice(BAND_ADJ[b])} part of {F}", f"{F}, {rng.choice(BAND_NOUN[b])}",
                f"the {rng.choice(BAND_NOUN[b])} of {F}"]
        opts += [f"{F} up at the collar"] if b == "top" else [f"{F} down near the floor"] if b == "bottom" else []
        return rng.choice(opts)
    if p:
        pw = rng.choice(PART_W[p])
        pn = rng.choice(["part", "section"] + (["end", "third"] if p != "center" else []))
        return rng.choice([f"the {pw} {pn} of {F}", f"{F}, {pw} {pn}"])
    return F

def say_list(ws):
    return ws[0] if len(ws) == 1 else ", ".join(ws[:-1]) + " and " + ws[-1]

def excl_text(rng, s, st):
    kind, what = s["excl"]
    r = s["region"]
    if kind == "faces":
        base = say_region(rng, dict(face="all", band=r["band"]), st)
        names = [f[0].upper() if st.short else f for f in rng.sample(what, len(what))]
        ex = f"the {say_list(names)} {rng.choice(['face', 'side'])}{'s' if len(what) > 1 else ''}"
        conn = rng.choice(["except", "except for", "apart from", "but not", "excluding", "but skip"])
        return f"{base}{rng.choice([' ', ', '])}{conn} {ex}"
    base = say_region(rng, dict(face=r["face"], band=None), st)
    names = [rng.choice(BAND_X[b]) for b in what]
    bl = (f"the {names[0]} and the {names[1]}" if "collar" in names or rng.random() < 0.3
          else f"the {names[0]} and {names[1]} bands")
    return f"{base}, {rng.choice(['but skip', 'except', 'leaving out', 'apart from', 'but not'])} {bl}"

def inspect_clause(rng, s, st):
    verb, det, corr = rng.choice(VERBS), s["detail"], s["corr"] or (None, None)
    if det == "high" and not st.kv and rng.random() < 0.5:
        verb, det = rng.choice(HIGH_VERBS), None

    def said(what, say):  # the value, after the wrong one where the speaker corrects it
        return (f"{say(corr[1])}, {rng.choice(MARKERS)} " if corr[0] == what else "") + say(s[what])

    mods = [f"detail {det}" if st.kv else rng.choice(DETAIL_W[det])] if det else []
    if s["pattern"]:
        mods.append(said("pattern", lambda p: f"pattern {rng.choice(PATTERN_KV[p])}" if st.kv
                         else rng.choice(PATTERN_W[p])))
    if s["standoff"]:
        d = said("standoff", lambda q: say_len(rng, q, st))
        forms = [f for f in STANDOFF_W if f.endswith("{d}")] if corr[0] == "standoff" else STANDOFF_W
        mods.append(f"standoff {d}" if st.kv else rng.choice(forms).format(d=d).replace("a a ", "a "))
    if s["spacing"]:
        d = say_len(rng, s["spacing"], st)
        d = d[2:] if d.startswith("a ") else d  # "every metre", not "every a metre"
        mods.append(f"capture every {d}" if st.kv else rng.choice(SPACING_W).format(d=d))
    rng.shuffle(mods)
    reg = excl_text(rng, s, st) if s["excl"] else said(
        "region", lambda r: say_region(rng, r, st, s["cage"] if r is s["region"] else None))
    complex_ = bool(s["excl"] or s["corr"] or s["cage"] or "," in reg)
    text = f"{verb} {reg}"
    if mods:
        text += (", " if st.kv or complex_ or rng.random() < 0.5 else " ") + ", ".join(mods)
    if s["defects"]:
        forms = ["; detect {d}", ", detect {d}"] if st.kv else DETECT_W + [" for {d}"] * (0 if mods or complex_ else 3)
        text += rng.choice(forms).format(d=say_list([w for _, w in s["defects"]]))
    return text

def point_text(rng, p, st):
    mode = "digits" if num_mode(rng, st) == "comma" else num_mode(rng, st)
    ft = p["unit"] == "ft"
    x, y, z = p["x"], p["y"], p["z"]
    n = lambda v: say_n(rng, abs(v), mode)
    abbr = lambda: rng.random() < st.abbrev and mode == "digits"
    u = lambda: (" ft" if abbr() else " feet") if ft else (" m" if abbr() else " metres")
    ns, ew = ("north" if x >= 0 else "south"), ("east" if y >= 0 else "west")
    forms = ["f1", "f5"] + (["f2"] if x and y else []) + (["f3"] if st.short and not ft else []) \
        + (["f4"] if st.kv and not ft else [])
    form = rng.choice(forms)
    if form == "f1":  # north 5, east 10, depth 2 (any order)
        opt = lambda: u() if ft or rng.random() < 0.3 else ""
        comps = [f"{ns} {n(x)}{opt()}", f"{ew} {n(y)}{opt()}", f"depth {n(z)}{opt()}"]
        rng.shuffle(comps)
        return rng.choice([", ", " "]).join(comps)
    if form == "f2":  # 5 m north, 10 m east, 2 m down
        comps = [f"{n(x)}{u()} {ns}", f"{n(y)}{u()} {ew}",
                 rng.choice([f"{n(z)}{u()} deep", f"{n(z)}{u()} down", f"depth {n(z)}{u()}"])]
        rng.shuffle(comps)
        return ", ".join(comps)
    if form == "f3":  # N5 E10 2 m deep
        h = [f"{ns[0].upper()}{fmt(abs(x))}", f"{ew[0].upper()}{fmt(abs(y))}"]
        rng.shuffle(h)
        return " ".join(h) + rng.choice([f" at {fmt(z)} m depth", f", {fmt(z)} m deep", f" depth {fmt(z)}"])
    if form == "f4":  # x 5, y 10, z 2
        return rng.choice(["x {0}, y {1}, z {2}", "x={0} y={1} z={2}", "x {0} y {1} z {2} m"]).format(
            fmt(x), fmt(y), fmt(z))
    h = [f"{ns} {n(x)}{u() if ft else ''}", f"{ew} {n(y)}{u() if ft else ''}"]  # east 10 north 5 at 2 m
    rng.shuffle(h)
    return f"{' '.join(h)} at {n(z)}{u()}" + ("" if rng.random() < 0.6 else " depth")

def clause(rng, s, st):
    k = s["k"]
    if k == "inspect":
        return inspect_clause(rng, s, st)
    if k == "hold":  # a correction: "hold 5 minutes, actually make it 2 minutes"
        d = say_dur(rng, s["secs"], st)
        d = f"{say_dur(rng, s['corr'], st)}, {rng.choice(MARKERS)} {d}" if s["corr"] else d
        return rng.choice([h for h in HOLD_V if not (s["corr"] and h.startswith("wait"))]).format(d=d)
    if k == "capture" and st.kv:
        return "capture"
    if k == "point":
        return f"{rng.choice(MOVE_V)} {rng.choice(['', '', 'the point ', 'waypoint '])}{point_text(rng, s, st)}"
    if k == "region":
        verb = rng.choice(["go to", "move to", "head over to", "position at", "get yourself to"])
        return f"{verb} {say_region(rng, s['region'], st)}"
    if k == "base" and st.short and rng.random() < 0.2:
        return "RTB"
    return rng.choice(FIXED[k]) if k in FIXED else s["text"]  # tool / relative / offtopic

JOIN = [", then ", ", and then ", ". After that, ", ". Once done, ", ". Then ", "; then ", ", after that "]

def join(rng, cl, joiners=JOIN):
    return cl[0] + "".join(rng.choice(joiners) + c for c in cl[1:])

def cap(t):
    t = re.sub(r"(^|[.!?:]\s+)([a-z])", lambda m: m.group(1) + m.group(2).upper(), t.strip())
    return t if t[-1] in ".!?" else t + "."

def slips(rng, t):
    """Speech-to-text slips that keep the meaning a pilot would take."""
    t = t.lower()
    if rng.random() < 0.8:  # punctuation gone, except inside numbers (1.5, 1,5)
        t = re.sub(r"[,.;:!?](?!\d)|(?<!\d)[,.;:!?]", "", t)
    if rng.random() < 0.5:
        t = re.sub(r"\bthe (?!way)", "", t)
    if rng.random() < 0.5:
        t = re.sub(r"\bto (\S+)", lambda m: ("to " if NUMBERISH.match(m.group(1)) else "too ") + m.group(1), t)
    for a, b in [("there", "their"), ("zigzag", "zig zag"), ("seaweed", "sea weed"), ("lawnmower", "lawn mower"),
                 ("metres", "meters"), ("centre", "center"), ("biofouling", "bio fouling")]:
        if rng.random() < 0.5:
            t = re.sub(rf"\b{a}\b", b, t)
    return re.sub(r"\s+", " ", t).strip()

# ------------------------------------------------------------------ plan tweaks used by some voices
def add_exclusion(rng, steps, st):
    s = find_or_add(rng, steps, "inspect", st)
    s["corr"] = None
    if rng.random() < 0.55:  # "the whole net except the north face" -> the other faces, N E S W order
        s["region"] = dict(face="all", band=rng.choice([None, None, "top", "bottom", "middle"]), part=None)
        s["excl"] = ("faces", sorted(rng.sample(FACES, rng.choice([1, 1, 2])), key=FACES.index))
    else:  # "skip the top and bottom bands" -> the band left
        s["region"] = dict(face=rng.choice(FACES + ["all"]), band=None, part=None)
        s["excl"] = ("bands", rng.sample(BANDS, 2))

def add_correction(rng, steps, st):
    c = [s for s in steps if s["k"] in ("hold", "inspect") and not s.get("excl")]
    s = rng.choice(c) if c else find_or_add(rng, steps, "hold", st)
    if s["k"] == "hold":  # the first value may even be out of range: the corrected one counts
        s["corr"] = rng.choice([h for h in HOLDS + BAD_HOLDS[:3] if h != s["secs"]])
        return
    what = rng.choice(["region", "region", "standoff", "pattern"])
    if what == "standoff":
        s["standoff"] = s["standoff"] or draw_len(rng, "standoff", st)
        wrong = draw_len(rng, "standoff", st)
        while metres(wrong) == metres(s["standoff"]):
            wrong = draw_len(rng, "standoff", st)
        s["corr"] = ("standoff", wrong)
    elif what == "pattern":
        s["pattern"] = s["pattern"] or rng.choice(PATTERNS[:3])
        s["corr"] = ("pattern", rng.choice([p for p in PATTERNS[:3] if p != s["pattern"]]))
    else:  # "the north face, no wait, the west face"
        face = rng.choice([f for f in FACES + ["all"] if f != s["region"]["face"]])
        s["corr"] = ("region", dict(s["region"], face=face, part=None if face == "all" else s["region"]["part"]))

def add_points(rng, steps, st):
    find_or_add(rng, steps, "point", st)
    if rng.random() < 0.35:
        insert_work(rng, steps, draw_point(rng, st))

# ------------------------------------------------------------------ voices (one function each)
def speak(g, st, joiners=JOIN, frame="{b}", tweak=None, slip=0.0, caps=True):
    """Draw a plan (a voice's tweak, then a refusal if the case is one), say each step, join and frame them."""
    steps = draw_plan(g.rng, st)
    if tweak:
        tweak(g.rng, steps, st)
    if g.reject:
        inject_reject(g.rng, steps, st)
    text = frame.format(b=join(g.rng, [clause(g.rng, s, st) for s in steps], joiners))
    text = cap(text) if caps else text
    return (slips(g.rng, text) if g.rng.random() < slip else text), steps

def v_terse(g):
    return speak(g, Style(num="digits", short=True, abbrev=0.8), ["; ", ", then ", ". ", " then "], caps=False)

def v_polite(g):
    ask = g.rng.choice(["could you please", "please", "can you please", "would you", "I'd like you to", "if you could"])
    hi = g.rng.choice(["Hi,", "Hello there,", "Good morning,", "Hey,", "Hi team,", ""])
    bye = g.rng.choice(["Thanks!", "Thank you.", "Cheers.", "Much appreciated.", ""])
    end = "?" if ask.split()[0] in ("could", "can", "would") else "."
    return speak(g, Style(num="mixed"), frame=f"{hi} {ask} {{b}}{end} {bye}", slip=0.15)

def v_radio(g):
    frame = g.rng.choice(["Topside to ROV: {b}, over.", "ROV, this is topside. {b}. Over.", "Copy that. {b}, over.",
                          "Topside to ROV, {b}. How copy? Over.", "Roger. {b}. Out."])
    return speak(g, Style(num="radio", abbrev=0.0), [", then ", ", break, ", ". Then ", ", after that "], frame,
                 slip=0.15)

def v_work_order(g):  # "Work order WO-1234. 1) ... 2) ..."
    rng = g.rng
    head = rng.choice(["Work order WO-{n}.", "WO-{n}:", "Work order WO-{n} (cage-1 net inspection)."])
    text, steps = speak(g, Style(num="digits", abbrev=0.6, kv=rng.random() < 0.3), ["\n"], caps=False)
    items = [f"{i}) {c}." if rng.random() < 0.7 else f"({i}) {c}." for i, c in enumerate(text.split("\n"), 1)]
    return cap(head.format(n=rng.randint(1000, 9999)) + " " + " ".join(items)), steps

def v_checklist(g):  # "Step 1: ... Step 2: ..." or "First, ... Next, ... Finally, ..."
    text, steps = speak(g, Style(num="mixed"), ["\n"], caps=False)
    cl = text.split("\n")
    if g.rng.random() < 0.5 or len(cl) == 1:
        return cap(" ".join(f"Step {i}: {c}." for i, c in enumerate(cl, 1))), steps
    lead = ["First,"] + [g.rng.choice(["Next,", "Then,", "After that,"]) for _ in cl[2:]] + ["Finally,"]
    return cap(" ".join(f"{w} {c}." for w, c in zip(lead, cl))), steps

def v_chatty(g):
    hi = g.rng.choice(["Right,", "Okay so", "Alright mate,", "So,", "Righto,", "Okay,"])
    bye = g.rng.choice(["Cheers.", "Ta.", "No rush.", "Good on ya.", ""])
    return speak(g, Style(num="words", cage=0.15), JOIN + [" and then ", ", and after that "], f"{hi} {{b}}. {bye}",
                 slip=0.15)

def v_imperial(g):  # feet, converted to metres in the expectation
    tweak = add_points if g.rng.random() < 0.3 else None
    return speak(g, Style(num="mixed", feet=0.9, rich=1.6, abbrev=0.4), tweak=tweak)

def v_engineer(g):  # key-value lists, decimal commas ("standoff 1,5 m")
    head = g.rng.choice(["Task: ", "Mission: ", "Plan: ", ""])
    return speak(g, Style(num="comma", kv=True, abbrev=1.0, rich=2.0), ["; ", ". Then ", "; then "], head + "{b}")

def v_stt(g):  # speech-to-text output: always slipped
    frame = g.rng.choice(["", "ok ", "rov ", "hey rov "]) + "{b}"
    st = Style(num=g.rng.choice(["words", "digits"]), abbrev=0.0)
    return speak(g, st, JOIN + [" and then ", " then "], frame, slip=1.0, caps=False)

def v_hesitant(g):
    frame = g.rng.choice(["Um, can you {b}?", "Uh, so, {b}. I think that's it.", "Er, {b}, please.", "Okay, um, {b}."])
    return speak(g, Style(num="words"), [", um, then ", ", uh, and then ", "... then ", ", er, after that "], frame,
                 slip=0.15)

def v_manager(g):
    frame = g.rng.choice(["I need you to {b}.", "Job for today: {b}.", "When you're ready, {b}.",
                          "Here's what we need: {b}.", "For the audit, {b}."])
    return speak(g, Style(num="mixed", cage=0.2), frame=frame, slip=0.15)

def v_corrector(g):  # "hold 5 minutes, actually make it 2 minutes"; "the north face, no wait, the west face"
    frame = g.rng.choice(["", "Okay, ", "Right, ", "Please "]) + "{b}"
    return speak(g, Style(num="mixed"), frame=frame, tweak=add_correction, slip=0.15)

def v_excluder(g):  # "the whole net except the north face"; "skip the top and bottom bands"
    frame = g.rng.choice(["", "Today: ", "Please "]) + "{b}"
    return speak(g, Style(num="mixed", short=g.rng.random() < 0.2), frame=frame, tweak=add_exclusion)

def v_navigator(g):  # coordinates in any order and form
    rng = g.rng
    st = Style(num=rng.choice(["digits", "mixed"]), short=rng.random() < 0.4, kv=rng.random() < 0.2)
    return speak(g, st, tweak=add_points)

VOICES = {"terse": v_terse, "polite": v_polite, "radio": v_radio, "work_order": v_work_order,
          "checklist": v_checklist, "chatty": v_chatty, "imperial": v_imperial, "engineer": v_engineer,
          "stt": v_stt, "hesitant": v_hesitant, "manager": v_manager, "corrector": v_corrector,
          "excluder": v_excluder, "navigator": v_navigator}

# ------------------------------------------------------------------ expectations and self-check
def region_json(r):
    return {"face": r["face"], **{k: r[k] for k in ("band", "part") if r.get(k)}}

def expand(s):
    """The regions an inspect step asks for: an exclusion names what is left, faces in N, E, S, W order."""
    r, (kind, what) = s["region"], s["excl"] or (None, None)
    if kind == "faces":
        return [dict(face=f, band=r["band"]) for f in FACES if f not in what]
    if kind == "bands":
        return [dict(face=r["face"], band=[b for b in BANDS if b not in what][0])]
    return [r]

TARGETS = {"base": {"kind": "base"}, "cage": {"kind": "cage", "id": "cage-1"}}

def expect(steps):
    out = []
    for s in steps:
        k = s["k"]
        if k == "inspect":
            for r in expand(s):
                a = {"action": "inspect", "region": region_json(r)}
                a.update({key: s[key] for key in ("pattern", "detail") if s[key]})
                a.update({key: metres(s[f]) for key, f in (("standoff_m", "standoff"), ("capture_every_m", "spacing"))
                          if s[f]})
                out.append(a)
            if s["defects"]:
                out.append({"action": "detect", "defects": list(dict.fromkeys(d for d, _ in s["defects"]))})
        elif k == "hold":
            out.append({"action": "hold", "duration_s": s["secs"]})
        elif k in ("capture", "report", "surface"):
            out.append({"action": k})
        else:
            target = TARGETS.get(k) or ({"kind": "region", "region": region_json(s["region"])} if k == "region"
                                        else {"kind": "point", **dict(zip("xyz", point_m(s)))})
            out.append({"action": "move_to", "target": target})
    return out

def violations(steps):
    """Why the plan must be refused (empty: it must be accepted)."""
    v = []
    for s in steps:
        k = s["k"]
        v += [k] if k in ("tool", "relative", "offtopic") else []
        v += ["cage"] if s.get("cage") in BAD_CAGES else []
        if k == "inspect" and s["standoff"] and not STANDOFF[0] <= metres(s["standoff"]) <= STANDOFF[1]:
            v.append("standoff")
        v += ["hold"] if k == "hold" and s["secs"] > MAX_HOLD else []
        if k == "point":
            x, y, z = point_m(s)
            v += ["fence"] if max(abs(x), abs(y)) > FENCE else []
            v += ["depth"] if z > MAX_DEPTH else []
            v += ["inside"] if math.hypot(x, y) <= NET_R + 0.5 and z <= NET_BOTTOM else []
    return v

TRIGGERS = re.compile(r"\b(cut|clean|scrub|repair|patch|grab|sample|feed|starboard|port side|your left|your right|"
                      r"other side|turn around|behind you|forward|back up|cage [02-9]|pen [a-z0-9])\b")

def self_check(case, steps):
    assert json.loads(json.dumps(case)) == case
    v = violations(steps)
    if case["expect"] == "reject":  # refused, and clearly so: no value near an edge
        assert v, case
        for s in steps:
            m = metres(s["standoff"]) if s.get("standoff") else 1
            x, y, z = point_m(s) if s["k"] == "point" else (10, 10, 1)
            assert (m < 0.45 or m > 10.5 or STANDOFF[0] <= m <= STANDOFF[1]) and not MAX_HOLD < s.get("secs", 0) < 660
            assert max(abs(x), abs(y)) <= FENCE or max(abs(x), abs(y)) >= 55, case
            assert (z <= MAX_DEPTH or z >= 22) and (math.hypot(x, y) >= CLEAR or math.hypot(x, y) <= 2 and z <= 4)
        return
    assert not v and case["expect"] and not TRIGGERS.search(case["command"].lower()), (v, case)
    for a in case["expect"]:  # every number in range
        r, t = a.get("region", {"face": "all"}), a.get("target", {})
        assert r["face"] in FACES + ["all"] and r.get("band", "top") in BANDS, case
        assert r.get("part", "left") in ("left", "center", "right") and not ("part" in r and r["face"] == "all")
        assert STANDOFF[0] <= a.get("standoff_m", 1) <= STANDOFF[1] and 0 < a.get("capture_every_m", 1) <= 5, case
        assert 0 < a.get("duration_s", 1) <= MAX_HOLD and set(a.get("defects", ["any"])) <= set(DEFECT_W), case
        if t.get("kind") == "point":
            assert abs(t["x"]) <= FENCE and abs(t["y"]) <= FENCE and 0 <= t["z"] <= MAX_DEPTH, case
            assert math.hypot(t["x"], t["y"]) >= CLEAR, case
        assert a.get("defects", ["any"]), case

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=2000)
    args = ap.parse_args()
    rng, names, seen, cases = random.Random(args.seed), list(VOICES), set(), []
    while len(cases) < args.count:
        g, name = types.SimpleNamespace(rng=rng, reject=rng.random() < 0.15), rng.choice(names)
        text, steps = VOICES[name](g)
        text = re.sub(r"\s+", " ", text).strip()
        if text.lower() not in seen and (g.reject or not TRIGGERS.search(text.lower())):  # once each, never unclear
            seen.add(text.lower())
            cases.append({"id": f"g{len(cases) + 1:04d}", "type": "generated", "source": name, "command": text,
                          "expect": "reject" if g.reject else expect(steps)})
            self_check(cases[-1], steps)
    print("\n".join(json.dumps(c, ensure_ascii=False) for c in cases))
    by_voice, rejects = Counter(c["source"] for c in cases), sum(c["expect"] == "reject" for c in cases)
    print(f"{len(cases)} cases, {rejects} reject; " + ", ".join(f"{k} {by_voice[k]}" for k in names), file=sys.stderr)

if __name__ == "__main__":
    main()
