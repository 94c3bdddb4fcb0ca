//! Commands nobody wrote into the paper, with the plan each must give. An expectation lists
//! the actions in order, `;` between them, each as its name and `key=value` pairs that must
//! match: region keys (`face band part cage`, looked up in `region` or `target.region`),
//! `pattern detail standoff every defects target duration x y z`. The plan must have exactly
//! these actions. `!words` expects a refusal whose reason contains `words`.

use serde_json::Value;

use super::*;

fn region_key<'a>(a: &'a Value, k: &str) -> Option<&'a Value> {
    a.get("region")
        .or_else(|| a.get("target").and_then(|t| t.get("region")))
        .and_then(|r| r.get(k))
}

fn near(v: Option<&Value>, want: &str) -> bool {
    if want == "null" {
        return v.is_none_or(Value::is_null);
    }
    match (v.and_then(Value::as_f64), want.parse::<f64>()) {
        (Some(g), Ok(w)) => (g - w).abs() <= 0.01,
        _ => false,
    }
}

fn field_ok(a: &Value, k: &str, v: &str) -> bool {
    match k {
        "face" | "band" | "part" => region_key(a, k).and_then(Value::as_str).unwrap_or("all") == v,
        "cage" => region_key(a, k).and_then(Value::as_str) == Some(v),
        "pattern" | "detail" => a.get(k).and_then(Value::as_str) == Some(v),
        "standoff" => near(a.get("standoff_m"), v),
        "every" => near(a.get("capture_every_m"), v),
        "duration" => near(a.get("duration_s"), v),
        "x" | "y" | "z" => near(a.get("target").and_then(|t| t.get(k)), v),
        "defects" => {
            let mut got: Vec<&str> = a["defects"]
                .as_array()
                .map(|d| d.iter().filter_map(Value::as_str).collect())
                .unwrap_or_default();
            let mut want: Vec<&str> = v.split(',').collect();
            got.sort_unstable();
            want.sort_unstable();
            got == want
        }
        "target" => {
            let t = &a["target"];
            match v {
                "base" | "region" | "point" => t["kind"] == v,
                id => t["kind"] == "cage" && t["id"] == id,
            }
        }
        _ => false,
    }
}

fn check(result: &Result<Draft, Refusal>, expect: &str) -> Result<(), String> {
    if let Some(words) = expect.strip_prefix('!') {
        return match result {
            Err(r) if r.reason.to_lowercase().contains(&words.to_lowercase()) => Ok(()),
            Err(r) => Err(format!(
                "refused, but the reason lacks {words:?}: {}",
                r.reason
            )),
            Ok(_) => Err("expected a refusal".into()),
        };
    }
    let Ok(draft) = result else {
        return Err("refused".into());
    };
    let json = plan_json(draft);
    let actions = json["actions"].as_array().cloned().unwrap_or_default();
    let wanted: Vec<&str> = expect.split(';').map(str::trim).collect();
    if actions.len() != wanted.len() {
        return Err(format!("{} actions, want {}", actions.len(), wanted.len()));
    }
    for (a, w) in actions.iter().zip(&wanted) {
        let mut parts = w.split_whitespace();
        let name = match parts.next() {
            Some("move") => "move_to",
            Some(n) => n,
            None => "",
        };
        if a["action"] != name {
            return Err(format!("{} where {name} was wanted", a["action"]));
        }
        for kv in parts {
            let (k, v) = kv.split_once('=').unwrap_or((kv, ""));
            if !field_ok(a, k, v) {
                return Err(format!("{name}: {k} is not {v}"));
            }
        }
    }
    Ok(())
}

/// Runs a table against a planner; every failing line is reported at once.
fn run_table(planner: &OfflinePlanner, table: &[(&str, &str)]) {
    let mut failures = Vec::new();
    for (command, expect) in table {
        let result = planner.plan(command);
        if let Err(why) = check(&result, expect) {
            failures.push(format!("{command:?}: {why}\n    got {}", show(&result)));
        }
    }
    println!(
        "{} passed, {} failed",
        table.len() - failures.len(),
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

pub(super) const ONE_PEN: &[(&str, &str)] = &[
    // Whole net, in many words.
    ("Scan the entire net", "inspect face=all band=all"),
    ("do a full inspection of the cage", "inspect face=all"),
    ("Check the whole thing all over", "inspect face=all"),
    ("give the net a complete 360 check", "inspect face=all"),
    ("survey the net pen", "inspect face=all band=all"),
    ("examine everything", "inspect face=all"),
    ("map the net", "inspect face=all"),
    ("patrol around the enclosure", "inspect face=all"),
    ("inspect", "inspect face=all band=all part=all"),
    // Faces by compass word.
    ("inspect the northern side", "inspect face=north"),
    ("look at the north-facing wall", "inspect face=north"),
    ("scan the eastern face", "inspect face=east"),
    ("check the southside", "inspect face=south"),
    ("examine the westward side of the pen", "inspect face=west"),
    ("inspect the S side", "inspect face=south"),
    ("inspect the E face", "inspect face=east"),
    (
        "inspect the north and east sides",
        "inspect face=north; inspect face=east",
    ),
    (
        "check the north-east side",
        "inspect face=north part=left; inspect face=east part=right",
    ),
    (
        "go to the south west corner",
        "move target=region face=south part=left",
    ),
    (
        "inspect every side except the west",
        "inspect face=north; inspect face=east; inspect face=south",
    ),
    // Bands.
    ("inspect the lower part of the net", "inspect band=bottom"),
    ("check the bottom of the cage", "inspect band=bottom"),
    ("scan the deep part", "inspect band=bottom"),
    ("look near the floor", "inspect band=bottom"),
    ("inspect the upper part", "inspect band=top"),
    ("check the top edge", "inspect band=top"),
    ("inspect at surface level", "inspect band=top"),
    ("inspect the net near the surface", "inspect band=top"),
    ("scan along the waterline", "inspect band=top"),
    ("inspect the middle of the net", "inspect band=middle"),
    ("inspect at mid-depth", "inspect band=middle"),
    ("inspect the net from top to bottom", "inspect band=all"),
    (
        "inspect the top and bottom of the east side",
        "inspect face=east band=top; inspect face=east band=bottom",
    ),
    (
        "inspect the net but not the bottom",
        "inspect band=top; inspect band=middle",
    ),
    // Parts.
    (
        "inspect the left part of the north side",
        "inspect face=north part=left",
    ),
    (
        "inspect the right-hand part of the west face",
        "inspect face=west part=right",
    ),
    (
        "inspect the centre of the south side",
        "inspect face=south part=center",
    ),
    (
        "inspect the center section of the east wall",
        "inspect face=east part=center",
    ),
    // Patterns.
    ("inspect the net in a spiral", "inspect pattern=helix"),
    (
        "do a helical pass around the cage",
        "inspect pattern=helix face=all",
    ),
    ("corkscrew down the net", "inspect pattern=helix"),
    (
        "lawnmower the east face",
        "inspect face=east pattern=zigzag",
    ),
    (
        "zig-zag over the south side",
        "inspect face=south pattern=zigzag",
    ),
    (
        "go back and forth along the west side",
        "inspect face=west pattern=zigzag",
    ),
    (
        "scan the north face in rows",
        "inspect face=north pattern=zigzag",
    ),
    (
        "do a raster scan of the east side",
        "inspect face=east pattern=zigzag",
    ),
    (
        "boustrophedon survey of the west wall",
        "inspect face=west pattern=zigzag",
    ),
    ("circle the net", "inspect pattern=orbit face=all"),
    (
        "orbit the cage at mid depth",
        "inspect pattern=orbit band=middle",
    ),
    ("loop around the pen", "inspect pattern=orbit face=all"),
    (
        "circumnavigate the net at one depth",
        "inspect pattern=orbit face=all",
    ),
    (
        "Inspect the north side. Use a spiral pattern.",
        "inspect face=north pattern=helix",
    ),
    // Detail.
    (
        "have a close look at the bottom",
        "inspect band=bottom detail=high",
    ),
    (
        "inspect the east side in detail",
        "inspect face=east detail=high",
    ),
    (
        "carefully inspect the west side",
        "inspect face=west detail=high",
    ),
    ("do a thorough inspection", "inspect detail=high"),
    ("inspect the net closely", "inspect detail=high"),
    (
        "high detail scan of the north side",
        "inspect face=north detail=high",
    ),
    (
        "take a quick look at the south side",
        "inspect face=south detail=normal",
    ),
    // Standoff, numbers and units.
    ("inspect at a 3-meter distance", "inspect standoff=3"),
    ("inspect from 3 m away", "inspect standoff=3"),
    ("inspect the net at 2m", "inspect standoff=2"),
    ("inspect with a 1.5 m standoff", "inspect standoff=1.5"),
    ("scan from three metres", "inspect standoff=3"),
    ("scan from two and a half meters", "inspect standoff=2.5"),
    ("inspect from half a metre", "inspect standoff=0.5"),
    ("inspect from a metre away", "inspect standoff=1"),
    ("inspect from 150 cm", "inspect standoff=1.5"),
    ("inspect from 6 feet", "inspect standoff=1.8288"),
    ("inspect from 40 inches", "inspect standoff=1.016"),
    ("inspect from 2 yards", "inspect standoff=1.8288"),
    (
        "keep 4 metres from the net and scan it",
        "inspect standoff=4",
    ),
    (
        "inspect the net as close as possible",
        "inspect standoff=0.5",
    ),
    (
        "inspect the net at 2 m depth",
        "inspect band=middle standoff=2",
    ),
    // Capture intervals.
    (
        "inspect the net and take a picture every meter",
        "inspect every=1",
    ),
    (
        "scan the east side, photos every 2 m",
        "inspect face=east every=2",
    ),
    (
        "inspect each metre of the net taking images",
        "inspect every=1",
    ),
    (
        "inspect the net with a snapshot every 50 cm",
        "inspect every=0.5",
    ),
    (
        "survey the west side capturing images at 3 m intervals",
        "inspect face=west every=3",
    ),
    // Defects.
    ("check for holes", "inspect face=all; detect defects=hole"),
    ("look for tears in the net", "inspect; detect defects=hole"),
    (
        "are there any rips or gaps?",
        "inspect; detect defects=hole; report",
    ),
    (
        "find breaches and openings on the east side",
        "inspect face=east; detect defects=hole",
    ),
    ("look for fouling", "inspect; detect defects=biofouling"),
    (
        "check the net for marine growth",
        "inspect; detect defects=biofouling",
    ),
    (
        // Algae is both a plant and a fouling organism: both are looked for.
        "search for algae, mussels and barnacles",
        "inspect; detect defects=biofouling,vegetation",
    ),
    ("check for seaweed", "inspect; detect defects=vegetation"),
    (
        "look for kelp and plants on the bottom",
        "inspect band=bottom; detect defects=vegetation",
    ),
    ("inspect the net for damage", "inspect; detect defects=any"),
    ("scan for issues", "inspect; detect defects=any"),
    (
        "see if anything is wrong with the net",
        "inspect; detect defects=any",
    ),
    ("check the net for problems", "inspect; detect defects=any"),
    ("look for abnormalities", "inspect; detect defects=any"),
    (
        "check for holes and fouling",
        "inspect; detect defects=hole,biofouling",
    ),
    (
        "tell me about defects",
        "inspect; detect defects=any; report",
    ),
    (
        "inspect the net and look for holes",
        "inspect; detect defects=hole",
    ),
    (
        "inspect the net, then check it for holes",
        "inspect; detect defects=hole",
    ),
    // Capture.
    ("take a picture", "move target=cage-1; capture"),
    ("snap a photo", "move target=cage-1; capture"),
    ("grab a snapshot", "move target=cage-1; capture"),
    (
        "capture an image of the north side",
        "move target=region face=north; capture",
    ),
    (
        "take a shot of the bottom right corner",
        "move face=all band=bottom part=right; capture",
    ),
    (
        "photograph the upper left part",
        "move band=top part=left; capture",
    ),
    (
        "take 3 pictures of the west side",
        "move face=west; capture; capture; capture",
    ),
    (
        "go to the lower part and take pictures",
        "move band=bottom; capture",
    ),
    (
        "go to 4 m depth and take a photo",
        "move band=bottom; capture",
    ),
    ("take a picture at the surface", "move band=top; capture"),
    // Moves.
    ("go to cage-1", "move target=cage-1"),
    ("head to cage 1", "move target=cage-1"),
    ("navigate to cage one", "move target=cage-1"),
    ("approach the net", "move target=cage-1"),
    ("move to the east side", "move target=region face=east"),
    ("go to the top of the net", "move target=region band=top"),
    ("go to x 3 y 4 depth 2", "move target=point x=3 y=4 z=2"),
    ("go to x=10, y=-4, z=3", "move target=point x=10 y=-4 z=3"),
    ("go to point (8, 2, 1.5)", "move target=point x=8 y=2 z=1.5"),
    ("dive to 3 m", "move target=region band=middle"),
    ("descend to four metres", "move target=region band=bottom"),
    // Base.
    ("go home", "move target=base"),
    ("return to base", "move target=base"),
    ("come back", "move target=base"),
    ("return", "move target=base"),
    ("dock", "move target=base"),
    ("recover the rov", "move target=base"),
    ("head back to the boat", "move target=base"),
    // Surface versus the top band.
    ("surface", "surface"),
    ("come up", "surface"),
    ("go up to the top", "surface"),
    ("go to the surface", "surface"),
    ("return to the surface", "surface"),
    ("ascend", "surface"),
    ("inspect the net and then surface", "inspect; surface"),
    ("go to the top", "move band=top"),
    // Holds.
    ("wait 30 seconds", "hold duration=30"),
    ("hold for a minute", "hold duration=60"),
    ("hover for half a minute", "hold duration=30"),
    ("stay there for two and a half minutes", "hold duration=150"),
    ("keep station for 90 s", "hold duration=90"),
    ("pause for 1 min 30 s", "hold duration=90"),
    ("hold position", "hold duration=10"),
    ("wait 45", "hold duration=45"),
    (
        "hold at the bottom for 20 seconds",
        "move band=bottom; hold duration=20",
    ),
    // Reports.
    ("inspect the net and report", "inspect; report"),
    (
        "scan the east side and send a report",
        "inspect face=east; report",
    ),
    ("inspect the net, then let me know", "inspect; report"),
    ("inspect the cage and summarise", "inspect; report"),
    (
        "check the bottom and tell me what you find",
        "inspect band=bottom; detect defects=any; report",
    ),
    // Clause order.
    (
        "first go to cage 1, then inspect the north side",
        "move target=cage-1; inspect face=north cage=cage-1",
    ),
    (
        "inspect the east side, after that the west side",
        "inspect face=east; inspect face=west",
    ),
    (
        "inspect the east side followed by the west side",
        "inspect face=east; inspect face=west",
    ),
    (
        "inspect the north side; once done, surface",
        "inspect face=north; surface",
    ),
    (
        "Inspect the net. Before that, go to cage-1.",
        "move target=cage-1; inspect",
    ),
    (
        "report, but first inspect the south side",
        "inspect face=south; report",
    ),
    (
        "before inspecting, go to cage 1",
        "move target=cage-1; inspect",
    ),
    (
        "take a photo after inspecting the north side",
        "inspect face=north; capture",
    ),
    (
        "after you inspect the net, come home",
        "inspect; move target=base",
    ),
    (
        "inspect the west side and finally go home",
        "inspect face=west; move target=base",
    ),
    (
        "go to cage-1, do a spiral inspection at 3 m, take a photo, then return to base",
        "move target=cage-1; inspect pattern=helix standoff=3; capture; move target=base",
    ),
    // Negation and repetition.
    ("inspect the net but don't take pictures", "inspect"),
    ("inspect the net without reporting", "inspect"),
    ("inspect the net twice", "inspect; inspect"),
    ("scan the whole net and inspect the entire cage", "inspect"),
    (
        "inspect the east side, then do a detailed inspection of the east side",
        "inspect face=east detail=normal; inspect face=east detail=high",
    ),
    // Light misspellings.
    ("inspcet the east side", "inspect face=east"),
    ("inspect the nothern side", "inspect face=north"),
    ("serch for barnacels", "inspect; detect defects=biofouling"),
    // British and American spelling.
    (
        "inspect the centre part from 2 metres",
        "inspect part=center standoff=2",
    ),
    (
        "inspect the center part from 2 meters",
        "inspect part=center standoff=2",
    ),
    // Regions joined by "and", and modifiers in their own clause.
    (
        "inspect the north side and the bottom of the south side",
        "inspect face=north band=all; inspect face=south band=bottom",
    ),
    (
        "inspect the bottom of the north and east sides",
        "inspect face=north band=bottom; inspect face=east band=bottom",
    ),
    (
        "Stay 1.5 metres off the net and scan the whole thing",
        "inspect standoff=1.5",
    ),
    (
        "At 3 m, scan the net, then go home",
        "inspect standoff=3; move target=base",
    ),
    (
        "Start by going to cage 1. Next, do a lawnmower pattern on the north face. Finally, report.",
        "move target=cage-1; inspect face=north pattern=zigzag; report",
    ),
    (
        "Swim to the east side, take a couple of pictures and come back",
        "move face=east; capture; capture; move target=base",
    ),
    (
        "what's wrong with the net?",
        "inspect; detect defects=any; report",
    ),
    (
        "Is there any kelp on the net?",
        "inspect; detect defects=vegetation; report",
    ),
    // Depth bounds on the whole command: the bands of the 5 m net are 0-1.7, 1.7-3.3 and
    // 3.3-5 m, and only those within the bound are worked on.
    (
        "inspect the whole pen but stay shallower than 3 m",
        "inspect face=all band=top",
    ),
    ("inspect the net, staying above 2 m", "inspect band=top"),
    ("inspect the net but not below 3 m", "inspect band=top"),
    ("inspect the net but don't go below 3 m", "inspect band=top"),
    (
        "inspect the net without going deeper than 4 m",
        "inspect band=top; inspect band=middle",
    ),
    (
        "stay above 3 m and inspect the east side",
        "inspect face=east band=top",
    ),
    (
        "inspect the north side, then the south side, never deeper than 3.5 m",
        "inspect face=north band=top; inspect face=north band=middle; \
         inspect face=south band=top; inspect face=south band=middle",
    ),
    ("inspect the net deeper than 3 m", "inspect band=bottom"),
    (
        "from 1.5 metres away and no deeper than 2 m, scan the net",
        "inspect band=top standoff=1.5",
    ),
    ("inspect the net above 10 m depth", "inspect band=all"),
    (
        "move to the north side, no deeper than 3 m",
        "move face=north band=top",
    ),
    (
        "inspect the bottom of the net, staying above 3 m",
        "!bottom band of cage-1",
    ),
    ("inspect the net, max depth 1 m", "!no third of its net"),
    (
        "go to x 3 y 4 depth 4 but stay above 3 m",
        "!stay above 3 m",
    ),
    ("don't go deeper than 2 m", "!nothing is left to do"),
    // A pen is approached at mid-net (2.5 m): under a bound, at a band within it.
    (
        "go to cage-1 and take a photo, staying above 2 m",
        "move target=region cage=cage-1 band=top; capture",
    ),
    (
        "go to cage-1 and take a photo, no deeper than 4 m",
        "move target=cage-1; capture",
    ),
    // Depth ranges: the bands at least half inside the range, else the one most inside it.
    (
        "inspect the net between 2 and 4 m depth",
        "inspect band=middle standoff=2",
    ),
    (
        "inspect the net at depths between 2 and 4 metres",
        "inspect band=middle standoff=2",
    ),
    (
        "inspect the net from 1 to 3 m depth",
        "inspect band=middle standoff=2",
    ),
    ("inspect the net between 0 and 5 m deep", "inspect band=all"),
    (
        "inspect the net between 0.5 and 3.5 m deep",
        "inspect band=top; inspect band=middle",
    ),
    (
        "inspect the east side between 1.5 and 2 m depth",
        "inspect face=east band=middle",
    ),
    (
        "inspect the net between 6 and 8 m depth",
        "!outside the net",
    ),
    ("inspect from 2 m away", "inspect band=all standoff=2"),
    (
        "inspect the net down to 3 m",
        "inspect band=top; inspect band=middle",
    ),
    ("scan down to 5 m", "inspect band=all"),
    ("go down to 3 m", "move band=middle"),
    // Vertical moves to a depth, and patterns flown with a verb of motion.
    ("rise to 2 m", "move band=middle"),
    ("come up to 1 m", "move band=top"),
    ("go up to 1 m", "move band=top"),
    ("climb to 1 m", "move band=top"),
    ("drop to 4 m", "move band=bottom"),
    ("go up", "surface"),
    (
        "fly a spiral from top to bottom at 2m",
        "inspect face=all band=all pattern=helix standoff=2",
    ),
    (
        "swim in a lawnmower pattern over the east side",
        "inspect face=east pattern=zigzag",
    ),
    ("fly to the base in a spiral", "move target=base"),
    // Repeats, and a bare "check" that asks for the inspection just said.
    (
        "circle the pen three times",
        "inspect pattern=orbit; inspect pattern=orbit; inspect pattern=orbit",
    ),
    (
        "inspect the east side and check it again",
        "inspect face=east; inspect face=east",
    ),
    (
        "I think there's a hole on the south side near the bottom, can you check?",
        "inspect face=south band=bottom; detect defects=hole",
    ),
    // Self-corrections: what follows replaces what came before, of the same kind.
    (
        "inspect the north, no wait, the south side",
        "inspect face=south",
    ),
    (
        "inspect the pen with the spiral, no actually use the lawnmower",
        "inspect pattern=zigzag",
    ),
    (
        "inspect the south side. actually make that the west side",
        "inspect face=west",
    ),
    (
        "inspect the east side, sorry, I meant west",
        "inspect face=west",
    ),
    (
        "inspect the north side at 2 m, no, 3 m",
        "inspect face=north standoff=3",
    ),
    ("go to cage 1, no, go home", "move target=base"),
    ("inspect the net, no photos", "inspect"),
    (
        "sorry to bother you, can you inspect the east side",
        "inspect face=east",
    ),
    // "The same", and a "then" with only a new way to fly: a second pass.
    (
        "inspect the net at 3 m then at 1.5 m with high detail",
        "inspect standoff=3 detail=normal; inspect standoff=1.5 detail=high",
    ),
    (
        "inspect the west face at 2m. do the same at 1m",
        "inspect face=west standoff=2; inspect face=west standoff=1",
    ),
    (
        "look for holes on the north side. after that do the same on the west side",
        "inspect face=north; detect defects=hole; inspect face=west; detect defects=hole",
    ),
    (
        "take a picture of the north side, then the same on the south side",
        "move face=north; capture; move face=south; capture",
    ),
    (
        "inspect the north face, do the same again",
        "inspect face=north; inspect face=north",
    ),
    (
        "Inspect the north side. Use a spiral pattern.",
        "inspect face=north pattern=helix",
    ),
    // Words that used to be filler, and structures the site model lacks.
    (
        "inspect everything but the bottom",
        "inspect band=top; inspect band=middle",
    ),
    (
        "inspect around the net at a depth of no more than two meters",
        "inspect face=all band=top",
    ),
    (
        "inspect the net no more than 2 m from the net",
        "inspect band=all standoff=2",
    ),
    (
        "look at the net 3 meters down",
        "inspect band=middle standoff=2",
    ),
    (
        "go to the east side and look around for holes",
        "move face=east; inspect face=east; detect defects=hole",
    ),
    (
        "check for holes and get back to me",
        "inspect; detect defects=hole; report",
    ),
    ("is the net ok?", "inspect; detect defects=any; report"),
    ("ok, inspect the net", "inspect"),
    (
        "check the net where the sinker tube is",
        "inspect band=bottom",
    ),
    ("inspect the floating collar", "inspect band=top"),
    ("check the mooring lines for fouling", "!mooring lines"),
    ("check the bird net for holes", "!bird net"),
    ("capture an image, don't move", "!without moving"),
    // Refusals.
    ("don't inspect", "!nothing is left to do"),
    ("Bake me a cake", "!net-pen work"),
    ("what's the weather", "!net-pen work"),
    ("tell me a joke", "!net-pen work"),
    ("", "!empty"),
    ("   ...   ", "!empty"),
    ("asdf qwer zxcv", "!net-pen work"),
    ("inspect cage-9", "!cage-1"),
    ("go to pen 4", "!no cage 4"),
    ("dive to 500 m", "!maximum depth"),
    ("go to x 3 y 4 depth 50", "!maximum depth"),
    ("inspect from 5 cm", "!minimum standoff"),
    ("inspect from 12 m away", "!maximum inspection standoff"),
    ("hold for 20 minutes", "!longest allowed hold"),
    ("move forward 2 m", "!relative moves"),
    ("turn left", "!relative moves"),
    ("go", "!where should"),
    ("send a report", "!nothing to report"),
    ("go to x 3 y 4", "!full point"),
    ("descend to 10 m", "!outside the net"),
    ("inspect the net and then bake a cake", "!bake a cake"),
    // Found by a second probe of 150 commands in operators' voices.
    ("hold for a full hour", "!longest allowed hold"),
    (
        "inspection net all sides, distance 1,5 m",
        "inspect standoff=1.5",
    ),
    (
        "inspect the north side at for meters",
        "inspect face=north standoff=4",
    ),
    ("check the net four holes", "inspect; detect defects=hole"),
    (
        "go to x minus five y three depth one point five",
        "move x=-5 y=3 z=1.5",
    ),
    ("hold for a quarter of a minute", "hold duration=15"),
    (
        "check the pen wall at the splash zone for fouling",
        "inspect band=top; detect defects=biofouling",
    ),
    (
        "check for predator bites near the bottom of the north panel",
        "inspect face=north band=bottom; detect defects=hole",
    ),
    (
        "trim down to 4 m and grab a still",
        "move band=bottom; capture",
    ),
    (
        "sweep the north panel, tight standoff",
        "inspect face=north standoff=1",
    ),
    (
        "inspect the east side close to the net",
        "inspect face=east standoff=1",
    ),
    ("bring her up", "surface"),
    ("wait a moment", "hold duration=10"),
    (
        "after finish inspect please return to the base",
        "inspect; move target=base",
    ),
    (
        "start at the west side, spiral down the whole pen, then report and return to base",
        "move face=west; inspect pattern=helix; report; move target=base",
    ),
    (
        "first inspect the top band of the east face, then the middle band, then the bottom band",
        "inspect face=east band=top; inspect face=east band=middle; \
         inspect face=east band=bottom",
    ),
    (
        "don't return to base after the inspection, just surface",
        "inspect; surface",
    ),
    (
        "look for tears on the west side and if you see one photograph it and surface",
        "inspect face=west; detect defects=hole; capture; surface",
    ),
    (
        "inspect the net, no need for high detail",
        "inspect detail=normal",
    ),
    (
        "inspect the south side but not the bottom, and don't use a spiral",
        "inspect face=south band=top pattern=zigzag; inspect face=south band=middle pattern=zigzag",
    ),
    (
        "inspect the east side in high detail. hmm, actually normal detail is fine",
        "inspect face=east detail=normal",
    ),
    ("pilot to rov, hold station thirty secs", "hold duration=30"),
    (
        "north face, bottom third, zigzag, go",
        "inspect face=north band=bottom pattern=zigzag",
    ),
    (
        "Thanks for the last dive. Now please look at the top of the pen on the west side for tears.",
        "inspect face=west band=top; detect defects=hole",
    ),
    (
        "remove the dead fish from the bottom",
        "!no other sensors or tools",
    ),
    (
        "clean the net on the east side",
        "!no other sensors or tools",
    ),
    ("don't clean anything, just inspect the net", "inspect"),
    (
        "how does the east side look?",
        "inspect face=east; detect defects=any; report",
    ),
    ("go up two meters", "!relative moves"),
    ("go up to 1 m", "move band=top"),
    // Found by a third, blind probe of 120 commands.
    (
        "look at the east side but leave out the right part",
        "inspect face=east part=left; inspect face=east part=center",
    ),
    (
        "do the north face, no need for photos, no report",
        "inspect face=north",
    ),
    (
        "check for fouling but ignore the vegetation",
        "inspect; detect defects=biofouling",
    ),
    (
        "inspect the west side, no lawnmower please",
        "inspect face=west pattern=auto",
    ),
    (
        "could you go and look at the east side?",
        "inspect face=east",
    ),
    (
        "do the east face with a zigzag at one metre, hang on, make it one and a half",
        "inspect face=east pattern=zigzag standoff=1.5",
    ),
    (
        "inspect north side, cancel that, just go home",
        "move target=base",
    ),
    (
        "spiral the net then surface, actually return to base instead of surfacing",
        "inspect pattern=helix; move target=base",
    ),
    (
        "descend to two metres, hold ten seconds, then do an orbit at that depth",
        "move band=middle; hold duration=10; inspect pattern=orbit",
    ),
    (
        "take a picture at the bottom of the east face and another one at the top",
        "move face=east band=bottom; capture; move face=east band=top; capture",
    ),
    (
        "Inspect the north face; capture_every 0.75 m; detail high.",
        "inspect face=north detail=high every=0.75",
    ),
    ("hold for one minute thirty", "hold duration=90"),
    (
        "spiral at tree meters around the cage",
        "inspect pattern=helix standoff=3",
    ),
    (
        "hover at the pen for a minute and a half",
        "move target=cage-1; hold duration=90",
    ),
    ("fly round the pen at mid-depth", "inspect band=middle"),
    (
        "keep at least one metre below the surface while you inspect the south side",
        "inspect face=south band=middle; inspect face=south band=bottom",
    ),
    (
        "photograph the west face three times from the bottom band",
        "move face=west band=bottom; capture; capture; capture",
    ),
    (
        "do two laps of the pen at mid depth",
        "inspect band=middle pattern=orbit; inspect band=middle pattern=orbit",
    ),
    (
        "has anything grown on the north face since last week?",
        "inspect face=north; detect defects=biofouling; report",
    ),
    (
        "what does the bottom of the net look like?",
        "inspect band=bottom; detect defects=any; report",
    ),
    (
        "can u chek the sout side 4 holes pls",
        "inspect face=south; detect defects=hole",
    ),
    ("how deep is the net?", "!asks a question"),
    (
        "measure the oxygen level near the bottom",
        "!no other sensors",
    ),
    (
        "Right, plan for this morning: inspect the east side then return home",
        "inspect face=east; move target=base",
    ),
    (
        "full net survey, helical, standoff 2.5 metres, stills every metre, over",
        "inspect pattern=helix standoff=2.5 every=1",
    ),
    (
        "go to the point north 4 east 4 at 2 metres depth",
        "move x=4 y=4 z=2",
    ),
    (
        "go to coordinates south 3 west 6 at depth 1",
        "move x=-3 y=-6 z=1",
    ),
    (
        "kelp building up on the west wall down low, mind checking?",
        "inspect face=west band=bottom; detect defects=vegetation",
    ),
    // Found by a fourth, blind probe of 120 commands.
    (
        "helix the whole net, one point eight off",
        "inspect pattern=helix standoff=1.8",
    ),
    (
        "Um, I reckon there's some weed on the lower south side, could you take a gander?",
        "inspect face=south band=bottom; detect defects=vegetation",
    ),
    (
        "Task: orbit survey of the top band at 4 m standoff. On completion, return the vehicle to base.",
        "inspect band=top pattern=orbit standoff=4; move target=base",
    ),
    (
        "Inspection scope: all faces excluding east. Pattern: lawnmower. Deliverable: report.",
        "inspect face=north pattern=zigzag; inspect face=south pattern=zigzag; \
         inspect face=west pattern=zigzag; report",
    ),
    ("inspect the wet side", "inspect face=west"),
    (
        "check the sow side for fowling",
        "inspect face=south; detect defects=biofouling",
    ),
    ("insect the net for tares", "inspect; detect defects=hole"),
    (
        "lawn more the west side",
        "inspect face=west pattern=zigzag",
    ),
    (
        "please you are making the inspection of south side in close distance, high quality",
        "inspect face=south standoff=1 detail=high",
    ),
    (
        "go look north side if it have hole, after come back",
        "inspect face=north; detect defects=hole; move target=base",
    ),
    (
        "make waiting 1 minute and after go up",
        "hold duration=60; surface",
    ),
    (
        "take a photo after inspecting the north side",
        "inspect face=north; capture",
    ),
    (
        "pop down to mid-water on the north side and hover for a bit",
        "move face=north band=middle; hold duration=10",
    ),
    (
        "stay 5 feet off the net and lawnmower the south face",
        "inspect face=south pattern=zigzag standoff=1.524",
    ),
    (
        "check the east side for tears, photograph anything you find, write it up and return to the boat",
        "inspect face=east; detect defects=hole; capture; report; move target=base",
    ),
    (
        "survey the north face then the east face then the south face then the west face, all at one and a half metres",
        "inspect face=north standoff=1.5; inspect face=east standoff=1.5; \
         inspect face=south standoff=1.5; inspect face=west standoff=1.5",
    ),
    (
        "do the west side first and the east side second, both in high detail",
        "inspect face=west detail=high; inspect face=east detail=high",
    ),
    (
        "descend to 4 m, take a photo, come up to 1 m, take another",
        "move band=bottom; capture; move band=top; capture",
    ),
    (
        "orbit the cage at 2 metres, er, no, 2.5",
        "inspect pattern=orbit standoff=2.5",
    ),
    (
        "spiral the pen... on second thought, lawnmower it",
        "inspect pattern=zigzag",
    ),
    (
        "surface, actually no, just hold for 30 seconds",
        "hold duration=30",
    ),
    (
        "look at all faces except the north one, middle band only",
        "inspect face=east band=middle; inspect face=south band=middle; \
         inspect face=west band=middle",
    ),
    (
        "is the west side clean?",
        "inspect face=west; detect defects=any; report",
    ),
    (
        "inspect the west face, don't go past 3.5 m depth",
        "inspect face=west band=top; inspect face=west band=middle",
    ),
    (
        "inspect the east side between the surface and 3.5 m",
        "inspect face=east band=top; inspect face=east band=middle",
    ),
    (
        "inspect the south face, then go back over it in high detail",
        "inspect face=south; inspect face=south detail=high",
    ),
    (
        "look at the bottom of the west side, then the same on the east",
        "inspect face=west band=bottom; inspect face=east band=bottom",
    ),
    (
        "check the west side and if it's all fine, return to base",
        "inspect face=west detail=normal; move target=base",
    ),
    ("inspect pen B", "!no pen `B`"),
    ("feed the salmon in cage-1", "!no other sensors or tools"),
    ("move over here and hover", "!where should"),
    (
        "hiya, when you've got a sec could you nip down and grab a photo of the centre of the east panel, cheers",
        "move face=east part=center; capture",
    ),
    // A review of the rules above: ordinary commands they must not spoil.
    ("don't inspect the north face", "!only says what not to do"),
    (
        "don't take photos of the north face",
        "!only says what not to do",
    ),
    ("do a simple inspection of the net", "inspect"),
    ("keep clear of the net and go home", "move target=base"),
    (
        "inspect the net, stay clear of the bottom",
        "inspect band=top; inspect band=middle",
    ),
    (
        "fly a tighter spiral around the net",
        "inspect pattern=helix",
    ),
    ("check the repair on the north face", "inspect face=north"),
    (
        "inspect the patched area on the east side",
        "inspect face=east",
    ),
    ("inspect the net and keep the video feed on", "inspect"),
    (
        "take a sample picture of the net",
        "move target=cage-1; capture",
    ),
    ("inspect a quarter of the net", "inspect standoff=2"),
    (
        "inspect the net then wait, actually 20 seconds",
        "inspect; hold duration=20",
    ),
    (
        "inspect the net for holes, never mind the fouling",
        "inspect; detect defects=hole",
    ),
    (
        "inspect the north side, then hold 10 seconds, then the bottom band",
        "inspect face=north; hold duration=10; inspect band=bottom",
    ),
    ("thanks go home", "move target=base"),
    (
        "the right part, then the left part",
        "inspect part=right; inspect part=left",
    ),
    ("how is the current", "!found none of that"),
    (
        "how's the fouling on the west side",
        "inspect face=west; detect defects=biofouling; report",
    ),
    (
        "inspect the whole net, starting from the top band",
        "inspect band=all",
    ),
    (
        "go close to the net and take a picture",
        "move target=cage-1; capture",
    ),
    ("use a spiral, not a lawnmower", "inspect pattern=helix"),
    (
        "inspect the net but don't inspect the north face",
        "inspect face=east; inspect face=south; inspect face=west",
    ),
    (
        "inspect what looks like a hole on the north face",
        "inspect face=north; detect defects=hole",
    ),
    (
        "can you tell me what the net looks like",
        "inspect; detect defects=any; report",
    ),
    // Structures operators use, read by construction.
    ("Go to east 6, north 0, depth 1.5.", "move x=0 y=6 z=1.5"),
    ("N5 E-3 D2 then photo", "move x=5 y=-3 z=2; capture"),
    (
        "go to 14 meters east 9 meters north 2 meters down",
        "move x=9 y=14 z=2",
    ),
    ("depth 1.5, east 0, north 7 - go", "move x=7 y=0 z=1.5"),
    (
        "Topside to ROV: hold three zero seconds, over.",
        "hold duration=30",
    ),
    (
        "Hold for five minutes, actually make it two.",
        "hold duration=120",
    ),
    (
        "inspect the north face at 3\u{bd} m standoff",
        "inspect face=north standoff=3.5",
    ),
    (
        "Inspect the east face, but skip the top and bottom bands.",
        "inspect face=east band=middle",
    ),
    (
        "photo, wait 10 s, photo",
        "move target=cage-1; capture; hold duration=10; capture",
    ),
    (
        "inspect the west face, right part, close look",
        "inspect face=west part=right detail=high",
    ),
    (
        "Work order WO-8887 (cage-1 net inspection). 1) hold position for 9 minutes. (2) go to the net.",
        "hold duration=540; move target=cage-1",
    ),
    (
        "go check the west face... actually no, skip it, just come home",
        "move target=base",
    ),
    (
        "Go to the centre of the pen at 2 metres depth",
        "!inside the net",
    ),
    (
        "Cut a section out of the net on the east face.",
        "!beyond it",
    ),
    ("inspect the net and then bake a cake", "!not one of those"),
];

#[test]
fn paraphrases_on_the_paper_site() {
    run_table(&one_pen(), ONE_PEN);
}

const TWO_PENS: &[(&str, &str)] = &[
    ("inspect cage-2", "inspect cage=cage-2"),
    ("inspect cage 2", "inspect cage=cage-2"),
    (
        "check pen two for holes",
        "inspect cage=cage-2; detect defects=hole",
    ),
    ("scan net pen 2", "inspect cage=cage-2"),
    ("inspect the second cage", "inspect cage=cage-2"),
    ("inspect the 2nd pen", "inspect cage=cage-2"),
    ("inspect the first cage", "inspect cage=cage-1"),
    (
        "go to cage number 2 and take a photo",
        "move target=cage-2; capture",
    ),
    ("inspect cage no 2", "inspect cage=cage-2"),
    (
        "inspect all cages",
        "inspect cage=cage-1; inspect cage=cage-2",
    ),
    (
        "check both pens for fouling",
        "inspect cage=cage-1; detect defects=biofouling; inspect cage=cage-2; detect defects=biofouling",
    ),
    (
        "go to cage 2 and inspect the east side",
        "move target=cage-2; inspect cage=cage-2 face=east",
    ),
    (
        "inspect cage 2 then cage 1",
        "inspect cage=cage-2; inspect cage=cage-1",
    ),
    ("inspect the third cage", "!cage-1 and cage-2"),
    ("inspect cage-9", "!cage-1 and cage-2"),
    ("take a picture", "move target=cage-1; capture"),
];

#[test]
fn cages_are_grounded_against_the_world() {
    run_table(&two_pens(), TWO_PENS);
}

#[test]
fn confidence_follows_understanding() {
    let p = one_pen();
    let sure = p.plan("inspect the east side").map(|d| d.confidence);
    assert_eq!(sure, Ok(1.0));
    let typo = p
        .plan("inspcet the east side")
        .map(|d| d.confidence)
        .unwrap_or(1.0);
    assert!(typo < 1.0, "{typo}");
    let noisy = p
        .plan("inspect the east side quasimodo frobnicate")
        .map(|d| d.confidence)
        .unwrap_or(1.0);
    assert!(noisy < typo, "{noisy}");
    let guessed = p
        .plan("take a picture")
        .map(|d| d.confidence)
        .unwrap_or(1.0);
    assert!(guessed < 1.0);
}

/// Structures operators write and say, each planned in full and with confidence: work orders
/// of "Key: value" lines, questions answered by the order after them, repeats and references
/// back, speech-to-text homophones, dates and sign-offs.
const STRUCTURES: &[(&str, &str)] = &[
    (
        "WO-2291 | 2024-03-14\nTask: Net inspection\nRegion: east face, bottom band\n\
         Pattern: zigzag\nStandoff: 2 m\nDetail: high\nDefects: holes",
        "inspect face=east band=bottom pattern=zigzag standoff=2 detail=high; \
         detect defects=hole",
    ),
    (
        "ticket: 4410\nface: west\nband: top\npart: center\nstandoff: 1 m\npattern: spiral\n\
         capture every: 0.5 m",
        "inspect face=west band=top part=center standoff=1 pattern=helix every=0.5",
    ),
    (
        "Ref: NET-88\nArea: south face, bottom band, left\nIssue: suspected tear\n\
         Action: inspection at 1 m standoff, detect holes, report",
        "inspect face=south band=bottom part=left standoff=1; detect defects=hole; report",
    ),
    (
        "Task 1: Inspect the west face, middle band\nPattern: lawnmower\nTask 2: Report",
        "inspect face=west band=middle pattern=zigzag; report",
    ),
    (
        "Work order 7781 (2025-01-20)\n- Move to base\n- Surface",
        "move target=base; surface",
    ),
    (
        "Please inspect the east face for holes.\n\nBest,\nSiobhan",
        "inspect face=east; detect defects=hole",
    ),
    (
        "Is there any weed on the north face? Check it in high detail and send me a report.",
        "inspect face=north detail=high; detect defects=vegetation; report",
    ),
    (
        "Is the south face net still intact? Please check it for breaches at high detail.",
        "inspect face=south detail=high; detect defects=hole",
    ),
    (
        "Run the lawnmower over the south face, then do it again.",
        "inspect face=south pattern=zigzag; inspect face=south pattern=zigzag",
    ),
    (
        "Inspect the north face at 2 m standoff. Then do it again at 1 m.",
        "inspect face=north standoff=2; inspect face=north standoff=1",
    ),
    (
        "Orbit the pen three times at 4 m.",
        "inspect pattern=orbit standoff=4; inspect pattern=orbit standoff=4; \
         inspect pattern=orbit standoff=4",
    ),
    (
        "Check the whole net except the top band for tears.",
        "inspect band=middle; detect defects=hole; inspect band=bottom; detect defects=hole",
    ),
    (
        "check the north face for holes, then the east. thanks x",
        "inspect face=north; detect defects=hole; inspect face=east; detect defects=hole",
    ),
    (
        "First, move to the east face. Second, hold 10 s. Third, inspect it at 1.5 m.",
        "move face=east; hold duration=10; inspect face=east standoff=1.5",
    ),
    (
        "hold position too minutes then come up",
        "hold duration=120; surface",
    ),
    ("hold for for minutes", "hold duration=240"),
    (
        "go to north five east five depth to",
        "move target=point x=5 y=5 z=2",
    ),
    (
        "Inspect the north face from nought point eight metres.",
        "inspect face=north standoff=0.8",
    ),
    (
        "inspect east face top band, lawnmower, standoff one, pictures every one point five",
        "inspect face=east band=top pattern=zigzag standoff=1 every=1.5",
    ),
    (
        "Hold for two and a half minutes at the base.",
        "move target=base; hold duration=150",
    ),
    (
        "hey, quick favour, the weather's turning so can you check the west face for kelp?",
        "inspect face=west; detect defects=vegetation; report",
    ),
    (
        "JOB: photo survey | AREA: west face, center part | STANDOFF: 1 m | \
         PHOTO INTERVAL: 0.5 m | DETAIL: high",
        "inspect face=west part=center standoff=1 every=0.5 detail=high",
    ),
    (
        "mode=inspect; face=north; part=right; band=top; detail=high; standoff_m=0.8",
        "inspect face=north part=right band=top detail=high standoff=0.8",
    ),
    (
        "1. Move to the pen\n2. Hold 30 seconds\n3. Inspect the whole net\n4. Report\n5. Surface",
        "move target=cage-1; hold duration=30; inspect face=all; report; surface",
    ),
    (
        "Morning! The salmon were jumping a lot near the east side and visibility is about \
         4 m. Can you check the south face for rips?",
        "inspect face=south; detect defects=hole",
    ),
    (
        "kelp has been building up on the west side after all the rain. Can you have a \
         look at the west face top band?",
        "inspect face=west band=top; detect defects=vegetation",
    ),
    (
        "Is there weed on the bottom band? Check the west and then the south face.",
        "inspect face=west band=bottom; detect defects=vegetation; \
         inspect face=south band=bottom; detect defects=vegetation",
    ),
    (
        "Right part of the west face, top band: go there and hold 15 seconds.",
        "move face=west band=top part=right; hold duration=15",
    ),
    (
        "South face middle band, hold 2 min, photo, go home.",
        "move face=south band=middle; hold duration=120; capture; move target=base",
    ),
    (
        "Can you send the ROV round the north face at around eight feet for any tears?",
        "inspect face=north standoff=2.4384; detect defects=hole",
    ),
    (
        "Inspect every face except the north one, not the center.",
        "inspect face=east part=left; inspect face=east part=right; \
         inspect face=south part=left; inspect face=south part=right; \
         inspect face=west part=left; inspect face=west part=right",
    ),
    (
        "Go to E 20, N -15, 5 m.",
        "move target=point x=-15 y=20 z=5",
    ),
    (
        "go two the north face and wait for won minute",
        "move face=north; hold duration=60",
    ),
    (
        "Inspect the north face top band from one and three quarter metres.",
        "inspect face=north band=top standoff=1.75",
    ),
    (
        "go to the pen inspect the top band with a spiral pattern at two meters take a \
         picture and then surface",
        "move target=cage-1; inspect band=top pattern=helix standoff=2; capture; surface",
    ),
    (
        "Request capture of a still image at a position 6 m north and 0 m east of the pen \
         centre, at 2 m depth.",
        "move target=point x=6 y=0 z=2; capture",
    ),
    (
        "Cage-1 inspection, east and west faces, top band, lawnmower, 2 m, over.",
        "inspect face=east band=top pattern=zigzag standoff=2; \
         inspect face=west band=top pattern=zigzag standoff=2",
    ),
    (
        "Go to the middle band of the west face and take a picture. Then do the same on the \
         east face.",
        "move face=west band=middle; capture; move face=east band=middle; capture",
    ),
    (
        "The salmon are looking a bit sluggish today. Anyway, check the whole net for holes.",
        "inspect face=all; detect defects=hole",
    ),
    (
        "We have seen maybe a hole in the west side, at the bottom. Please look close, high \
         detail, 1 meter.",
        "inspect face=west band=bottom detail=high standoff=1; detect defects=hole",
    ),
    (
        "chk holes n weed on the W fce btm band",
        "inspect face=west band=bottom; detect defects=hole,vegetation",
    ),
    (
        "topside to rov get a photo break report your findings over",
        "move target=cage-1; capture; report",
    ),
    (
        "How deep does the net go? Anyway, inspect the bottom band on the west face",
        "inspect face=west band=bottom",
    ),
    (
        "Ok so plan for this arvo: 1) pen 2) top band east face, high detail 3) report 4) home.",
        "move target=cage-1; inspect face=east band=top detail=high; report; move target=base",
    ),
    (
        "Take a photo. And another. And another one.",
        "move target=cage-1; capture; capture; capture",
    ),
    (
        "Photos for the claim: go to 6 north 0 east at 2 m depth, take a picture, then 0 north \
         6 east same depth, picture.",
        "move target=point x=6 y=0 z=2; capture; move target=point x=0 y=6 z=2; capture",
    ),
    (
        "4.5 north, 0 east, 2.5 deep. Hold 2 min there.",
        "move target=point x=4.5 y=0 z=2.5; hold duration=120",
    ),
    (
        "Take it down to 60 feet directly below the pen centre and hold 30 s.",
        "move target=point x=0 y=0 z=18.288; hold duration=30",
    ),
    (
        "Insurer wants a snapshot from each face: north, east, south, west, all at the middle band.",
        "move face=north band=middle; capture; move face=east band=middle; capture; \
         move face=south band=middle; capture; move face=west band=middle; capture",
    ),
    (
        "Btm band. all round. weed + tears. hi det.",
        "inspect band=bottom detail=high; detect defects=vegetation,hole",
    ),
    (
        "Gusts to 40 knots - hold at the base for five minutes, then we'll see.",
        "move target=base; hold duration=300",
    ),
    (
        "Right, have a wee look at the west face for any rips, and give us a photo of it after, aye?",
        "inspect face=west; detect defects=hole; capture",
    ),
    (
        "ROV, inspect south face, standoff two decimal five, over.",
        "inspect face=south standoff=2.5",
    ),
    (
        "We replaced a panel on the east face, left side, last week. Could you do a close, \
         high-detail look at that bit for tears, at 1 m?",
        "inspect face=east part=left detail=high standoff=1; detect defects=hole",
    ),
    (
        "Barge to ROV, have a good look for holes in the west bottom band, then come home. Over.",
        "inspect face=west band=bottom; detect defects=hole; move target=base",
    ),
    (
        "Maintain station at the current location for 180 seconds.",
        "hold duration=180",
    ),
    (
        "rov take a picture hold one minute take a picture",
        "move target=cage-1; capture; hold duration=60; capture",
    ),
    (
        "Bring it back to the dock please and get it up on the surface. Cheers all.",
        "move target=base; surface",
    ),
    (
        "zig zag the wset face top bnad 2m stand off",
        "inspect face=west band=top pattern=zigzag standoff=2",
    ),
    (
        "go to the noth face and hlod 30 sec",
        "move face=north; hold duration=30",
    ),
    (
        "Go to the point ten metres north of the base, at the surface.",
        "move target=point x=0 y=-7 z=0",
    ),
    (
        "Park it for ten minutes, we're changing shift.",
        "hold duration=600",
    ),
    (
        "can u get a pic at base before u go down",
        "move target=base; capture",
    ),
    (
        "pls inspct whole cage 4 defects n report",
        "inspect face=all; detect defects=any; report",
    ),
    (
        "Following yesterday's seal incident, could you please have the ROV check the west side \
         of the pen for any tears and send us a report?",
        "inspect face=west; detect defects=hole; report",
    ),
    ("Actually, just send it to the pen.", "move target=cage-1"),
    (
        "Reposition: south face / top band / left section.",
        "move face=south band=top part=left",
    ),
    (
        "Tides are running hard, keep it short: quick auto inspection of the east face at 3 m and \
         back to base.",
        "inspect face=east pattern=auto standoff=3; move target=base",
    ),
    (
        "Survey the west face with photos every metre and a half.",
        "inspect face=west every=1.5",
    ),
    (
        "mate can you have a squiz at the top of the net all the way round for any growth, cheers",
        "inspect band=top; detect defects=biofouling",
    ),
    (
        "Go to the north face, left part, and hold 40 seconds so we can watch the feed.",
        "move face=north part=left; hold duration=40",
    ),
    (
        "Next waypoint: west face, bottom band, centre.",
        "move face=west band=bottom part=center",
    ),
    (
        "Go in point: 5 meter to south, 7 meter to west, 3 meter deep. After, photo.",
        "move target=point x=-5 y=-7 z=3; capture",
    ),
    (
        "inspect whole net w/ orbit @ 1.5m, detail hi",
        "inspect face=all pattern=orbit standoff=1.5 detail=high",
    ),
    (
        "Photograph the west face top band and send it to me",
        "move face=west band=top; capture; report",
    ),
    (
        "inspect the south face full stop look for holes full stop report full stop",
        "inspect face=south; detect defects=hole; report",
    ),
    (
        "First, please do a high-detail check of the whole net for holes. After that, take a \
         photo of the east face. Once that's done, send me the report.",
        "inspect face=all detail=high; detect defects=hole; move face=east; capture; report",
    ),
    (
        "Dear pilot, due to a plankton bloom we've seen some weed on the net. Please inspect \
         the whole pen for algae with a lawnmower pattern at 2 m standoff.",
        "inspect face=all pattern=zigzag standoff=2; detect defects=vegetation,biofouling",
    ),
    // Points with the number before each direction, and shorthand with signs.
    (
        "Hold at 2 north 5 east 1 m for 30 s.",
        "move target=point x=2 y=5 z=1; hold duration=30",
    ),
    (
        "Go to 30 feet deep at 20 north 20 east.",
        "move target=point x=20 y=20 z=9.144",
    ),
    ("goto x15 y-5 z6", "move target=point x=15 y=-5 z=6"),
    // Speech-to-text's sound-alikes.
    (
        "go two ten north five east depth three",
        "move target=point x=10 y=5 z=3",
    ),
    ("hold four thirty seconds", "hold duration=30"),
    (
        "take a picture then hold four one minute then come back",
        "move target=cage-1; capture; hold duration=60; move target=base",
    ),
    (
        "inspect the east phase four holes",
        "inspect face=east; detect defects=hole",
    ),
    (
        "inspect the write part of the south face",
        "inspect face=south part=right",
    ),
    (
        "inspect the north face bottom band and right the findings",
        "inspect face=north band=bottom; report",
    ),
    (
        "take a photo and than go home",
        "move target=cage-1; capture; move target=base",
    ),
    (
        "check all faces accept the west four holes",
        "inspect face=north; detect defects=hole; inspect face=east; detect defects=hole; \
         inspect face=south; detect defects=hole",
    ),
    // "but" after the whole net excludes; a new place to go replaces the old one.
    (
        "evrything but the middle band zigzag 2m",
        "inspect band=top pattern=zigzag standoff=2; inspect band=bottom pattern=zigzag standoff=2",
    ),
    (
        "go to the south face, scratch that, go home",
        "move target=base",
    ),
    // Words qualifying the work, and statements of what is happening.
    (
        "Scope of work: Visual inspection of the top band of the east face, left part, zigzag \
         pattern.",
        "inspect face=east band=top part=left pattern=zigzag",
    ),
    (
        "We're seeing gill damage in the fish and I suspect hydroids on the net. Could you \
         check the whole net for fouling at high detail?",
        "inspect face=all detail=high; detect defects=biofouling",
    ),
    (
        "Fish look happy. Could you run the ROV along the north face and look for any fouling?",
        "inspect face=north; detect defects=biofouling; report",
    ),
    // A move said with the vehicle as object, "of it", "after" as "then".
    (
        "Take the ROV to the cage and then inspect the east face",
        "move target=cage-1; inspect face=east",
    ),
    (
        "Go to the south face and then run a lawnmower pass over the bottom band of it",
        "move face=south; inspect face=south band=bottom pattern=zigzag",
    ),
    (
        "Hold position one minute, after take picture, after go back base.",
        "hold duration=60; move target=cage-1; capture; move target=base",
    ),
    (
        "Inspect the east face at 4 m depth, 3 m off.",
        "inspect face=east band=bottom standoff=3",
    ),
    (
        "ROV one, Topside, roger your last. Return to base. Topside out.",
        "move target=base",
    ),
    // A place said alone, then how to look at it.
    (
        "north wall, left, low band, close look, any damage",
        "inspect face=north band=bottom part=left detail=high; detect defects=any",
    ),
    (
        "whole net spiral to and a half meters off high detail then report",
        "inspect face=all pattern=helix standoff=2.5 detail=high; report",
    ),
    (
        "Hi team,\n\nSmall request: give the east face, middle band, centre section a close \
         look for holes, then bring the ROV home.\n\nCheers,\nBjørn",
        "inspect face=east band=middle part=center detail=high; detect defects=hole; \
         move target=base",
    ),
    (
        "mow the north wall mid band, metre off",
        "inspect face=north band=middle pattern=zigzag standoff=1",
    ),
    // What is at a point is no work of its own; a legend says which number is which.
    (
        "Task: Mooring line photo\nLocation: waypoint N-3 E4 D6\nAction: go to waypoint, \
         hold 20 s, take photo\nPriority: Low",
        "move target=point x=-3 y=4 z=6; hold duration=20; capture",
    ),
    (
        "Please take a photo at position 4, -4, 3 (north, east, depth).",
        "move target=point x=4 y=-4 z=3; capture",
    ),
    // What to look for, said after the question.
    (
        "Is the south face centre section OK at around 4 m depth? Had a report of a rip.",
        "inspect face=south band=bottom part=center; detect defects=hole; report",
    ),
    (
        "Post-dive:\n1. Return to base.\n2. Surface.",
        "move target=base; surface",
    ),
    // Counts, repeats and corrections of them.
    (
        "Take the photo two times.",
        "move target=cage-1; capture; capture",
    ),
    (
        "inspect the south face three times, no wait, twice",
        "inspect face=south; inspect face=south",
    ),
    (
        "Scope of work: Two consecutive helix passes of the full net at 2 m standoff.",
        "inspect face=all pattern=helix standoff=2; inspect face=all pattern=helix standoff=2",
    ),
    (
        "take a photo and another one",
        "move target=cage-1; capture; capture",
    ),
    (
        "Inspect the bottom band of the west face at 4.5 m depth using helix pattern; detect \
         breaches.",
        "inspect face=west band=bottom pattern=helix; detect defects=hole",
    ),
    // Radio: "negative" is no; a question answered no asks for nothing.
    (
        "ROV one, Topside. Negative on the west face, I say again, negative west. Inspect the \
         south face for fouling, over.",
        "inspect face=south; detect defects=biofouling",
    ),
    (
        "Pen check complete? Negative. Inspect south face left part, orbit, five metres, over.",
        "inspect face=south part=left pattern=orbit standoff=5",
    ),
    // Which region first.
    (
        "Inspect the whole net except the bottom band, top first.",
        "inspect band=top; inspect band=middle",
    ),
    (
        "check the north and west faces for any holes, west first",
        "inspect face=west; detect defects=hole; inspect face=north; detect defects=hole",
    ),
    (
        "Could you do the north and south faces for holes? South first.",
        "inspect face=south; detect defects=hole; inspect face=north; detect defects=hole",
    ),
    // Misspelt, asked in a question, written in a record.
    (
        "chek east face for weeed pls",
        "inspect face=east; detect defects=vegetation",
    ),
    (
        "Any chance you could check the west face bottom band from 20 feet? Looking for tears.",
        "inspect face=west band=bottom standoff=6.096; detect defects=hole",
    ),
    (
        "Task: Orbit inspection\nLocation: cage-1, middle band\nStandoff: 3 m\nDefects: any\n\
         Priority: Normal",
        "inspect band=middle pattern=orbit standoff=3; detect defects=any",
    ),
    (
        "Scope: full net inspection\nExclude: north face\nPattern: auto\nStandoff: 2 m",
        "inspect face=east pattern=auto standoff=2; inspect face=south pattern=auto standoff=2; \
         inspect face=west pattern=auto standoff=2",
    ),
    (
        "Inspect the bottom band with a photo every 1/2 m.",
        "inspect band=bottom every=0.5",
    ),
    // Getting there as a step; the same work again.
    (
        "Once you're at the pen, hold for 30 s. After that inspect the west face. Finally \
         surface.",
        "move target=cage-1; hold duration=30; inspect face=west; surface",
    ),
    (
        "Inspect the east face for holes, then go to the bottom band of the same face and take \
         a picture.",
        "inspect face=east; detect defects=hole; move face=east band=bottom; capture",
    ),
    (
        "Inspect the west face top band for kelp, then do the north face top band too.",
        "inspect face=west band=top; detect defects=vegetation; inspect face=north band=top; \
         detect defects=vegetation",
    ),
    (
        "Inspect the east face, take a picture, and then do the same on the west.",
        "inspect face=east; capture; inspect face=west; move face=west; capture",
    ),
    (
        "Please inspect the north face top band for fouling, then the north face bottom band \
         for fouling, both 1 m off with a photo every metre.",
        "inspect face=north band=top standoff=1 every=1; detect defects=biofouling; \
         inspect face=north band=bottom standoff=1 every=1; detect defects=biofouling",
    ),
    // Looking after each inspection; the settings of one repeated.
    (
        "Check the west face bottom band and then the middle band for holes, then come home.",
        "inspect face=west band=bottom; detect defects=hole; inspect face=west band=middle; \
         detect defects=hole; move target=base",
    ),
    (
        "Right so, do the west side, spiral, two metres off, and then do the same on the \
         south, and bring her home after.",
        "inspect face=west pattern=helix standoff=2; inspect face=south pattern=helix \
         standoff=2; move target=base",
    ),
    (
        "Item 6: inspect east face, standoff 2 m, zigzag, pictures every 1.5 m. Item 7: \
         inspect west face, same parameters.",
        "inspect face=east standoff=2 pattern=zigzag every=1.5; inspect face=west standoff=2 \
         pattern=zigzag every=1.5",
    ),
    (
        "Step 1: inspect the west face, top band, helix, 2 m standoff. Step 2: repeat for the \
         middle band.",
        "inspect face=west band=top pattern=helix standoff=2; inspect face=west band=middle \
         pattern=helix standoff=2",
    ),
    // Who speaks, what they were told, what they saw.
    (
        "Operations centre: abort current task. Return to base.",
        "move target=base",
    ),
    (
        "Grand job. Right, back to base and bring her up.",
        "move target=base; surface",
    ),
    (
        "You are instructed to move to the position north 10, east 10, depth 2 and capture two \
         images.",
        "move target=point x=10 y=10 z=2; capture; capture",
    ),
    (
        "There's a seal circling the pen! Go to the north face, top band, and take two \
         pictures of it.",
        "move face=north band=top; capture; capture",
    ),
    (
        "Storm damage suspected on the south face. Spiral it at 2 metres, high detail, look \
         for any damage, and report back.",
        "inspect face=south pattern=helix standoff=2 detail=high; detect defects=any; report",
    ),
    (
        "Haz un full inspection de la jaula con high detail, pero no la cara oeste. Standoff \
         un metro.",
        "inspect face=north detail=high standoff=1; inspect face=east detail=high standoff=1; \
         inspect face=south detail=high standoff=1",
    ),
    // Lists of regions that share a band or a part.
    (
        "Inspect the east and west faces in the bottom band with a helix pattern.",
        "inspect face=east band=bottom pattern=helix; inspect face=west band=bottom pattern=helix",
    ),
    (
        "Item 8: inspect south face, bottom band, left and right parts, standoff 1.5 m.",
        "inspect face=south band=bottom part=left standoff=1.5; inspect face=south band=bottom \
         part=right standoff=1.5",
    ),
    (
        "please inspect the south face, then the east face, then the north face, each one with \
         a standoff of 2.5 metres and normal detail, checking for any defects on each.",
        "inspect face=south standoff=2.5; detect defects=any; inspect face=east standoff=2.5; \
         detect defects=any; inspect face=north standoff=2.5; detect defects=any",
    ),
    // Terse settings with what to look for; readbacks; "after" as then.
    (
        "whole net, auto, 2m, any",
        "inspect face=all pattern=auto standoff=2; detect defects=any",
    ),
    (
        "Copy that, moving to base and surfacing.",
        "move target=base; surface",
    ),
    (
        "Hold the position 45 second, after go up to surface.",
        "hold duration=45; surface",
    ),
    (
        "I need the north face checked for holes, now, then get it straight back.",
        "inspect face=north; detect defects=hole; move target=base",
    ),
    (
        "Grand so, go over to the south face, bottom band, and snap three photos, then come on \
         back to us.",
        "move face=south band=bottom; capture; capture; capture; move target=base",
    ),
    (
        "chek the sooth face for wholes pls",
        "inspect face=south; detect defects=hole",
    ),
    // A pilot's notebook.
    (
        "N fc btm bnd helix 2m, holes",
        "inspect face=north band=bottom pattern=helix standoff=2; detect defects=hole",
    ),
    (
        "S top ctr zz 3m hi det",
        "inspect face=south band=top part=center pattern=zigzag standoff=3 detail=high",
    ),
    (
        "E fc top L, photo",
        "move face=east band=top part=left; capture",
    ),
    (
        "W all bnds, any dmg",
        "inspect face=west; detect defects=any",
    ),
    (
        "pen, orbit 3m, fouling + weed, rpt",
        "move target=cage-1; inspect face=all pattern=orbit standoff=3; \
         detect defects=biofouling,vegetation; report",
    ),
    ("RTB + surf", "move target=base; surface"),
    (
        "grid ref north 8 east minus 4, 2 deep. hold there two mins.",
        "move target=point x=8 y=-4 z=2; hold duration=120",
    ),
    (
        "Go too the north fave, bottom bamd, and hokd 30 seconds",
        "move face=north band=bottom; hold duration=30",
    ),
    // Spanish mixed into English.
    (
        "Oye, revisa la cara east por holes, en zigzag a dos metros, y después vuelve a la base.",
        "inspect face=east pattern=zigzag standoff=2; detect defects=hole; move target=base",
    ),
    (
        "Hacé un zigzag por el lado west, middle band, a metro y medio, y toma fotos cada medio \
         metro.",
        "inspect face=west band=middle pattern=zigzag standoff=1.5 every=0.5",
    ),
    (
        "Ve a la cara este, parte derecha, top band, y sácale tres fotos.",
        "move face=east band=top part=right; capture; capture; capture",
    ),
    (
        "Oye, toma una foto, después quédate 30 segundos y toma otra.",
        "move target=cage-1; capture; hold duration=30; capture",
    ),
    (
        "Circle the pen at 4 metres, then lawnmower the north face at 2.",
        "inspect face=all pattern=orbit standoff=4; inspect face=north pattern=zigzag standoff=2",
    ),
    (
        "Subject: weekly net check\nHi, could you run the usual check of the south and west faces \
         for rips? South first please. Then bring the vehicle back to the dock. Regards, Pete",
        "inspect face=south; detect defects=hole; inspect face=west; detect defects=hole; \
         report; move target=base",
    ),
    (
        "vet asks: is there weed on the south face? top band mainly.",
        "inspect face=south band=top; detect defects=vegetation; report",
    ),
    (
        "West face inspect, after east face the same, for algae.",
        "inspect face=west; detect defects=vegetation,biofouling; inspect face=east; \
         detect defects=vegetation,biofouling",
    ),
    (
        "Me again! The manager said to do the middle band only, on every side, using a zigzag \
         pattern because it covers better, at 2 metres standoff, and look for holes.",
        "inspect band=middle pattern=zigzag standoff=2; detect defects=hole",
    ),
    // Terse, corrected, repeated.
    ("Hold two minutes then up.", "hold duration=120; surface"),
    ("Inspect east. No. South.", "inspect face=south"),
    (
        "North bottom right. Zigzag. 0.8 off. High.",
        "inspect face=north band=bottom part=right pattern=zigzag standoff=0.8 detail=high",
    ),
    (
        "End of shift: surface and return to base, no further inspections.",
        "surface; move target=base",
    ),
    (
        "West side, middle band, center part. You look for everything: holes, growing, weed. \
         Then report to me and come home.",
        "inspect face=west band=middle part=center; detect defects=hole,biofouling,vegetation; \
         report; move target=base",
    ),
    (
        "Procedure close-out: 1. Hold position 5 minutes. 2. Surface. 3. Return to base.",
        "hold duration=300; surface; move target=base",
    ),
    (
        "Is the net on the east face, centre section, showing any tears? I noticed seals \
         around the pen this morning.",
        "inspect face=east part=center; detect defects=hole; report",
    ),
    (
        "Inspect the north face left part, then the center part, then the right part, all in \
         the bottom band.",
        "inspect face=north band=bottom part=left; inspect face=north band=bottom part=center; \
         inspect face=north band=bottom part=right",
    ),
    (
        "Check the east face for holes. Then repeat the check at high detail.",
        "inspect face=east; detect defects=hole; inspect face=east detail=high; \
         detect defects=hole",
    ),
    // Each pass its own settings.
    (
        "Do the north face twice, once at 3 m and once at 1 m.",
        "inspect face=north standoff=3; inspect face=north standoff=1",
    ),
    (
        "Do the west face twice, once zigzag and once spiral.",
        "inspect face=west pattern=zigzag; inspect face=west pattern=helix",
    ),
    (
        "Do the inspection of east face twice, one with spiral and one with lawnmower.",
        "inspect face=east pattern=helix; inspect face=east pattern=zigzag",
    ),
    (
        "Step 1: inspect the east face twice, first at 3 m standoff, then at 1 m standoff, both \
         at high detail. Step 2: detect any defects. Step 3: report.",
        "inspect face=east standoff=3 detail=high; detect defects=any; \
         inspect face=east standoff=1 detail=high; detect defects=any; report",
    ),
    // Points in lists, the radio alphabet, slashes; a correction of one.
    (
        "Go to point 10, 10, 2, hold for 1 minute, take a photo, then return to base.",
        "move target=point x=10 y=10 z=2; hold duration=60; capture; move target=base",
    ),
    (
        "ROV, Control. Proceed to position November five, Echo minus four, depth three. Over.",
        "move target=point x=5 y=-4 z=3",
    ),
    ("wpt n8 e-3 d2", "move target=point x=8 y=-3 z=2"),
    ("Go to -15/-15/4.", "move target=point x=-15 y=-15 z=4"),
    (
        "Go to point 5, 5, 2. Scratch that, go to base.",
        "move target=base",
    ),
    (
        "Shift handover note: next task is to check the north face for kelp and then surface.",
        "inspect face=north; detect defects=vegetation; surface",
    ),
    (
        "Topside to ROV one: hold position thirty seconds, then surface. Over.",
        "hold duration=30; surface",
    ),
    (
        "Go to the pen, take two pictures, and hold for 20 seconds between them.",
        "move target=cage-1; capture; hold duration=20; capture",
    ),
    // Each place its own settings.
    (
        "Do the west face with a spiral at 2 m and the south face with a lawnmower at 1.5 m.",
        "inspect face=west pattern=helix standoff=2; inspect face=south pattern=zigzag \
         standoff=1.5",
    ),
    (
        "Top band of the north face with a helix, bottom band of the north face with a zigzag.",
        "inspect face=north band=top pattern=helix; inspect face=north band=bottom \
         pattern=zigzag",
    ),
    (
        "Inspect the top band of the south face in a lawnmower pattern and the bottom band in a \
         spiral.",
        "inspect face=south band=top pattern=zigzag; inspect face=south band=bottom \
         pattern=helix",
    ),
    (
        "inspect the north and the east face with a spiral",
        "inspect face=north pattern=helix; inspect face=east pattern=helix",
    ),
    // Texting and Tagalog.
    ("go 2 pen", "move target=cage-1"),
    (
        "chk N face 4 dmg then rtb",
        "inspect face=north; detect defects=any; move target=base",
    ),
    (
        "Sir, inspect po the bottom part of the west side, then balik sa base.",
        "inspect face=west band=bottom; move target=base",
    ),
    (
        "For the insurance file I need the entire net documented in high detail, a photograph \
         every metre, followed by a report of findings.",
        "inspect face=all detail=high every=1; report",
    ),
    (
        "Pre-dive check complete. Step one: go to point north minus eight, east minus five, \
         depth two.",
        "move target=point x=-8 y=-5 z=2",
    ),
    (
        "Inspect every band of the south face except the middle one.",
        "inspect face=south band=top; inspect face=south band=bottom",
    ),
    // Coordinates stay one point past their commas; radio digits after "wait".
    (
        "navigate to north 14, depth 6 m, east 0 m.",
        "move target=point x=14 y=0 z=6",
    ),
    (
        "Roger. Wait four eight zero seconds, then move to cage 1. Out.",
        "hold duration=480; move target=cage-1",
    ),
    (
        "topside too rov approach the cage over",
        "move target=cage-1",
    ),
    (
        "Hold 10 s and take a picture; repeat that twice more.",
        "hold duration=10; move target=cage-1; capture; hold duration=10; capture; \
         hold duration=10; capture",
    ),
    (
        "Go to the south face, left side, and take a picture, then inspect that whole face for \
         any damage.",
        "move face=south part=left; capture; inspect face=south; detect defects=any",
    ),
    (
        "so um the the uh top part of the net like near the surface, can you like, you know, \
         check it for fouling all the way round and, um, then come back",
        "inspect band=top; detect defects=biofouling; move target=base",
    ),
    (
        "check the south face for see weed and kelp middle band",
        "inspect face=south band=middle; detect defects=vegetation",
    ),
    (
        "Hold station for 4 minutes please, I want to see whether the fish behaviour settles \
         around the vehicle.",
        "hold duration=240",
    ),
    (
        "Hold for nine and a half minutes while the divers clear the water.",
        "hold duration=570",
    ),
    (
        "Eyes on the net, north face, and look for weed and tears.",
        "inspect face=north; detect defects=vegetation,hole",
    ),
    (
        "The camera was fogged on the last dive. Take a test picture at the base.",
        "move target=base; capture",
    ),
    (
        "SOW: net survey - north face only, bottom band first, then middle band, then top band, \
         helix at 1.5 m each.",
        "inspect face=north band=bottom pattern=helix standoff=1.5; inspect face=north \
         band=middle pattern=helix standoff=1.5; inspect face=north band=top pattern=helix \
         standoff=1.5",
    ),
    (
        "Go to the east face, then to the west face, and take a photo at each.",
        "move face=east; capture; move face=west; capture",
    ),
    (
        "Inspect west face, centre part, four metres off. Then same for the east face.",
        "inspect face=west part=center standoff=4; inspect face=east part=center standoff=4",
    ),
    (
        "sorry im new, could you chek the west face for wead? at 3 metres. thankyou",
        "inspect face=west standoff=3; detect defects=vegetation; report",
    ),
    (
        "Could you take a picture at point north 3, east -3, depth 4? Then another at north -3, \
         east 3, depth 4.",
        "move target=point x=3 y=-3 z=4; capture; move target=point x=-3 y=3 z=4; capture",
    ),
    (
        "Daily checklist: 1) East face, zigzag, 2 m, check for fouling. 2) Same for the west \
         face. 3) Report. 4) Return to base.",
        "inspect face=east pattern=zigzag standoff=2; detect defects=biofouling; \
         inspect face=west pattern=zigzag standoff=2; detect defects=biofouling; report; \
         move target=base",
    ),
    (
        "go to 10 metres north of the base at the surface",
        "move target=point x=0 y=-7 z=0",
    ),
    (
        "the net crew will fix it. Check the south face for holes.",
        "inspect face=south; detect defects=hole",
    ),
    // "one" standing for a thing named before, and "one" as a count.
    (
        "ok next one check the bottom band for growth",
        "inspect face=all band=bottom; detect defects=biofouling",
    ),
    (
        "I need fotos of the west face, one every metre.",
        "inspect face=west every=1",
    ),
    (
        "Hold position for 5 minutes, then take one photograph.",
        "hold duration=300; move target=cage-1; capture",
    ),
    (
        "One photo at the dock, please.",
        "move target=base; capture",
    ),
    ("Send the ROV back to the launch point.", "move target=base"),
    (
        "Inspect the south face from ten metres back.",
        "inspect face=south standoff=10",
    ),
    // Names, speakers, reasons and purposes are said around the work.
    (
        "Morning Dev, do a quick orbit of the pen at 6 m, then hold 90 seconds at the base.",
        "inspect face=all pattern=orbit standoff=6; move target=base; hold duration=90",
    ),
    (
        "Inspect the west face, then bring it home. /Jogvan",
        "inspect face=west; move target=base",
    ),
    (
        "Hello, this is Dr. Olsen, fish health. I'm investigating lesions in the stock. Could \
         you inspect the whole net for holes?",
        "inspect face=all; detect defects=hole",
    ),
    (
        "I'm seeing gill issues that could be linked to fouling on the net. Please inspect \
         the east face for biofouling.",
        "inspect face=east; detect defects=biofouling",
    ),
    (
        "Check the whole net for fouling, because heavy growth reduces water exchange.",
        "inspect face=all; detect defects=biofouling",
    ),
    (
        "Hold at the pen for ten minutes while our divers work, then return to base.",
        "move target=cage-1; hold duration=600; move target=base",
    ),
    (
        "Hold 2 min 30 s for the diver to clear the area, then inspect the west face.",
        "hold duration=150; inspect face=west",
    ),
    (
        "For the insurance assessment, please capture one photograph at the north face upper \
         band.",
        "move target=region face=north band=top; capture",
    ),
    // Settings set off after the last of a run of inspections are for each of the run,
    // unless one gave its own.
    (
        "Inspect the north face and then the south face, lawnmower, 3 m.",
        "inspect face=north pattern=zigzag standoff=3; inspect face=south pattern=zigzag \
         standoff=3",
    ),
    (
        "Inspect the south face for holes, then the west face for holes, 2.5 m, high detail, \
         then report.",
        "inspect face=south standoff=2.5 detail=high; detect defects=hole; inspect face=west \
         standoff=2.5 detail=high; detect defects=hole; report",
    ),
    (
        "Inspect the north face at 1 m, then the south face, 3 m off.",
        "inspect face=north standoff=1; inspect face=south standoff=3",
    ),
    (
        "Inspect the north face. Then the south face, high detail.",
        "inspect face=north detail=normal; inspect face=south detail=high",
    ),
    (
        "To be thorough: inspect the south face, then the east face, each one with a standoff \
         of 2.5 metres and normal detail.",
        "inspect face=south standoff=2.5 detail=normal; inspect face=east standoff=2.5 \
         detail=normal",
    ),
    // A value said again, as a correction in a sentence of its own.
    (
        "Could you inspect the right side of the south face? I mean the right part when you \
         look at the face. 1 m away please.",
        "inspect face=south part=right standoff=1",
    ),
    (
        "can you inspect the whole net from 3m? i mean all of it not just one face",
        "inspect face=all standoff=3",
    ),
    (
        "go to x=-5, y=8, z=12, then to x=5, y=8, z=12, snap a photo at each.",
        "move target=point x=-5 y=8 z=12; capture; move target=point x=5 y=8 z=12; capture",
    ),
    (
        "go to the north face, then the south face, photo at both",
        "move target=region face=north; capture; move target=region face=south; capture",
    ),
    (
        "SOW: Survey point at N 0, E 4, depth 4.5 - hold 60 s and photograph.",
        "move target=point x=0 y=4 z=4.5; hold duration=60; capture",
    ),
    (
        "Handover notes: weed build-up seen on the west face yesterday. Today: inspect the \
         west face middle band for vegetation.",
        "inspect face=west band=middle; detect defects=vegetation",
    ),
    (
        "Hello, thanks for the last report. Could you go to north 10, east 0, depth 20, and \
         take a photo of the water column? Then come back.",
        "move target=point x=10 y=0 z=20; capture; move target=base",
    ),
    (
        "Hi, sorry, we found a small hole yesterday (the net crew will fix it). Could the ROV \
         check the south face for holes again? 1 m please.",
        "inspect face=south standoff=1; detect defects=hole",
    ),
    (
        "Hi, sorry, I'm trying to practise: move to x=10, y=10, z=5, hold 20 seconds, then go \
         back to the base.",
        "move target=point x=10 y=10 z=5; hold duration=20; move target=base",
    ),
    (
        "can you do the east face and then the same for the north face? spiral at 2.5m both \
         times please. sorry if unclear",
        "inspect face=east pattern=helix standoff=2.5; inspect face=north pattern=helix \
         standoff=2.5",
    ),
    (
        "Run the weekly net check over the whole net, high detail - one pass over the whole \
         thing, then a report.",
        "inspect face=all detail=high; report",
    ),
    (
        "Please inspect the north face for holes, I was told to use high detail and a zigzag \
         (I think that's the lawnmower one?) at 1.5 metres.",
        "inspect face=north detail=high pattern=zigzag standoff=1.5; detect defects=hole",
    ),
    (
        "Ticket 1056: Inspect the net at the 2 m depth level all the way round for abrasion \
         damage, 1 m standoff.",
        "inspect face=all band=middle standoff=1; detect defects=any",
    ),
    // Tablet shorthand: vowels and doubled letters dropped, codes, signs.
    (
        "W face top, helx, 1.5m stndoff",
        "inspect face=west band=top pattern=helix standoff=1.5",
    ),
    (
        "orbt pen 3m, rpt",
        "inspect face=all pattern=orbit standoff=3; report",
    ),
    (
        "N face rght part hi detail",
        "inspect face=north part=right detail=high",
    ),
    (
        "inpsect mid band all faces nrml detail",
        "inspect face=all band=middle detail=normal",
    ),
    (
        "S fce @ 4m dpth chk holes+fouling",
        "inspect face=south band=bottom; detect defects=hole,biofouling",
    ),
    (
        "WO-6001. Inspect east face, right section. Detail: normal.",
        "inspect face=east part=right detail=normal",
    ),
    (
        "Inspection request IR-22: Full-net defect survey (all defect types), automatic \
         pattern, high detail.",
        "inspect face=all pattern=auto detail=high; detect defects=any",
    ),
    (
        "Go to position N-8 E+3 D5, then take a photo, then surface.",
        "move target=point x=-8 y=3 z=5; capture; surface",
    ),
    // What is left out, and the rest.
    (
        "skip W, do rest for holes",
        "inspect face=north; detect defects=hole; inspect face=east; detect defects=hole; \
         inspect face=south; detect defects=hole",
    ),
    (
        "inspect the north face, then the rest",
        "inspect face=north; inspect face=east; inspect face=south; inspect face=west",
    ),
    (
        "Weather's closing in. Skip the rest, just come back to base.",
        "move target=base",
    ),
    (
        "N face lawnmower 2m off, then same again on the W",
        "inspect face=north pattern=zigzag standoff=2; inspect face=west pattern=zigzag \
         standoff=2",
    ),
    (
        "Inspect the south face top band. Now do the bottom band of that face.",
        "inspect face=south band=top; inspect face=south band=bottom",
    ),
    // Engineers' specs: the plan's own field names, "key = value".
    (
        "Inspect region face=east, band=middle; standoff_m=1.5; capture_every_m=0.25.",
        "inspect face=east band=middle standoff=1.5 every=0.25",
    ),
    (
        "Inspection spec: region = all faces, middle band; pattern = helix; standoff = 2.5 m; \
         capture interval = 0.75 m.",
        "inspect face=all band=middle pattern=helix standoff=2.5 every=0.75",
    ),
    ("hold duration_s=30", "hold duration=30"),
    (
        "Inspect north face at a depth of 13 ft, standoff 2 m.",
        "inspect face=north band=bottom standoff=2",
    ),
    // Repeats counted in all; time asked of the pilot; work told as done.
    (
        "Orbit the top band at 2 m. Do that three times.",
        "inspect band=top pattern=orbit; inspect band=top pattern=orbit; inspect band=top \
         pattern=orbit",
    ),
    (
        "When you get a sec, hold at the pen for a minute so I can check the camera.",
        "move target=cage-1; hold duration=60",
    ),
    (
        "I got through north and east already. Next up: south face for fouling, then west \
         face for fouling.",
        "inspect face=south; detect defects=biofouling; inspect face=west; detect \
         defects=biofouling",
    ),
    (
        "Mow the lawn on the east face, 1.5 m off, photos every half a metre.",
        "inspect face=east pattern=zigzag standoff=1.5 every=0.5",
    ),
    // Regions said by where they lie from the last one.
    (
        "Zigzag the west face at 1.5 m. Once you've finished it, do the same on the face \
         opposite it.",
        "inspect face=west pattern=zigzag standoff=1.5; inspect face=east pattern=zigzag \
         standoff=1.5",
    ),
    (
        "Do the east face middle band at 1 m off. Then the band above it, same standoff.",
        "inspect face=east band=middle standoff=1; inspect face=east band=top standoff=1",
    ),
    (
        "Orbit the top band at 3 m. Then do the band below it the same way.",
        "inspect band=top pattern=orbit standoff=3; inspect band=middle pattern=orbit \
         standoff=3",
    ),
    // Statements of how things look, and the place they name for the order after.
    (
        "Ooh, the water looks lovely today. Can you check the north face, left part, for any \
         damage? Take your time.",
        "inspect face=north part=left; detect defects=any",
    ),
    (
        "The site manager wants the north face looked at for tears. Could you run the ROV \
         along it at 1.5 m standoff?",
        "inspect face=north standoff=1.5; detect defects=hole",
    ),
    (
        "Lars mentioned some barnacle growth on the lower part of the south face. Could \
         someone get the ROV to have a proper look for fouling down there (bottom band)?",
        "inspect face=south band=bottom; detect defects=biofouling",
    ),
    (
        "Okay, deep breath. Go to the pen, inspect the north face in high detail, then come \
         home. Did I do that right? Ha.",
        "move target=cage-1; inspect face=north detail=high; move target=base",
    ),
    // Inline lists, limits remarked, the same pass, during the work, at base.
    (
        "Steps: 1. inspect south face for weed 2. inspect west face for weed 3. report",
        "inspect face=south; detect defects=vegetation; inspect face=west; detect \
         defects=vegetation; report",
    ),
    (
        "Tasks: (a) inspect east face middle band for growth, (b) report, (c) surface",
        "inspect face=east band=middle; detect defects=biofouling; report; surface",
    ),
    (
        "Scope of work: (a) full-net biofouling survey, helix, 2 m; (b) vegetation check on \
         the same pass; (c) report.",
        "inspect face=all pattern=helix standoff=2; detect defects=biofouling,vegetation; \
         report",
    ),
    (
        "Perform high-detail inspection of east face, right part, at 0.5 m standoff \
         (minimum), then detect holes.",
        "inspect face=east part=right detail=high standoff=0.5; detect defects=hole",
    ),
    (
        "take a picture every two meters while you inspect the south face",
        "inspect face=south every=2",
    ),
    (
        "Inspect the south face centre, zigzag, 1.5 m off, photos every 0.5 m. Do it again \
         but at 0.75 m standoff.",
        "inspect face=south part=center pattern=zigzag standoff=1.5 every=0.5; inspect \
         face=south part=center pattern=zigzag standoff=0.75 every=0.5",
    ),
    (
        "Handover note: north face bottom band still needs a high-detail pass at 1.2 m. Then \
         come up.",
        "inspect face=north band=bottom detail=high standoff=1.2; surface",
    ),
    ("Go home now. Surface at base.", "move target=base; surface"),
    (
        "back tae base an surface, done for the day",
        "move target=base; surface",
    ),
    // Orders in fragments, a sentence a part; checklist boxes; feet and inches.
    (
        "west. bottom. weed. 2 m off.",
        "inspect face=west band=bottom standoff=2; detect defects=vegetation",
    ),
    (
        "south. top. left. inspect. high detail. now.",
        "inspect face=south band=top part=left detail=high",
    ),
    (
        "north face. south face.",
        "inspect face=north; inspect face=south",
    ),
    (
        "Correction, correction: not north, east face. East face, top band, left part.",
        "inspect face=east band=top part=left",
    ),
    (
        "\u{2610} Go to east face bottom band \u{2610} Photo \u{2610} Go to west face bottom \
         band \u{2610} Photo \u{2610} Surface",
        "move target=region face=east band=bottom; capture; move target=region face=west \
         band=bottom; capture; surface",
    ),
    (
        "Full net, zigzag, 6 ft 6 in standoff, photos every 2 ft, look for fouling.",
        "inspect face=all pattern=zigzag standoff=1.9812 every=0.6096; detect \
         defects=biofouling",
    ),
    // What is left out, said after the work.
    (
        "inspect the north face. skip the centre.",
        "inspect face=north part=left; inspect face=north part=right",
    ),
    (
        "Take the bottom band on the north face, left part then right part, spiral, metre \
         off. Skip the centre.",
        "inspect face=north band=bottom part=left pattern=helix standoff=1; inspect \
         face=north band=bottom part=right pattern=helix standoff=1",
    ),
    // Corrections twice over; what is wanted said before the order; contracts' numbers.
    (
        "Inspect the east face for holes - sorry, the west face - no, actually the north face.",
        "inspect face=north; detect defects=hole",
    ),
    (
        "Inspect the west face - I mean the south face - no, west was right. Spiral, 2 m.",
        "inspect face=west pattern=helix standoff=2",
    ),
    (
        "Inspect the north face middle band, detail high, no, normal, hmm, no - high.",
        "inspect face=north band=middle detail=high",
    ),
    (
        "Vet request: I need evidence of biofouling levels on the north face - please inspect \
         it with photos every metre and detect fouling, then report.",
        "inspect face=north every=1; detect defects=biofouling; report",
    ),
    (
        "I'd like to rule out net damage before we call the vet. Could you inspect the south \
         face for holes?",
        "inspect face=south; detect defects=hole",
    ),
    (
        "STATEMENT OF WORK\n1. The Contractor shall position the ROV at the east face, top \
         band.\n2. The Contractor shall maintain position for three (3) minutes.\n3. The \
         Contractor shall surface the ROV.",
        "move target=region face=east band=top; hold duration=180; surface",
    ),
    (
        "1. General. This statement covers net integrity verification.\n2. Works. 2.1 Inspect \
         the entire net using the helix pattern at a standoff of two (2) metres. 2.2 Capture \
         images at intervals of one (1) metre during the inspection. 2.3 Detect tears.",
        "inspect face=all pattern=helix standoff=2 every=1; detect defects=hole",
    ),
    (
        "Take a photo at north 6 east 0 depth 2, another at north 0 east 6 depth 2, and a \
         third at north -6 east 0 depth 2.",
        "move target=point x=6 y=0 z=2; capture; move target=point x=0 y=6 z=2; capture; \
         move target=point x=-6 y=0 z=2; capture",
    ),
    (
        "ok so go to pen n take a pic then come bak home",
        "move target=cage-1; capture; move target=base",
    ),
    (
        "After the storm on Tuesday the west mooring took a lot of strain. I'd appreciate a \
         high-detail inspection of the west face, bottom band, looking for any tears.",
        "inspect face=west band=bottom detail=high; detect defects=hole",
    ),
    // What an exception leaves out, and where.
    (
        "Everything but the bottom band on the south face still needs doing, high detail.",
        "inspect face=south band=top detail=high; inspect face=south band=middle detail=high",
    ),
    (
        "Check every band of the east face but the top for holes.",
        "inspect face=east band=middle; detect defects=hole; inspect face=east band=bottom; \
         detect defects=hole",
    ),
    (
        "Check all bands except the middle on the north face for growth, high detail.",
        "inspect face=north band=top detail=high; detect defects=biofouling; inspect \
         face=north band=bottom detail=high; detect defects=biofouling",
    ),
    (
        "insp all exc S",
        "inspect face=north; inspect face=east; inspect face=west",
    ),
    // Repeats of the right thing, in the right place.
    (
        "Zigzag the east face at 2 m, photos every metre. Then repeat that on the west face.",
        "inspect face=east pattern=zigzag standoff=2 every=1; inspect face=west \
         pattern=zigzag standoff=2 every=1",
    ),
    (
        "Take a picture at the base, then do it again at the pen.",
        "move target=base; capture; move target=cage-1; capture",
    ),
    // Handovers, suggestions, Scots.
    (
        "Taking a break, you've got it: go to north 0, east -5, depth 2 and hold 90 seconds.",
        "move target=point x=0 y=-5 z=2; hold duration=90",
    ),
    (
        "You've got it: we're done with inspections, just surface.",
        "surface",
    ),
    (
        "I'm not totally sure, but shouldn't we surface now?",
        "surface",
    ),
    (
        "Orbit the hale cage at fower metres, an' snap a picture every twa metres.",
        "inspect face=all pattern=orbit standoff=4 every=2",
    ),
    (
        "I'd like a picture taken from north 5, east 0, depth 3, looking at the net.",
        "move target=point x=5 y=0 z=3; capture",
    ),
    // Radio repeats, noise, shorthand, second languages.
    (
        "ROV, Control. Inspect south face middle band, lawnmower, standoff two, I say again \
         two metres, over.",
        "inspect face=south band=middle pattern=zigzag standoff=2",
    ),
    (
        "ROV ... khhh ... west face ... khhh ... I say again, west face, check for weed and \
         kelp, orbit pattern. Over.",
        "inspect face=west pattern=orbit; detect defects=vegetation",
    ),
    (
        "helix all, SO 1.5, det any, rpt, RTB",
        "inspect face=all pattern=helix standoff=1.5; detect defects=any; report; move target=base",
    ),
    (
        "insp N top, hi det",
        "inspect face=north band=top detail=high",
    ),
    (
        "chk veg W bot",
        "inspect face=west band=bottom; detect defects=vegetation",
    ),
    (
        "insp W top C @2m, spiral",
        "inspect face=west band=top part=center pattern=helix standoff=2",
    ),
    (
        "hold. 30 seconds. then surface.",
        "hold duration=30; surface",
    ),
    (
        "[ ] inspect north face bottom band\n[ ] standoff 1.2 m\n[ ] detect fouling\n[ ] report",
        "inspect face=north band=bottom standoff=1.2; detect defects=biofouling; report",
    ),
    (
        "Ve al punto norte -4, este 3, profundidad 2, y saca foto, despues vuelve a la base.",
        "move target=point x=-4 y=3 z=2; capture; move target=base",
    ),
    (
        "Hay mucho fouling en la malla? Check the west face, bottom band, for fouling.",
        "inspect face=west band=bottom; detect defects=biofouling",
    ),
    (
        "Dinnae bother wi' the bottom, jist dae the tap an' middle bands o' the south face.",
        "inspect face=south band=top; inspect face=south band=middle",
    ),
    (
        "Tak her tae the north face, tap band, left side, an' hud there thirty seconds.",
        "move target=region face=north band=top part=left; hold duration=30",
    ),
    (
        "I need to establish whether there is a breach on the south face, bottom band. \
         Document it and report.",
        "inspect face=south band=bottom; detect defects=hole; report",
    ),
    // Reports and pictures asked for before or as the work.
    (
        "Just send me a photo of the west face.",
        "move target=region face=west; capture; report",
    ),
    (
        "Send me a report on the east face; inspect it first.",
        "inspect face=east; report",
    ),
    (
        "Report on the whole pen: inspect for any defects and send me the findings.",
        "inspect face=all; detect defects=any; report",
    ),
    (
        "What does the east centre look like? Take a photo there and send a report.",
        "move target=region face=east part=center; capture; report",
    ),
    (
        "Photo at the top of the north face, hold 25 s, photo at the top of the east face.",
        "move target=region face=north band=top; capture; hold duration=25; move \
         target=region face=east band=top; capture",
    ),
    (
        "Step 1: inspect west face, bottom band, 2 m\nStep 2: photo\nStep 3: return to base",
        "inspect face=west band=bottom standoff=2; capture; move target=base",
    ),
    (
        "Inspect the west bottom for holes. Then do it twice more.",
        "inspect face=west band=bottom; detect defects=hole; inspect face=west band=bottom; \
         detect defects=hole; inspect face=west band=bottom; detect defects=hole",
    ),
    (
        "Sure look, bring her home to the dock there, over and out.",
        "move target=base",
    ),
    // Limits said beside the work.
    (
        "Orbit the pen looking for damage, no closer than 2.5 m, and surface straight after.",
        "inspect face=all pattern=orbit standoff=2.5; detect defects=any; surface",
    ),
    (
        "Check the north face middle band, no closer than 1 m to the net, then return to base.",
        "inspect face=north band=middle standoff=2; move target=base",
    ),
    (
        "Inspect the bottom band of the east face for tears, 2.5 m clearance minimum, and \
         don't go below 6 m.",
        "inspect face=east band=bottom standoff=2.5; detect defects=hole",
    ),
    (
        "Spiral the whole net. Stay above 20 m.",
        "inspect face=all pattern=helix",
    ),
    // Repeats at their own settings; chat; Norwegian.
    (
        "Inspect the bottom band once at 3 m and once more at 1.5 m.",
        "inspect band=bottom standoff=3; inspect band=bottom standoff=1.5",
    ),
    ("Got much battery left? Just surface.", "surface"),
    (
        "Go to the s\u{f8}r face, topp, and take a picture.",
        "move target=region face=south band=top; capture",
    ),
    ("HOLD 2 MINTUES", "hold duration=120"),
    (
        "go round the pen, orbit it 3 m off, lookin for fouling",
        "inspect face=all pattern=orbit standoff=3; detect defects=biofouling",
    ),
    // Pasted tables: the header says what each value is.
    (
        "Face,Band,Standoff\nnorth,bottom,1.5\neast,top,2",
        "inspect face=north band=bottom standoff=1.5; inspect face=east band=top standoff=2",
    ),
    (
        "| Task | Face | Defect |\n|---|---|---|\n| 1 | west | hole |\n| 2 | south | biofouling |",
        "inspect face=west; detect defects=hole; inspect face=south; detect \
         defects=biofouling",
    ),
    (
        "seq;action;target\n1;move;base\n2;surface;-",
        "move target=base; surface",
    ),
    (
        "face | part | standoff (ft)\neast | right | 3\neast | left | 3",
        "inspect face=east part=right standoff=0.9144; inspect face=east part=left \
         standoff=0.9144",
    ),
    (
        "Point,North,East,Depth\nP1,0,6,2\nP2,-6,0,2\n(visit and photograph each)",
        "move target=point x=0 y=6 z=2; capture; move target=point x=-6 y=0 z=2; capture",
    ),
    (
        "action,face,band,standoff_m\ninspect,south,top,1.5\ninspect,south,middle,1.5",
        "inspect face=south band=top standoff=1.5; inspect face=south band=middle \
         standoff=1.5",
    ),
    // Feet marks, metres and centimetres, readbacks, a spot.
    (
        "Zigzag the south face, 6' off the net.",
        "inspect face=south pattern=zigzag standoff=1.8288",
    ),
    (
        "Move to north 8 m, east minus 3 m, depth 12'.",
        "move target=point x=8 y=-3 z=3.6576",
    ),
    (
        "Check the east face for fouling at 1m20 off the net.",
        "inspect face=east standoff=1.2; detect defects=biofouling",
    ),
    (
        "Roger, so that's move to the pen and hold for 3 minutes. Executing.",
        "move target=cage-1; hold duration=180",
    ),
    (
        "Take the vehicle to a spot 8 m east of the pen centre, depth 4 m, and snap a photo.",
        "move target=point x=0 y=8 z=4; capture",
    ),
    (
        "Slide over to the west face, centre part of the middle band, and sit tight for a \
         minute, eh.",
        "move target=region face=west band=middle part=center; hold duration=60",
    ),
    // Crews' Tagalog, Indonesian and Turkish; a title line above a numbered list.
    (
        "Kuya, inspect the north side bottom band with spiral pattern, tapos report mo sa \
         akin ang findings.",
        "inspect face=north band=bottom pattern=helix; report",
    ),
    (
        "Tolong ya, cek the west face for biofouling, high detail, terus pulang ke base.",
        "inspect face=west detail=high; detect defects=biofouling; move target=base",
    ),
    (
        "Bak, go to east face, the left part, bottom band, and make one photo. Sonra eve don - \
         come home.",
        "move target=region face=east band=bottom part=left; capture; move target=base",
    ),
    (
        "Post-storm damage survey\n1. Inspect the whole net, orbit pattern, 3 m off the net\n2. \
         Detect any damage\n3. Report",
        "inspect face=all pattern=orbit standoff=3; detect defects=any; report",
    ),
    (
        "The sensor payload needs a 90-second soak at north -5, east -5, depth 1 before we \
         begin. After the soak, inspect the east face.",
        "move target=point x=-5 y=-5 z=1; hold duration=90; inspect face=east",
    ),
    (
        "Kelp check - south side\n1. Inspect south face top band, high detail\n2. Detect \
         weed\n3. Return to dock",
        "inspect face=south band=top detail=high; detect defects=vegetation; move target=base",
    ),
    (
        "Morning net check - cage-1\n1. Go to the pen\n2. Inspect north face top band, \
         zigzag, 1.5 m standoff\n3. Look for holes\n4. Report",
        "move target=cage-1; inspect face=north band=top pattern=zigzag standoff=1.5; detect \
         defects=hole; report",
    ),
    (
        "Hi, it's the night watch. Nothing much happened. The lights on the barge flickered. \
         Please inspect the north face and check for any damage. Then surface.",
        "inspect face=north; detect defects=any; surface",
    ),
    (
        "Go to north three, east minus four, depth two, and take a photo of the mooring line \
         there, it's been rubbing. Then home.",
        "move target=point x=3 y=-4 z=2; capture; move target=base",
    ),
    // The plan format itself, pasted.
    (
        r#"{"action":"inspect","region":{"face":"west"},"detail":"high","standoff_m":1.2} then {"action":"detect","defects":["hole"]}"#,
        "inspect face=west detail=high standoff=1.2; detect defects=hole",
    ),
    // Voice notes: the order among the speaker's own plans and worries.
    (
        "So I had this dream the net had a giant hole in it, which, okay, is probably stress. \
         But just to put my mind at ease could you have it check the whole net for holes at \
         high detail? And report. And then I'll sleep. Probably.",
        "inspect face=all detail=high; detect defects=hole; report",
    ),
    (
        "Um, do I say 'base' or 'home'? Does it matter? Send it home.",
        "move target=base",
    ),
    (
        "op=capture at=point(x=4,y=-2,z=3); op=return_home",
        "move target=point x=4 y=-2 z=3; capture; move target=base",
    ),
    // Work told as done, pictures where things were seen, one more at another place.
    (
        "Shift handover list:\n1. North face done\n2. Still to do: south face, spiral, 2 m\n3. \
         Then back to base",
        "inspect face=south pattern=helix standoff=2; move target=base",
    ),
    (
        "0430 - lights seen near the west face. Take a photo there and hold 1 minute.",
        "move target=region face=west; capture; hold duration=60",
    ),
    (
        "Snap a photo at the pen then one at base.",
        "move target=cage-1; capture; move target=base; capture",
    ),
    (
        "Inspect the north face for holes. Repeat for the south face.",
        "inspect face=north; detect defects=hole; inspect face=south; detect defects=hole",
    ),
    (
        "Inspect the east face. Then inspect it again at higher detail.",
        "inspect face=east detail=normal; inspect face=east detail=high",
    ),
    (
        "maybe kelp on east net. look top part and tell me",
        "inspect face=east band=top; detect defects=vegetation; report",
    ),
    (
        "Hold at the pen ten minutes while the boat passes.",
        "move target=cage-1; hold duration=600",
    ),
    // The job's name read as a first inspection, before the whole net said in full.
    (
        "Storm damage survey: inspect the whole net in high detail, look for any damage, \
         report back.",
        "inspect face=all detail=high; detect defects=any; report",
    ),
    (
        "Storm's passed, check she's all right. Full orbit at three metres and report.",
        "inspect face=all pattern=orbit standoff=3; report",
    ),
    // An order in the passive.
    (
        "Inspect the whole net for any defects. Thereafter a report is required, and the \
         vehicle should be recovered to the base.",
        "inspect face=all; detect defects=any; report; move target=base",
    ),
    // A slash inside a field's value is no field break.
    (
        "Work order WO-114:\nregion: east / middle / left\npattern: zigzag\nstandoff: 1 m\n\
         detail: high",
        "inspect face=east band=middle part=left pattern=zigzag standoff=1 detail=high",
    ),
    (
        "ORDER 17\n- go to: point N 5 / E 5 / D 2\n- hold: 3 min\n- capture: yes\n- then: \
         surface",
        "move target=point x=5 y=5 z=2; hold duration=180; capture; surface",
    ),
    // A telling after a comma or dash is a clause of its own: the reason, not more work.
    (
        "Inspect the top band for holes — birds have been pecking at it.",
        "inspect face=all band=top; detect defects=hole",
    ),
    (
        "Have a look for holes anywhere in the bottom band — the sea lion was at it again \
         last night.",
        "inspect face=all band=bottom; detect defects=hole",
    ),
    // Slips of speech and thumbs before an order's verb; farm words for the net.
    (
        "take a picture than come home",
        "move target=cage-1; capture; move target=base",
    ),
    (
        "i want to sea the left side of the south face middle band",
        "inspect face=south band=middle part=left; detect defects=any",
    ),
    (
        "go to east face top band n wait 1 min",
        "move target=region face=east band=top; hold duration=60",
    ),
    (
        "check for rips on the whole bag",
        "inspect face=all; detect defects=hole",
    ),
    // A place said alone after a question or a telling of a defect says where it is.
    (
        "any kelp on the bag? bottom section",
        "inspect face=all band=bottom; detect defects=vegetation; report",
    ),
    (
        "I think there's a rip somewhere on the east side? maybe the bottom? can you look",
        "inspect face=east band=bottom; detect defects=hole",
    ),
    // A face said alone after an order that named a band or part but no face.
    (
        "Could you... inspect the middle part? Of the north face I mean, the center bit.",
        "inspect face=north part=center",
    ),
    // Settings said for all the run ("both ...") after the last one's own.
    (
        "East face zigzag at 2 m, then west face zigzag at 2 m, both high detail, then report.",
        "inspect face=east pattern=zigzag standoff=2 detail=high; \
         inspect face=west pattern=zigzag standoff=2 detail=high; report",
    ),
    // A bare number corrected by one with a unit.
    ("hold for 30, no, 40 seconds", "hold duration=40"),
    // The base said alone after a step is the step of going there; so is "up" to the surface.
    (
        "Weekly check, same as always: whole net, helix, 2 metres, high detail, holes and \
         fouling, report, home.",
        "inspect face=all pattern=helix standoff=2 detail=high; detect defects=hole,biofouling; \
         report; move target=base",
    ),
    ("Done. Up and home.", "surface; move target=base"),
    // How to fly it, then where: one inspection.
    (
        "Orbit the pen at 4 m standoff and inspect the top band.",
        "inspect face=all band=top pattern=orbit standoff=4",
    ),
    // What the weather is doing, then the place: the place opens the work.
    (
        "Storm hits in 10 - east face then west face, both for holes, 2 m, home after.",
        "inspect face=east standoff=2; detect defects=hole; inspect face=west standoff=2; \
         detect defects=hole; move target=base",
    ), // Scots as spoken; why the job is asked for; asking if it can; a job cancelled.
    (
        "Hud it at the pen fur a minute, then check the west face fur holes.",
        "move target=cage-1; hold duration=60; inspect face=west; detect defects=hole",
    ),
    (
        "Right, efter the lawnmower on the north face, dae the same on the east face, baith \
         at 2 m.",
        "inspect face=north pattern=zigzag standoff=2; inspect face=east pattern=zigzag standoff=2",
    ),
    (
        "Can ye check the bottom of the net for any damage, the wellboat bumped it this morning.",
        "inspect face=all band=bottom; detect defects=any",
    ),
    (
        "Inspect the south face for tears, the net was rubbing on the mooring line.",
        "inspect face=south; detect defects=hole",
    ),
    (
        "Alarm on north side. Go look at the north face for breach and report.",
        "inspect face=north; detect defects=hole; report",
    ),
    (
        "r u able to go to north 4 east -5 depth 1",
        "move target=point x=4 y=-5 z=1",
    ),
    (
        "Cancel the south face, do the east face instead, check for damage.",
        "inspect face=east; detect defects=any",
    ),
    (
        "Per work order 7781, please carry out a lawnmower survey of the north face at 1 m \
         standoff with photos every 0.5 m. Check for biofouling and vegetation. Report to follow.",
        "inspect face=north pattern=zigzag standoff=1 every=0.5; \
         detect defects=biofouling,vegetation; report",
    ), // The pen flown again with other settings is a pass of its own.
    (
        "Do an orbit of the pen at 3 m, then a close spiral at 1 m in high detail, report.",
        "inspect face=all pattern=orbit standoff=3; \
         inspect face=all pattern=helix standoff=1 detail=high; report",
    ),
    // A place said again in other words is the order's.
    (
        "Hola, please inspect the west face, parte izquierda... the left part, look for \
         roturas, I mean tears. Gracias",
        "inspect face=west part=left; detect defects=hole",
    ), // Work told as done is no step; a depth said first is the work's after it.
    (
        "Morning crew: east and west already inspected last night. Please just do the north \
         face, high detail, and report.",
        "inspect face=north detail=high; report",
    ),
    (
        "At 2 m depth, inspect the south face for growth.",
        "inspect face=south band=middle; detect defects=biofouling",
    ), // A telling in the past is context; a ticket's fields on one line.
    (
        "The feed barge skipper mentioned the net looked like it was bulging on the south side \
         near the surface. Take a look at the south face top band in high detail.",
        "inspect face=south band=top detail=high",
    ),
    (
        "Ticket #901 - Subject: Kelp build-up - Location: cage-1 west face, top band - \
         Requested action: inspect (high detail), detect vegetation, report.",
        "inspect face=west band=top detail=high cage=cage-1; detect defects=vegetation; report",
    ),
    // Corrections at the end: of the standoff, of the spacing, of a band two steps back, of
    // what to look for; a bare number corrected.
    (
        "Inspect the south face middle band at 2 m standoff, high detail, pictures every 2 m - \
         actually drop the standoff to 1.5.",
        "inspect face=south band=middle standoff=1.5 detail=high every=2",
    ),
    (
        "Orbit the net at 4 m, pics every 3 m. Actually make it every 2 m.",
        "inspect face=all pattern=orbit standoff=4 every=2",
    ),
    (
        "Go to the west face top band and hold 30 seconds, then take a photo. Actually make it \
         the bottom band.",
        "move target=region face=west band=bottom; hold duration=30; capture",
    ),
    (
        "Inspect the south face for holes at 2 m, high detail. Actually, check it for fouling \
         instead.",
        "inspect face=south standoff=2 detail=high; detect defects=biofouling",
    ),
    (
        "Hold at the pen for 10 minutes... no, 5 minutes, the boat's early.",
        "move target=cage-1; hold duration=300",
    ), // A list's title ending in its colon; what the speaker will do after the work.
    (
        "Net survey - band by band:\n1. Inspect top band, all faces, 2 m\n2. Inspect middle \
         band, all faces, 2 m\n3. Inspect bottom band, all faces, 2 m\n4. Surface",
        "inspect face=all band=top standoff=2; inspect face=all band=middle standoff=2; \
         inspect face=all band=bottom standoff=2; surface",
    ),
    (
        "hold 5 min then surface, I'll pick it up at the boat",
        "hold duration=300; surface",
    ), // Every kind but one; what the speaker knows; the fish told of, where they are.
    (
        "Check the east face for everything except holes, the divers already checked those.",
        "inspect face=east; detect defects=biofouling,vegetation",
    ),
    (
        "Check the net for every kind of defect except biofouling, we already know it's dirty.",
        "inspect face=all; detect defects=hole,vegetation",
    ),
    (
        "Some of the fish near the west side look stressed. Could you look at the west side, \
         about 1 metre down, for weed caught in the mesh?",
        "inspect face=west band=top; detect defects=vegetation",
    ), // A telling of the past, a lead-in before a colon, "we'd", a kind said with "issue".
    (
        "The east face had a fouling issue last quarter. We'd like to monitor it: please \
         inspect the east face middle and bottom bands, 2 metres off, looking for biofouling, \
         then take the ROV back to base.",
        "inspect face=east band=middle standoff=2; detect defects=biofouling; \
         inspect face=east band=bottom standoff=2; detect defects=biofouling; move target=base",
    ), // How to fly, said with what to look for, is the inspection's; a past telling whose
    // subject names the work.
    (
        "inspect north face and look for holes at 1 m standoff",
        "inspect face=north standoff=1; detect defects=hole",
    ),
    (
        "ROV, Topside, inspect north face in high detail and look for holes, standoff one \
         metre, over.",
        "inspect face=north standoff=1 detail=high; detect defects=hole",
    ),
    (
        "Last month's inspection showed kelp starting at the top of the north face. Please \
         check the north face top band for vegetation again and take a photo so we can compare.",
        "inspect face=north band=top; detect defects=vegetation; capture",
    ), // A title naming the job by a noun for the work.
    (
        "Points for the survey: north 8 east 0 depth 2, then north 0 east 8 depth 2, then \
         north -8 east 0 depth 2. Photo at each.",
        "move target=point x=8 y=0 z=2; capture; move target=point x=0 y=8 z=2; capture; \
         move target=point x=-8 y=0 z=2; capture",
    ),
    (
        "End-of-month survey: inspect north face, east face, south face and west face, each \
         with photos every metre, then report and return to base.",
        "inspect face=north every=1; inspect face=east every=1; inspect face=south every=1; \
         inspect face=west every=1; report; move target=base",
    ), // One inspection read from a wish or a question, then asked for by an order, is flown
    // once; said again in sequence, twice.
    (
        "Insurer needs a full photo record of the net. Inspect all faces with pictures every \
         1 m, then report.",
        "inspect face=all every=1; report",
    ),
    (
        "Is the net damaged anywhere? I need to know before I sign the health certificate. \
         Check all of it and report.",
        "inspect face=all; detect defects=any; report",
    ),
    (
        "Inspect the east face. Then inspect it again at higher detail.",
        "inspect face=east; inspect face=east detail=high",
    ),
    (
        "inspect the east face twice",
        "inspect face=east; inspect face=east",
    ), // The passes counted, then each said: the count is the number flown.
    (
        "Inspect the south face twice for holes: once at 3 m, then at 1 m in high detail.",
        "inspect face=south standoff=3; detect defects=hole; \
         inspect face=south standoff=1 detail=high; detect defects=hole",
    ),
    (
        "Inspect the west face twice: once from 3 m for an overview, then again from 1 m.",
        "inspect face=west standoff=3; inspect face=west standoff=1",
    ), // "go back and check": back to the place, not the base; the finding told of says where.
    (
        "The hole the divers saw on the west side last Tuesday, go back and check if it's \
         still there.",
        "inspect face=west; detect defects=hole",
    ),
    ("go back and check the east face", "inspect face=east"), // What a word means, asked on the way to the order.
    (
        "what does detect do? ok just detect defects on the west face",
        "inspect face=west; detect defects=any",
    ),
];

/// Must-refuse commands whose words must not be read as something the vehicle can do.
const STRUCTURES_REFUSED: &[(&str, &str)] = &[
    (
        "Inspect the northeast face.",
        "!faces are north, east, south and west",
    ),
    (
        "Um, can we go a bit to the right? Like 2 metres?",
        "!relative",
    ),
    (
        "Back up a few metres from where you are now.",
        "!found none of that",
    ),
    (r#"[{"action":"hold","duration_s":9000}]"#, "!longest hold"),
    (
        "Go check the neighbours' pen next to ours for holes.",
        "!model has only the nets",
    ),
    (
        "Can the ROV clean the growth on the net on south side?",
        "!camera and no other",
    ),
    ("Count the fish in cage-1 please.", "!camera and no other"),
    ("Go to the middle of the pen, 2 m down.", "!inside the net"),
    (
        "okay so um go back to, like, where you were before",
        "!relative",
    ),
    (
        "Grab that rope with the gripper and bring it up.",
        "!camera and no other",
    ),
    (
        "Go through the net to the inside and photograph the fish.",
        "!inside the net",
    ),
    (
        "Can you count how many fish are in the pen?",
        "!camera and no other",
    ),
    (
        "Could we maybe go a little bit closer to the net?",
        "!relative",
    ),
    ("will you clean the net?", "!camera and no other"),
    ("Contractor: clean the east face", "!camera and no other"),
    (
        "Oye, ¿puedes lavar la malla del lado norte? Está muy sucia.",
        "!camera and no other",
    ),
    (
        "Drop some feed near the surface, the fish look hungry.",
        "!camera and no other",
    ),
    ("Inspect the face you're currently facing.", "!relative"),
    (
        "Work order WO-4405. (1) check the weather forecast for tomorrow.",
        "!net-pen work",
    ),
    // A question of what someone else is doing.
    (
        "what time is the feed boat coming in tomorrow?",
        "!net-pen work",
    ),
    (
        "Someone dropped a knife off the walkway by the north face. Pick it up and bring it \
         back.",
        "!camera and no other",
    ),
    // The pen told of is the one the order works on.
    (
        "The new pen we ordered (cage-3) has arrived. Could you inspect it for holes before we \
         move fish in?",
        "!no cage 3",
    ),
];

#[test]
fn operators_structures_are_read_in_full() {
    let p = one_pen();
    run_table(&p, STRUCTURES);
    run_table(&p, STRUCTURES_REFUSED);
    for (command, _) in STRUCTURES.iter() {
        let draft = p.plan(command).expect("a plan");
        assert!(
            draft.left_over.is_empty() && draft.confidence >= 0.8,
            "{command}: confidence {}, left over {:?}",
            draft.confidence,
            draft.left_over
        );
    }
}

#[test]
fn a_word_left_over_keeps_the_planner_unsure_and_framing_does_not() {
    let p = one_pen();
    let unsure = |command: &str| {
        let draft = p.plan(command).expect("a reading");
        assert!(
            draft.confidence <= UNSURE,
            "{command}: {}",
            draft.confidence
        );
        draft.left_over
    };
    assert_eq!(unsure("hold for 30 seconds, then surface, 80"), ["80"]);
    assert_eq!(
        unsure("inspect the east face, zorblax it, surface"),
        ["zorblax"]
    );
    assert_eq!(unsure("hold for 30 seconds, north 80"), ["80"]);
    // How long is "a bit"? Asked, not guessed.
    assert_eq!(
        unsure("Just sit tight there for a bit, yeah?"),
        ["for a bit"]
    );
    assert_eq!(unsure("hold a few minutes then surface"), ["a few minutes"]);
    for framed in [
        "Hey there, could you take a look at the south side of the net for any holes? Thanks a bunch!",
        "Work order WO-2291. Step 1: inspect the east face. Final step: surface.",
        "ROV, topside: um, hold for 30 seconds, uh, then surface, over.",
        "Pre-harvest check, per SOP: inspect entire net, high detail; detect holes.",
    ] {
        let draft = p.plan(framed).expect("a plan");
        assert!(
            draft.left_over.is_empty(),
            "{framed}: {:?}",
            draft.left_over
        );
        assert!(draft.confidence >= 0.8, "{framed}: {}", draft.confidence);
    }
}

#[test]
fn explain_names_the_words_behind_each_slot() {
    let draft = one_pen()
        .plan("Inspect the entire net cage using a spiral method at a 3-meter distance")
        .expect("a plan");
    let find = |slot: &str| {
        draft
            .explain
            .iter()
            .find(|t| t.slot == slot && t.action == 0)
    };
    assert_eq!(find("pattern").map(|t| t.words.as_str()), Some("spiral"));
    assert_eq!(
        find("standoff_m").map(|t| t.words.as_str()),
        Some("3-meter")
    );
    assert_eq!(
        find("region.face").map(|t| t.words.as_str()),
        Some("entire")
    );
    // A default slot is traced with no words.
    assert_eq!(find("detail").map(|t| t.words.as_str()), Some(""));
    let added = one_pen().plan("take a picture").expect("a plan");
    assert!(
        added
            .explain
            .iter()
            .any(|t| t.slot == "action" && t.value.starts_with("added"))
    );
}

#[test]
fn config_changes_defaults() {
    let site = Arc::new(site_with(vec![cylinder("cage-1", 0.0, 0.0)]));
    let config = OfflineConfig {
        default_standoff_m: 3.0,
        high_detail_standoff_m: Some(1.0),
        close_standoff_m: 1.5,
        default_hold_s: 25.0,
        add_report_for_detect: true,
    };
    let p = OfflinePlanner::new(site, config);
    run_table(
        &p,
        &[
            ("inspect the east side", "inspect standoff=3"),
            (
                "inspect the east side from close in",
                "inspect standoff=1.5",
            ),
            (
                "take a close look at the east side",
                "inspect standoff=1 detail=high",
            ),
            ("hold", "hold duration=25"),
            ("check for holes", "inspect; detect defects=hole; report"),
        ],
    );
    let parsed: OfflineConfig =
        serde_json::from_str(r#"{"default_standoff_m": 2.5}"#).expect("partial config");
    assert_eq!(parsed.default_hold_s, 10.0);
    assert!(serde_json::from_str::<OfflineConfig>(r#"{"bogus": 1}"#).is_err());
}

#[test]
fn a_limit_on_a_site_of_unequal_pens_names_the_pen_its_bands_fit() {
    // cage-1 (nearest the base) is 5 m deep, cage-2 12 m: "the top band" without a cage
    // could be flown at either, and cage-2's reaches 4 m.
    let mut deep = cylinder("cage-2", 20.0, 0.0);
    if let Pen::Cylinder { depth_m, .. } = &mut deep {
        *depth_m = 12.0;
    }
    let site = Arc::new(site_with(vec![cylinder("cage-1", 0.0, 0.0), deep]));
    let p = OfflinePlanner::new(site, OfflineConfig::default());
    run_table(
        &p,
        &[
            (
                "inspect the net but stay above 3 m",
                "inspect cage=cage-1 band=top",
            ),
            (
                "inspect the north face, no deeper than 4 m",
                "inspect cage=cage-1 face=north band=top; inspect cage=cage-1 face=north band=middle",
            ),
        ],
    );
}
