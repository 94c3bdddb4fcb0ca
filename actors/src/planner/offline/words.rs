//! The word list: which spellings mean what. Inflections (-s, -ing, -ed, -ly) and British
//! spellings (-tre, -ise, -our) are found by the lookup, so only base forms and irregular
//! forms are listed. A spelling with a space is a phrase; phrases beat single words.

use aquachat_runtime::plan::{Band, DefectKind, Detail, Face, Part, Pattern};

use super::lexicon::{Act, Conn, Rel, Sense};

const fn verb(act: Act) -> Sense {
    Sense::Verb { act, weak: false }
}

const fn weak(act: Act) -> Sense {
    Sense::Verb { act, weak: true }
}

type Group = (&'static [&'static str], &'static [Sense]);

use Act::*;
use Sense::*;

/// Spellings and their senses. When a spelling appears in two groups, the first wins (a test
/// forbids it).
#[rustfmt::skip]
pub(super) const GROUPS: &[Group] = &[
    // ----- actions -----
    (
        &[
            "inspect", "inspection", "examine", "examination", "survey", "scan", "investigate",
            "insp", "inpsect", "inspct", "revisar", "inspeccionar", "inspisere",
            "assess", "assessment", "audit", "inspec", "insepct", "take a gander", "have a gander",
            "gander", "take a peek", "have a peek", "insect", "inspekt", "keek", "hae a keek",
            "hygg", "hyggja", "kikk", "kikke", "sjekk", "sjekke", "control it", "controlar",
            "squiz", "have a squiz", "take a squiz", "verify", "eyes on", "get eyes on",
            "put eyes on",
            "revisar la",
            "have a keek", "take a keek",
        ],
        &[verb(Inspect)],
    ),
    (
        &[
            "check", "checkup", "chek", "chk", "look", "view", "observe", "review", "study", "explore", "patrol",
            "map",
            "monitor", "evaluate", "evaluation", "cover", "look at", "look over", "take a look",
            "lookover", "document", "documenting",
            "look around", "look round", "have a look around", "take a look around",
            "poke around", "nose around",
            "have a look", "go over", "check out", "do a pass", "a pass", "make a pass",
            // "go to the cage and do the north face".
            "do the",
        ],
        &[weak(Inspect)],
    ),
    (
        &[
            "reinspect", "rescan", "recheck", "re inspect", "re scan", "re check",
        ],
        &[verb(Inspect), Again],
    ),
    (
        &["quick look", "quick check", "glance", "quick and dirty"],
        &[weak(Inspect), Detail(Detail::Normal)],
    ),
    (
        &[
            "close look", "closer look", "good look", "proper look", "careful look",
            "detailed look", "thorough look", "close inspection", "closer inspection",
            "detailed inspection", "deep dive", "good hard look",
        ],
        &[verb(Inspect), Detail(Detail::High)],
    ),
    (
        &[
            "go around", "go round", "move around", "swim around", "drive around",
            "navigate around", "travel around", "head around", "fly around", "work around",
            "work your way around", "make your way around", "do a lap",
        ],
        &[verb(Inspect), AllFaces],
    ),
    (
        &[
            "circle around", "loop around", "orbit around", "circle round", "circumnavigate",
        ],
        &[verb(Inspect), AllFaces, Pattern(Pattern::Orbit)],
    ),
    (
        &[
            "go", "goes", "went", "move", "head", "navigate", "approach", "travel", "proceed",
            "gang", "ir", "vaya", "mobilise", "mobilize", "mobilise to", "mobilize to",
            "mak yer way tae", "mak yer way to", "mak yer way", "ve al",
            "drive", "fly", "swim", "reposition", "relocate", "transit", "goto", "visit", "reach",
            "get to", "get over to", "make your way", "steer", "bring it", "take it", "take me",
            "come", "pilot", "sail", "start at", "begin at", "start from", "begin from",
            "get yourself to", "get yourself too", "get yourself over to", "position at",
            "launch to", "launch at", "pop over to", "pop down to", "nip over to",
            "nip down to", "pop across to",
            "position yourself at", "position the vehicle at", "position it at", "head over to",
            "make your way to", "move over to", "go over to", "come over to", "swing over to",
            "go across to", "head across to",
            // "send it to the pen", "send the rov round the pen": not "send me the report".
            "send it", "send the rov", "send rov", "send the vehicle", "send the robot",
            "send the drone", "send her",
            "take the rov", "take the vehicle", "take the drone", "take the robot", "take her",
            "bring her", "bring him",
            "bring the rov", "bring the vehicle", "bring the drone", "bring the robot",
            "fly the rov", "fly the vehicle", "fly the drone", "fly it",
            "mv", "put the vehicle", "put the rov", "put the drone", "put it", "put her",
            "leave it parked at", "leave it parked", "leave her parked at",
            "take er", "take er in", "slide over to", "slide over", "slide",
            "chuck it", "chuck her",
            "tak her", "tak it",
            "position the rov at", "position the rov", "position the vehicle",
        ],
        &[weak(Move)],
    ),
    (
        &[
            "dive", "descend", "sink", "submerge", "go down", "move down", "head down", "drop",
            "trim down", "pop down", "nip down", "drop down",
        ],
        &[weak(Move), Down],
    ),
    (&["revisit"], &[weak(Move), Again]),
    (
        &[
            "capture", "photograph", "snap", "shoot", "film", "record", "take a shot",
        ],
        &[verb(Capture)],
    ),
    (
        &[
            "photo", "photos", "picture", "pictures", "pic", "pics", "image", "images", "imagery",
            "snapshot", "snapshots", "shot", "shots", "still", "stills", "photography", "foto",
            "footage", "video", "videos", "frame", "frames", "selfie", "photographs", "photie",
            "pitcher", "pitchers", "fotos", "bilde", "bilder",
            "quick photo", "quick picture", "quick shot", "quick snap", "quick pic",
        ],
        &[Image],
    ),
    (
        &[
            "take", "grab", "get", "make", "give me", "give us", "gimme", "acquire", "tak", "obtain",
            "kuha", "kuha ka", "provide", "supply",
            "tske", "tkae",
        ],
        &[Take],
    ),
    (
        &[
            "detect", "detection", "identify", "locate", "analyze", "analysis", "recognize", "det",
            "buscando",
            "find out", "detector",
        ],
        &[verb(Detect)],
    ),
    (
        &[
            "find", "found", "spot", "search", "hunt", "flag", "look for", "search for", "see if", "sea if",
            "see whether", "check whether", "check if", "look out for", "watch for",
            "keep an eye out for", "watch out for", "scan for", "are there", "is there", "see",
            "notice", "discover", "determine",
        ],
        &[weak(Detect)],
    ),
    (
        &[
            "report", "summarize", "summary", "debrief", "write up", "report back", "write it up",
            "compile a report", "compile the report", "prepare a report", "send it to me",
            "send it to us", "send them to me", "send them to us", "send it over", "send it back",
            "send them over",
            "write this up", "write them up", "rapport", "informe", "reporte",
            "forward a report", "forward the report", "forward me a report", "forward the findings",
            "forward findings", "forward the results", "produce a report", "produce the report",
            "report to follow", "a report to follow",
        ],
        &[verb(Report)],
    ),
    (
        &[
            "tell me", "let me know", "let me no", "inform me", "notify me", "inform", "notify", "send",
            "get back to me", "get back to us",
            "show me", "update me", "brief me", "tell us", "let us know", "keep me posted",
            "write", "write down", "note down", "email", "email me", "mail me",
        ],
        &[weak(Report)],
    ),
    (
        &[
            "ascend", "resurface", "emerge", "rise", "climb", "come up", "come back up", "go back up",
            "surf",
            "surface up", "head up", "float up", "pop up", "bring her up", "bring it up",
            "bring up", "bring the rov up", "bring the vehicle up", "take her up", "just surface",
            "get her up", "get it up", "get the rov up", "get the vehicle up",
        ],
        &[verb(Act::Surface)],
    ),
    (&["surface"], &[Sense::Surface]),
    (
        &[
            "hold", "hover", "pause", "loiter", "remain", "linger", "idle", "halt", "freeze",
            "haud", "espera", "esperar", "sit", "park", "hokd", "hlod", "hud", "dwell", "soak",
            "manten", "mantén", "manten posicion", "mantén posición", "haud yer position",
            "keep station", "station keep", "station keeping", "hold position", "hold station",
            "maintain station", "maintain position", "keep position",
            "stay in place", "hold in place", "remain in place", "stay where you are",
            "holding station",
            "hold your position", "stay put", "hold still", "stay still", "sit tight", "stand by",
            "keep stationary", "stay stationary", "remain stationary", "be stationary",
            "standby", "hang on", "hold on", "hang there", "hang around", "hang about",
            "hang tight",
        ],
        &[verb(Hold)],
    ),
    (&["wait", "stay", "stop", "rest"], &[weak(Hold)]),
    (
        &[
            "return", "recover", "recovery", "dock", "come back", "go back", "head back",
            "demobilise", "demobilize", "demobilise to", "demobilize to",
            "get it back", "get it straight back", "bring it straight back", "come straight back",
            "balik", "balik sa",
            "come on back", "back to us", "come back to us",
            "get back", "move back", "bring it back", "rtb", "retrieve", "return home",
            "come home", "go home", "head home", "back to where you started", "back home",
            "back to base", "back to the base", "back to dock",
            "where you started", "back to the start", "koma heim", "kom heim", "vuelve", "vuelva", "volver", "regresa",
        ],
        &[verb(Return)],
    ),
    // ----- where -----
    (
        &[
            "base", "home", "launch", "launch point", "start point", "starting point",
            "starting position", "start position", "deployment point", "recovery point", "boat",
            "hame", "base de", "bass", "base station",
            "back to the dock", "the dock", "at dock", "from dock", "by the dock",
            "vessel", "ship", "docking station", "home position", "topside",
        ],
        &[Base],
    ),
    (
        &[
            "north", "northern", "northward", "northwards", "northside", "northerly", "nord", "nrth",
            "norte", "nordside", "nordsiden", "tuath",
        ],
        &[Face(Face::North)],
    ),
    (
        &[
            "east", "eastern", "eastward", "eastwards", "eastside", "easterly", "esat", "ost",
            "echo", "ease",
            "\u{f8}st", "\u{f8}stsiden", "\u{f8}stside", "austur", "este",
        ],
        &[Face(Face::East)],
    ),
    (
        &[
            "south", "southern", "southward", "southwards", "southside", "southerly", "sout",
            "sur", "s\u{f8}r", "s\u{f8}rsiden", "s\u{f8}rside", "su\u{f0}ur",
            "souht", "sierra",
        ],
        &[Face(Face::South)],
    ),
    (
        &[
            "west", "western", "westward", "westwards", "westside", "westerly", "oeste", "vest",
            "vestsiden", "vestside", "whiskey",
        ],
        &[Face(Face::West)],
    ),
    (&["n side", "n face", "n fce", "n fc", "n wall"], &[Face(Face::North), Side]),
    (&["e side", "e face", "e fce", "e fc", "e wall"], &[Face(Face::East), Side]),
    (&["s side", "s face", "s fce", "s fc", "s wall"], &[Face(Face::South), Side]),
    (&["w side", "w face", "w fce", "w fc", "w wall"], &[Face(Face::West), Side]),
    (
        &[
            "northeast", "northeastern", "north east", "north eastern", "ne",
        ],
        &[Corner2(Face::North, Face::East)],
    ),
    (
        &[
            "northwest", "northwestern", "north west", "north western", "nw",
        ],
        &[Corner2(Face::North, Face::West)],
    ),
    (
        &[
            "southeast", "southeastern", "south east", "south eastern", "se",
        ],
        &[Corner2(Face::South, Face::East)],
    ),
    (
        &[
            "southwest", "southwestern", "south west", "south western", "sw",
        ],
        &[Corner2(Face::South, Face::West)],
    ),
    (
        &[
            "around", "round", "roon", "everywhere",
            "all over", "all around", "all sides", "every side",
            "each side", "all faces", "all the way around", "all round", "circumference",
            "perimeter", "all of it", "all of the net", "every face", "both sides", "in full",
            "whole thing", "everything", "all the way round", "the whole way round", "all round the net",
        ],
        &[AllFaces],
    ),
    (
        &[
            "the rest", "rest of it", "rest of the net", "the rest of the net", "the others",
            "the other faces", "the remaining faces", "remaining faces", "the rest of them",
        ],
        &[Rest],
    ),
    (&["do rest", "do the rest"], &[verb(Inspect), Rest]),
    // "then one at base": one more picture, there.
    (&["one at"], &[Again, At]),
    (&["here"], &[Here]),
    (
        &[
            "no closer than", "not closer than", "no nearer than", "not nearer than",
            "never closer than", "nothing closer than", "keep no closer than",
        ],
        &[NoCloser],
    ),
    (
        &[
            "on the same pass", "in the same pass", "during the same pass", "on that pass",
            "during that pass", "in that pass", "on the same run", "in the same run",
            "on the same sweep", "at the same time", "same pass",
        ],
        &[SamePass],
    ),
    // Regions said by where they lie from the last one ("the other side" is the vehicle's,
    // and refused).
    (
        &[
            "the face opposite it", "the face opposite", "the opposite face", "opposite face",
            "the face opposite that", "the face across from it",
            "opposite it", "the face on the opposite side",
            // ("do the" is read first: "do the face opposite it".)
            "face opposite it", "face opposite",
        ],
        &[Relation(Rel::Opposite)],
    ),
    (
        &[
            "the band above it", "the band above", "the band above that", "the next band up",
            "one band up", "a band up", "the band higher up", "band above it", "band above",
            "band above that", "next band up",
        ],
        &[Relation(Rel::Above)],
    ),
    (
        &[
            "the band below it", "the band below", "the band below that", "the next band down",
            "one band down", "a band down", "the band beneath it", "the band under it",
            "the band lower down", "band below it", "band below", "band below that",
            "next band down", "band beneath it", "band under it",
        ],
        &[Relation(Rel::Below)],
    ),
    // "a full inspection of the north face", "the whole east face": all of what is named;
    // the whole net when nothing is.
    (
        &[
            "hale", "whole", "wole", "entire", "entirety", "full", "complete", "completely", "fully",
        ],
        &[Whole],
    ),
    (
        &[
            "everything but", "all but", "all sides but", "every side but", "whole net but",
            "the whole net but", "whole thing but", "everywhere but", "all of it but",
        ],
        &[AllFaces, Except],
    ),
    (
        &[
            "top", "upper", "uppermost", "topmost", "higher", "highest", "high", "shallow",
            "shallower", "shallowest", "waterline", "water line", "rim", "top edge", "upper edge",
            "upper half", "top half", "top section", "near the top", "floating collar",
            "float collar", "collar", "float ring", "floater", "handrail", "surface ring",
            "splash zone", "splashzone", "just below the surface", "just under the surface",
            "just beneath the surface", "right below the surface", "up part", "upper part",
            "topp", "toppen", "the first metre", "first metre", "the top metre", "top metre",
            // Scots "tap"; Spanish "de arriba" is read elsewhere.
            "tap band", "the tap", "tap o", "tap",
        ],
        &[Band(Band::Top)],
    ),
    (
        &[
            "bottom", "btm", "bttm", "bot", "bunnen", "bunn", "lower", "lowest", "low", "deeper", "deepest", "floor", "seabed", "seafloor",
            "sea floor", "sea bed", "base of", "bottommost", "lower half", "bottom half",
            "bottom edge", "lower edge", "deep part", "deep end", "deep section",
            "near the bottom", "near the floor", "close to the floor", "close to the bottom",
            "sea bottom", "ocean floor", "sinker tube", "sinker ring", "sinker", "sinkers",
            "weight ring", "bottom ring", "down part", "down section", "part down", "under part",
            "underside", "the underneath",
        ],
        &[Band(Band::Bottom)],
    ),
    (
        &[
            "middle", "mid", "midwater", "mid water", "midsection", "mid section", "halfway",
            "half way", "halfway down", "half way down", "mid depth", "middle depth",
            "intermediate", "mid level", "middle level", "medium depth",
            "banda del medio", "del medio", "medio", "la banda del medio",
        ],
        &[Band(Band::Middle)],
    ),
    (
        &[
            "top to bottom", "bottom to top", "surface to bottom", "surface to the bottom",
            "top to the bottom", "all depths", "full depth", "whole depth", "entire depth",
            "full height", "whole height", "entire height", "every depth", "all levels",
            "every level", "all the way down", "top down", "from top to bottom",
        ],
        &[Band(Band::All)],
    ),
    (
        &[
            "left", "lefthand", "left hand", "leftmost", "left most",
        ],
        &[Part(Part::Left)],
    ),
    (
        &[
            "right", "righthand", "right hand", "rightmost", "right most", "rt", "richt",
            "richt hand", "rght", "rigt",
        ],
        &[Part(Part::Right)],
    ),
    (
        &[
            "center", "central", "centered", "centermost", "ctr", "cntr", "centro",
            "parte del centro", "del centro",
            // A face's parts are left, centre and right: its middle part is the centre one
            // ("the middle band" is a band).
            "middle part", "mid part",
        ],
        &[Part(Part::Center)],
    ),
    (
        &[
            "net", "nets", "netting", "mesh", "nett", "netwall", "net wall", "malla", "la malla",
            // Farm words for the net: "the bag", "the sock"; Faroese and Icelandic "nót".
            "bag", "net bag", "sock", "nót",
        ],
        &[Net],
    ),
    (
        &[
            "cage", "pen", "enclosure", "netpen", "net pen", "net cage", "fish cage", "fish pen",
            "fish farm", "sea cage", "sea pen", "farm", "merd", "merds", "jaula", "la jaula",
        ],
        &[Pen],
    ),
    (
        &["cages", "pens", "enclosures", "netpens", "farms"],
        &[PenPlural],
    ),
    (
        // "phase": speech-to-text's "face".
        &[
            "side", "sides", "face", "faces", "wall", "walls", "flank", "fce", "fc", "phase", "phases",
            "fave", "fsce",
        ],
        &[Side],
    ),
    (
        &[
            "part", "parts", "section", "sections", "area", "areas", "portion", "zone", "region",
            "segment", "bit", "edge", "edges", "panel", "quadrant", "end", "band", "bands", "bnd",
            "bamd", "bnad",
            "bnds",
            "tier", "tiers", "strip", "strips",
        ],
        &[Area],
    ),
    (&["corner", "corners"], &[Corner]),
    (&["up", "upward", "upwards"], &[Up]),
    (&["down", "downward", "downwards", "doon"], &[Down]),
    (
        &[
            "forward", "forwards", "backward", "backwards", "ahead", "sideways", "turn", "rotate",
            "yaw", "spin", "strafe", "reverse", "pitch", "roll",
            // Sides that depend on which way the vehicle faces: the plan cannot say them.
            "starboard", "port", "portside", "port side", "starboard side", "your left",
            "your right", "to your left", "to your right", "on your left", "on your right",
            "behind you", "in front of you", "the other side", "other side", "come about",
            "youre facing", "you are facing", "currently facing", "facing you",
            "ahead of you", "where you are facing", "where you were", "where you were before",
            "a bit closer", "a little closer", "little bit closer", "get closer", "go closer",
            "move closer", "closer to the net", "further away", "a bit further", "back off",
            "a little further", "further out", "back up a few", "back up a bit",
            "back up a little", "back off a bit",
            "a bit to the right", "a bit to the left", "bit to the right", "bit to the left",
            "slightly to the right", "slightly to the left", "a little to the right",
            "a little to the left", "a bit right", "a bit left",
            "where you just were", "back where you were",
        ],
        &[Relative],
    ),
    // ----- how -----
    (
        &[
            "spiral", "helix", "helical", "corkscrew", "corkscrewing", "screw", "spiraling",
            "helically", "spirally", "spiralling", "spiralling down", "spiraling down", "espiral",
            "spiralling around", "spiraling around",
        ],
        &[Pattern(Pattern::Helix)],
    ),
    (
        &[
            "zigzag", "zig zag", "lawnmower", "lawn mower", "lawn more", "zig sag", "raster", "boustrophedon", "rows",
            "row by row", "in rows", "back and forth", "side to side", "up and down", "serpentine",
            "go back and forth", "move back and forth", "swim back and forth", "sweep", "sweeps",
            "grid", "transect", "transects", "lanes", "lawnmowing", "mow", "lawnmwr", "lwnmwr",
            "mow the lawn", "mow the lawn on",
        ],
        &[Pattern(Pattern::Zigzag)],
    ),
    (
        &[
            "orbit", "orbits", "circle", "circles", "circular", "loop", "loops", "ring", "lap",
            "laps", "one depth", "single depth", "constant depth", "fixed depth",
            "one level", "single level", "constant level",
            // How to fly an inspection already named: "check the north face, circling around".
            "circling", "circling around", "circling round", "in circles", "in a circle",
        ],
        &[Pattern(Pattern::Orbit)],
    ),
    (
        &[
            "auto", "automatic", "automatically", "best pattern", "any pattern", "default pattern",
        ],
        &[Pattern(Pattern::Auto)],
    ),
    (
        &[
            "detailed", "detail", "carefully", "careful", "thorough", "thoroughly", "meticulous",
            "con mucho detalle", "mucho detalle", "detalle",
            "meticulously", "closely", "in detail", "in depth", "high detail", "high resolution",
            "hi res", "high res", "fine", "finely", "detail high", "slowly", "slow", "precise",
            "precisely",
            "intensive", "exhaustive", "comprehensive", "rigorous", "rigorously", "close up",
            "up close", "full detail", "great detail", "scrutinize", "scrutiny", "zoom in",
            "painstaking", "painstakingly", "attentively", "hi det", "high det", "hi def",
            "high def",
            "detail level high", "higher detail", "more detail", "greater detail", "finer detail",
            "a higher detail", "at higher detail",
        ],
        &[Detail(Detail::High)],
    ),
    (
        &[
            "quick", "rough", "brief", "fast", "cursory", "overview", "normal detail",
            "low detail", "standard detail", "superficial", "detail normal", "detail low", "coarse", "rapid", "swift", "normal",
            "standard", "regular", "normal det", "norm det", "std det", "low det", "lo det",
            "detail level normal",
        ],
        &[Detail(Detail::Normal)],
    ),
    (
        &[
            "as close as possible", "as close as you can", "as close as safely possible",
            "as close as it is safe", "as close as is safe", "as close as safe",
            "minimum distance", "minimum standoff", "closest possible", "min distance",
            "min standoff",
        ],
        &[Closest],
    ),
    (
        &[
            "tight standoff", "tight", "close in", "close range", "short standoff",
            "short distance", "close distance", "close to it",
        ],
        &[Close],
    ),
    // "go close to the net": the net is still the place.
    (
        &[
            "close to the net", "close to the mesh", "close to the netting", "tight to the net",
        ],
        &[Close, Net],
    ),
    // ----- what to look for -----
    (
        &[
            "hole", "holes", "rotura", "roturas", "tear", "tears", "torn", "rip", "rips", "ripped", "gap", "gaps",
            "hoyos", "hoyo",
            // speech-to-text's "holes"
            "wholes",
            "hull", "huller", "hol", "agujero", "agujeros", "roto", "rotos",
            "breach", "breaches", "breached", "opening", "openings", "puncture", "punctured",
            "rupture", "ruptured", "broken", "cut", "cuts", "break", "breaks", "slit", "slits",
            "split", "escape", "escapes", "escape points", "bite", "bites", "bitten", "tares",
            "bite marks", "chewed",
        ],
        &[Defect(DefectKind::Hole)],
    ),
    (
        &[
            "fouling", "biofouling", "bio fouling", "fouled", "growth", "marine growth", "biological growth", "growing",
            "marine organism", "marine organisms", "growth of marine organism",
            "growth of marine organisms",
            "begroing", "groe", "incrustaciones",
            "grown", "fowling",
            "mussel", "mussels", "barnacle", "barnacles", "hydroid", "hydroids",
            "slime", "biogrowth", "bio growth", "clogging", "clogged", "encrusted", "encrustation",
            "tunicates", "sea squirts", "foul", "biomass",
        ],
        &[Defect(DefectKind::Biofouling)],
    ),
    (
        &[
            "seaweed", "seaweeds", "sea weed", "see weed", "sea weeds", "wead", "kelp", "tari", "tare", "tang", "feamainn",
            "\u{fe}\u{f6}rungar", "vegetation", "plant", "plants", "weed", "veg",
            "weeds", "sea grass", "seagrass", "macroalgae", "algal", "alga",
        ],
        &[Defect(DefectKind::Vegetation)],
    ),
    // Algae grows on a net as plants do and fouls it as mussels do: both are looked for.
    (
        &["algae", "algea", "alge", "algae growth", "algas"],
        &[Defect(DefectKind::Vegetation), Defect(DefectKind::Biofouling)],
    ),
    (
        &[
            "damage", "damages", "damaged", "issue", "issues", "defect", "defects", "defective",
            "dmg",
            "problem", "problems", "amiss", "anything amiss", "anything wrong", "something wrong", "wrong", "abnormality",
            "abnormalities", "abnormal", "anomaly", "anomalies", "anomalous", "fault", "faults",
            "faulty", "flaw", "flaws", "irregularity", "irregularities", "wear and tear", "wear",
            "deterioration", "condition", "integrity", "health", "abrasion", "abrasions",
            "ony bother", "any bother", "danos", "daños", "dano", "unusual", "out of the ordinary",
            "concerns", "trouble", "weak spots", "weakness", "failures", "failure",
            "defect types", "all defect types", "every defect type", "all defects",
            // "check the east face for everything except holes": looked for, every kind.
            "for everything", "for every kind of defect", "for all kinds of defects",
        ],
        &[Defect(DefectKind::Any)],
    ),
    // ----- numbers and their cues -----
    (
        &[
            "every", "evry", "evey", "each", "per", "capture_every_m", "capture_every", "ea", "a photo per", "a shot per", "a picture per",
        ],
        &[Every],
    ),
    (
        &[
            "intervals", "interval", "apart", "spacing", "spaced", "increments", "increment",
            "capture spacing", "photo spacing", "picture spacing", "image spacing",
            "capture interval", "photo interval",
        ],
        &[Interval],
    ),
    (
        &[
            "distance", "standoff", "stand off", "away", "off", "aff", "clearance", "within", "offset", "back",
            "range", "from the net", "off the net", "standoff_m", "standoff_metres", "from the cage", "from the netting", "from it",
            // A standoff changed: the verb is no move of the vehicle.
            "drop the standoff", "drop the standoff to", "reduce the standoff", "reduce the standoff to",
            "increase the standoff", "increase the standoff to", "change the standoff to",
            "bring the standoff in to", "set the standoff to", "make the standoff",
        ],
        &[Distance],
    ),
    (
        &[
            "depth", "depths", "below", "beneath", "under", "underneath", "below the surface",
            "profundidad", "dybde",
            "under the surface", "under water", "underwater", "beneath the surface",
        ],
        &[Depth],
    ),
    (&["deep"], &[Deep]),
    (
        &[
            "shallower than", "above", "higher than", "no deeper than", "not deeper than",
            "no lower than", "not lower than", "not below", "never below", "no further down than",
            "max depth", "maximum depth", "depth limit", "max depth of", "maximum depth of",
            "depth limit of", "not exceeding", "not exceeding a depth of", "but not below",
            "but not deeper than", "but no deeper than", "but never below", "but not lower than",
            "dont exceed", "do not exceed", "never exceed", "dont go past", "nothing deeper than",
            "dont go below", "do not go below",
        ],
        &[Shallower],
    ),
    (&["deeper than", "lower than", "further down than", "past", "beyond"], &[Deeper]),
    (&["from"], &[From]),
    (&["between"], &[Between]),
    (&["at"], &[At]),
    (&["to", "towards", "toward", "into", "onto", "tae"], &[To]),
    (&["for", "during", "fer", "fir"], &[For]),
    (&["x"], &[Axis(0)]),
    (&["y"], &[Axis(1)]),
    (&["z"], &[Axis(2)]),
    (
        &[
            "point", "coordinate", "coordinates", "coords", "waypoint", "location", "position",
            "a spot", "the spot",
            "wpt", "wp",
            // A named place to be at, not work to do there.
            "survey point", "survey position", "survey station", "inspection point",
            "inspection position", "photo point", "photo position",
            "punto", "posicion",
            "xyz",
        ],
        &[PointWord],
    ),
    (
        &[
            "at each", "at both", "at each of them", "at each point",
            "at each place", "at each position", "at each location", "at each stop",
            "at each waypoint", "at each spot", "at every point", "at every stop",
            "at both points", "at both places", "at both positions", "each place",
            "at each of those", "at each of the points",
        ],
        &[AtEach],
    ),
    (
        &[
            "photograph each", "photograph each of them", "a photo of each", "a photo at each",
            "a picture at each", "visit and photograph each",
        ],
        &[verb(Capture), AtEach],
    ),
    (
        &[
            "first", "firstly", "first of all", "primero", "to start", "to begin", "start by", "begin by",
            "initially",
        ],
        &[Conn(Conn::First)],
    ),
    (&["second", "secondly"], &[Ordinal(2)]),
    (&["third"], &[Ordinal(3)]),
    (&["fourth"], &[Ordinal(4)]),
    (&["fifth"], &[Ordinal(5)]),
    (&["sixth"], &[Ordinal(6)]),
    (&["seventh"], &[Ordinal(7)]),
    (&["eighth"], &[Ordinal(8)]),
    (&["ninth"], &[Ordinal(9)]),
    (&["tenth"], &[Ordinal(10)]),
    (
        &["all", "both", "any of the", "all the", "all of the"],
        &[All],
    ),
    // ----- sequence -----
    (
        &[
            "then", "and then", "despues", "luego", "after that", "after this", "afterwards", "afterward", "next",
            "and after",
            "on completion", "upon completion", "completion",
            "followed by", "once done", "once finished", "once complete", "once completed",
            "once you are done", "once youre done", "when done", "when finished", "when complete",
            "when you are done", "when youre done", "after which", "subsequently", "later",
            "finally", "lastly", "at the end", "in the end", "to finish", "last of all",
            "and finally", "and lastly", "once that is done", "when that is done",
            "and afterwards", "once thats done", "when thats done", "after you are done",
            "after youre done", "and after that", "thereafter",
        ],
        &[Conn(Conn::Then)],
    ),
    (
        &[
            "before that", "before this", "but first", "prior to that", "prior to this",
            "before doing that", "before you do that", "beforehand", "before doing so",
            "but before that", "and before that", "before you do", "before doing this",
        ],
        &[Conn(Conn::BeforeThat)],
    ),
    (&["before", "prior to", "ahead of"], &[Conn(Conn::Before)]),
    (
        &["after", "once you have", "once youve", "after you have"],
        &[Conn(Conn::After)],
    ),
    (
        &[
            "and", "also", "plus", "as well as", "and also", "along with",
        ],
        &[Conn(Conn::And)],
    ),
    // ----- modifiers -----
    (
        &[
            "ok", "okay", "alright", "all right", "in good shape", "in good condition", "intact",
            "in order", "holding up", "looking good", "is fine", "looks fine", "look fine",
            "seems fine", "are fine", "be fine", "looks good", "look good", "looks ok",
            "looks okay", "look like", "looks like", "is clean", "are clean", "look clean",
            "looks clean", "clean enough", "all fine", "its fine", "it is fine", "is all fine",
            "its all fine", "all good",
        ],
        &[Okay],
    ),
    // "how does the east side look?": a question about its state.
    (
        &["how does", "how do", "how is", "how are", "hows", "how looks"],
        &[Question, Okay],
    ),
    // Things the vehicle has no tool for: asked for, they are refused, not inspected.
    (
        &[
            "clean", "wash", "scrub", "repair", "mend", "sew", "stitch", "remove", "harvest",
            "fix",
            // Spanish, Norwegian
            "lavar", "limpiar", "reparar", "arreglar", "vaske", "reparere",
            "feed the", "feed them", "feed fish", "feed salmon", "vacuum", "patch the", "patch up",
            "drop some feed", "drop feed", "drop the feed", "throw feed", "spread feed",
            "feeding the", "give them feed",
            "patch it", "patch them", "kill", "replace", "install", "pick up", "pick it up",
            "pick that up", "pick them up", "pick this up", "fish it out", "grab it",
            "count the fish", "count fish", "count the salmon", "fish count", "count them",
            "count how many", "how many fish", "number of fish",
            "get rid of", "cut out", "cut a", "cut the", "cut away", "cut off", "cut through",
            "cut loose", "trim", "scrape", "brush",
            "pressure wash", "hose", "untangle", "free the", "unsnag", "tie", "tighten",
            "measure", "oxygen", "salinity", "water sample", "gripper", "manipulator", "claw",
            "water quality", "water temperature",
        ],
        &[Unsupported],
    ),
    // "how deep is the net?": a question of fact about the site, not a mission.
    (
        &[
            "how deep", "how big", "how wide", "how far", "how many", "how long", "how old",
            "how much", "what time", "when is", "when does", "whats the time",
        ],
        &[FactQuestion],
    ),
    // Speech-to-text's faces: "the wet side", "the sow side".
    (&["wet side", "wet face"], &[Face(Face::West), Side]),
    (&["sow side", "sow face"], &[Face(Face::South), Side]),
    (&["right under", "right below", "right beneath"], &[Depth]),
    (&["right at"], &[At]),
    (
        &["high quality", "good quality", "best quality", "top quality", "hq"],
        &[Detail(Detail::High)],
    ),
    (&["take another", "grab another", "snap another"], &[Take, Image]),
    // "Once you're at the pen, hold for 30 s": getting there is the first step.
    (
        &[
            "once youre at the pen", "once you are at the pen", "when youre at the pen",
            "when you are at the pen", "once you get to the pen", "when you get to the pen",
            "once you reach the pen", "when you reach the pen", "once at the pen",
            "when at the pen", "once youre at the cage", "when you get to the cage",
            "once you get to the cage", "once you reach the cage",
        ],
        &[verb(Move), Pen],
    ),
    // "..., all at 1.5 m", "both in high detail": for every inspection said so far.
    (
        &[
            "all at", "all in", "both at", "both in", "each at", "all of them at",
            "all of them in", "both of them at", "both of them in", "all with", "both with",
            "each with", "each of them with", "each of them at",
            "all of them with", "both of them with",
            // Said after the settings: "spiral at 2 m both times".
            "both times", "each time", "every time", "for both", "for both of them",
            "for each of them", "on both", "both passes", "each pass",
        ],
        &[ToAll],
    ),
    (&["go back over", "go over it again"], &[verb(Inspect), Again]),
    // Radio framing and conditions the plan cannot hold ("if you see one, photograph it"):
    // the plan does what follows unconditionally.
    (
        &[
            "pilot to rov", "topside to rov", "surface to rov", "control to rov",
            "pilot to vehicle", "rov from pilot", "this is pilot", "this is topside",
            "if you see any", "if you find any", "if you spot any", "if there are any",
            "if there is any", "if so", "if found", "if any",
        ],
        &[Filler],
    ),
    (
        &[
            "no more than", "not more than", "at most", "at the most", "a maximum of",
            "at a maximum", "maximum of",
        ],
        &[AtMost],
    ),
    (
        &[
            "at least", "no less than", "not less than", "a minimum of", "minimum of",
        ],
        &[AtLeast],
    ),
    (
        &[
            "mooring", "moorings", "mooring line", "mooring lines", "anchor", "anchors",
            // Another farm's pen is not this site's.
            "the neighbours pen", "neighbours pen", "the pen next to ours", "the neighbouring pen",
            "neighbouring pen", "the next pen over",
            "anchor chain", "anchor chains", "buoy", "buoys", "bird net", "bird nets",
            "bird netting", "feed barge", "barge", "feed pipe", "feed pipes", "feeding pipe",
            "walkway",
        ],
        &[Unmodelled],
    ),
    (
        &[
            "centre of the pen", "center of the pen", "centre of the cage", "center of the cage",
            "centre of the net", "center of the net", "inside the pen", "inside the cage",
            "inside the net",
            "into the pen", "into the cage", "into the net", "pen centre", "pen center",
            "cage centre", "cage center", "among the fish", "in with the fish",
            "middle of the pen", "middle of the cage", "through the net", "to the inside",
            "inside of the net", "inside of the pen", "the inside of the cage",
        ],
        &[InsideNet],
    ),
    (
        &[
            "no wait", "wait no", "no sorry", "sorry", "i meant", "i mean", "sorry i meant",
            "actually", "no actually", "make that", "scratch that", "correction", "or rather",
            "my bad", "oops", "no no", "make it", "on second thought", "on second thoughts",
            // Radio: what follows repeats what came before, and stands.
            "i say again", "say again", "i repeat", "i say again all after",
            "actually no",
            "second thoughts",
        ],
        &[Correction],
    ),
    // Everything said before it in the step goes.
    (
        &[
            "cancel that", "forget that", "scrap that", "never mind", "nevermind", "forget it",
            "forget about it", "scrap it", "skip it", "skip that", "no skip it",
            "belay that", "disregard that", "ignore that", "abort that",
        ],
        &[Cancel],
    ),
    (
        &[
            "not", "dont", "do not", "never", "no", "without", "skip", "avoid", "no need to",
            "doesnt", "shouldnt", "nor", "dont bother", "no need for", "neither", "ignore",
            "disregard", "instead of", "rather than", "stay clear of", "keep clear of",
            "keep away from", "stay away from",
            // Scots
            "dinnae", "dinna", "dinnae bother", "dinnae bother wi",
            // radio's "no" ("negative 3" is read as a number before this)
            "negative", "no further", "no more", "no other",
        ],
        &[Negation],
    ),
    (
        &[
            "except", "excluding", "apart from", "other than", "but not", "except for",
            "aside from", "save for", "exclude", "leave out", "omit", "leaving out", "minus the",
            // speech-to-text's "except"
            "accept", "excepting",
            // shorthand
            "exc", "excl", "exclg", "xcpt",
            // Scots: "the hale net bar the west face".
            "bar the",
        ],
        &[Except],
    ),
    (
        &[
            "again", "once more", "one more time", "one more", "another", "a second time", "repeat", "redo",
        ],
        &[Again],
    ),
    (&["twice"], &[Twice]),
    // Dictation spoken aloud: "inspect the south face full stop look for holes"; and "so I
    // can check the camera feed": what follows is why, not another order.
    (
        &[
            "full stop", "new line", "new paragraph", "fullstop", "so i can", "so we can",
            "period new line", "period", "comma",
            "so that i can", "so that we can", "so they can", "so he can", "so she can",
            "so the divers can", "so the crew can",
        ],
        &[Stop],
    ),
    (&["same depth", "the same depth", "same height"], &[SameDepth]),
    // How long is "a bit"? A hold of no stated length is asked about, not guessed.
    (
        &[
            "for a bit", "a wee while", "for a while", "a few minutes", "a few seconds",
            "for a little while", "un rato",
        ],
        &[Vague],
    ),
    (
        &[
            "same parameters", "the same parameters", "same settings", "the same settings",
            "same as before", "as before", "same config",
        ],
        &[SameSettings],
    ),
    (
        &[
            "the same", "same thing", "the same thing", "likewise", "same", "there too",
            "repeat for", "repeat on", "repeat that for", "repeat that on", "repeat it for",
            "repeat it on",
            "same there", "the same there", "do the same", "do the same thing", "do same",
        ],
        &[Same],
    ),
    (&["same again", "the same again"], &[Same, Again]),
    (
        &[
            "what", "how", "where", "why", "which", "who", "whats", "wheres",
        ],
        &[Question],
    ),
    (&["a", "an", "the"], &[Article]),
    (
        &[
            "rov", "vehicle", "robot", "drone", "sub", "submarine", "bluerov", "blueye", "auv",
            "rover", "camera", "cam", "thruster", "thrusters",
        ],
        &[Vehicle],
    ),
    (
        &[
            "aquaculture", "fish", "salmon", "results", "result", "findings", "finding",
            "structure", "site", "water", "subsea", "mission", "status", "state", "current",
            "pass",
        ],
        &[Domain],
    ),
    (
        &[
            "please", "pls", "plz", "but", "kindly", "can", "could", "would", "will", "shall",
            "should", "you", "u", "i", "id", "im", "want", "wanna", "need", "needs", "like", "of",
            "on", "in", "with", "using", "use", "via", "by", "as", "along", "across", "over",
            "about", "me", "my", "our", "us", "we", "lets", "let", "it", "its", "this", "that",
            "these", "those", "there", "do", "does",
            "did", "done", "perform", "conduct", "carry out", "execute", "run", "start", "begin",
            "commence", "initiate", "undertake",
            "make sure", "some", "any", "just", "now", "too", "so", "or", "if", "whether", "when",
            "while", "whilst", "once", "thanks", "thank", "very", "much", "hey", "hi", "hello",
            "yes", "great", "good", "nice", "mate", "buddy",
            "method", "mode", "technique", "pattern", "path", "trajectory", "route", "manner",
            "way", "style", "fashion", "ones", "have", "has", "had", "maintain",
            "maintaining", "keep", "keeping", "through", "thru", "level", "layer", "right away",
            "right now", "straight", "directly", "immediately", "asap", "soon", "there are",
            "there is", "something", "anything", "somewhere", "number", "nr", "num", "your",
            "yourself", "them", "they", "their", "which is", "where there", "hereafter", "near",
            "nearby", "close", "closer", "next to", "beside", "by the", "against", "out",
            "into the", "inside", "outside", "exterior", "outer", "inner", "interior",
            "entire time", "whole way", "possible", "job", "task",
            "kind", "sort", "try", "attempt", "procedure", "operation", "go ahead", "begin to",
            "start to", "lot", "lots", "few", "several", "many", "more", "less", "fewer", "bigger",
            "small", "big", "large", "little", "size", "sized", "metre", "meter", "meters",
            "metres", "m", "unit", "units", "times", "time", "while you are at it",
            "while youre at it", "sure", "certainly", "exactly", "really", "line", "lines",
            "bother", "finish", "finished", "a moment", "moment", "moments", "a while", "go and",
            "scope", "deliverable", "deliverables", "objective", "please note", "right by",
            "when you get a chance", "when you have a moment", "when youve got a moment",
            "if you get a chance", "hiya", "cheers", "youve", "got", "starting from the top",
            "starting at the top", "starting from the bottom", "starting at the bottom",
            "start from the top", "start at the top", "start from the bottom",
            "start at the bottom",
            "right next to", "right on",
            "come and", "go ahead and", "over and out", "mind", "would you mind",
            "do you mind",
            "a little while",
            // Spoken hesitation, radio procedure words, and "staying 2 m off" (a cue for the
            // standoff, not a hold).
            "um", "umm", "uh", "uhh", "er", "erm", "ehm", "hmm", "copy", "copy that", "roger",
            "not sure", "not too sure", "unsure", "not certain", "any chance", "be able to",
            "ah", "exact", "sir", "na", "dae", "wan", "naw", "ahora",
            // Spanish framing
            "haz", "hazme", "de", "del", "con", "un", "una", "los", "las", "para", "porfa",
            "puedes", "podrias", "pero", "oye",
            "you are instructed to", "you are requested to", "you are asked to",
            "you are required to", "you are to",
            "operations centre", "operations center", "ops centre",
            "ops center", "control centre", "control center", "ops room", "control room",
            "roger that", "wilco", "roger your last", "copy your last", "sb", "gm", "staying", "ready", "when ready", "when youre ready",
            "in a rush", "rush", "hurry", "quickly", "leaving", "going", "basically", "kinda",
            "okay so", "final step", "last step", "next step", "work order", "work orders",
            "items", "per sop", "sop", "only", "solely", "exclusively", "give",
            // Status, not orders: "go home, inspection is finished".
            "inspection is finish", "inspection is finished", "inspection finished",
            "inspection is done", "inspection done", "inspection is complete",
            "inspection complete", "inspection completed", "inspection is over",
            "inspection over", "survey complete", "survey done", "survey finished",
            // Chatter a pilot hears past.
            "her", "him", "she", "he", "thing", "things", "stuff", "yeah", "yep", "yup", "k",
            "kk", "maybe", "perhaps", "guess", "i guess", "hope", "i hope", "think", "i think",
            "ill", "well", "today", "tonight", "tomorrow", "this morning", "this afternoon",
            "the plan is", "documentation", "for the documentation", "evidence", "claim",
            "claim file", "file", "written", "single", "instead", "clockwise",
            "anticlockwise", "counterclockwise", "counter clockwise", "stabilisation",
            "stabilization", "manager", "site manager", "building up", "build up", "buildup",
            "building",
            "mission complete", "job done", "all done", "were done", "we are done",
            "righto", "right o", "right oh", "right then", "right so", "doing", "pop over",
            "why dont you", "why dont we", "must", "must to", "have you seen", "gie",
            "guid", "ony", "awa", "come awa", "aye", "wee", "hae", "o", "ideal",
            "would be ideal", "submit", "interested", "settlement", "yesterday",
            "it was done yesterday", "you know", "know", "confirm", "quantify", "documented",
            "note", "thx", "ty", "tnx", "we did that",
            "pop", "nip", "nip over", "too much trouble", "not too much trouble", "if its not too much trouble",
            "if it is not too much trouble", "if its no trouble", "no trouble", "love", "id love",
            "thanks for waiting", "so much", "many thanks", "in turn", "in a row",
            "in that order", "each in turn", "for the audit",
            "for the record", "for the insurer", "for the insurance", "for the report",
            "much appreciated", "appreciated", "appreciate it", "ta", "good on ya",
            "good on you", "thanks a bunch", "thanks a lot", "be a dear", "legend",
            "duration_s", "duration", "for a duration of", "spec", "specs", "specification",
            "when you get a sec", "when you get a second", "when you get a minute",
            "when you get a moment", "when you have a sec",
            "when you have a minute", "if you have a minute",
            "if you get a sec", "if you get a minute", "got a sec", "you got a sec",
            "when youve got a sec", "when youve got a minute", "when you get a mo",
            // Pilots' talk for the end of the work.
            "knock off", "knock off and", "done for the day", "were done for the day",
            "classes", "defect classes", "generate", "suss", "suss out", "deep breath",
            "right there", "right here", "there instead", "too far", "too close", "too near",
            "was right", "was correct", "is right", "is correct", "was fine",
            "finish the work", "finished the work", "we have finish the work",
            "as you face it", "as you face the net",
            "did i do that right", "did i do it right", "is that right", "ha", "haha",
            "take your time", "no rush", "no hurry",
            "to be thorough", "just to be thorough", "to be safe", "just to be safe",
            // Left and right of a face are as seen facing it: said to make sure, not work.
            "when you look at the face", "when you look at it", "as you look at it",
            "as you look at the face", "when looking at it", "when looking at the face",
            "looking at it", "facing it", "when facing it", "when you face it",
            "as seen from outside", "as seen from the outside", "seen from outside",
            // Dialect and second-language framing: Scots, Chilean Spanish, Norwegian.
            "takk", "tusen takk", "tu", "por", "por favor", "cara", "wi", "ya", "lad", "lass", "noo", "ye", "yere", "youre", "dear", "xx", "po", "la",
            "round about", "roundabout", "dear pilot", "hi pilot", "hello pilot", "dear operator", "dear operators",
            "dear team", "dear all", "hi all", "hello all", "dear sir", "dear sirs",
            "heres what we need", "here is what we need", "heres what i need",
            "here is what i need", "heres the plan", "here is the plan", "heres what to do",
            "el", "real quick", "real fast", "quick favour", "quick favor",
            "quick question", "quick thing", "quick request", "aint",
            // The launch as a time, not the launch point.
            "after you launch", "once you launch", "when you launch", "after we launch",
            "once we launch", "after launch", "after launching", "once launched",
        ],
        &[Filler],
    ),
    (
        &[
            "is", "are", "be", "been", "being", "am", "was", "were", "isnt", "arent", "wasnt",
            "werent", "has been", "have been", "had been", "have seen", "has seen", "had seen",
            "have noticed", "has noticed", "have spotted",
            // With their subject: "we're" is written "were" too.
            "weve", "theyre", "thats", "theres", "ive", "theyve", "hes", "shes",
        ],
        &[Be],
    ),
    // What the operator tells of the farm, the fish and the weather: context a pilot
    // hears past, never work.
    (
        &[
            "cod", "halibut", "trout", "lice", "jumping", "acting", "acting odd", "odd",
            "had a report of", "had reports of", "had a report", "last nite", "pre", "post",
            "check complete", "checks complete", "checks done", "check done", "fogged",
            "battery getting low", "traffic", "hit", "quantified", "certificate", "anywhere",
            "the work is finished", "work is finished", "the work is finish",
            "on behalf of", "behalf", "restocking", "policy renewal", "renewal", "whatsoever",
            "apparently", "reading", "project", "safely", "where the light is", "strongest",
            "be a pain", "pain", "as i understand it", "understand", "by hand", "battery low",
            "low battery", "battery is low", "coming in fast",
            "pull it out", "havent got all day", "i havent got all day", "for today",
            "systems check", "system check", "a systems check", "because of the",
            "colonisation", "colonization", "coverage", "index", "behaviour", "behavior",
            "fronds", "snag", "showing", "incident log", "safety log", "the log", "acoustic test",
            "is enough", "ish", "ooh", "sign off on", "ill sign off on", "never seen",
            "warm up", "warmup", "camera warm up", "heavy", "separately", "individually",
            "i want to see something", "i want to see whether", "i want to see if",
            "around the vehicle", "around the rov", "around the drone", "probably", "harbour",
            "i just want to see", "so i can see", "so we can see", "i want to see what",
            "to ask you to", "ask you to",
            "better",
            "the last dive", "the last run", "last dive", "last run",
            // A report already made is no report to make.
            "the last report", "your last report", "the previous report", "last weeks report",
            "yesterdays report", "the report from yesterday", "thanks for the report",
            "water column", "the water column", "experiment", "the experiment", "trial",
            "photogrammetry", "photogrammetry trial", "protocol", "the protocol specifies",
            "methodology", "methodology note", "accordingly", "strata", "depth strata",
            "sampling design", "our sampling design", "testing whether", "were testing whether",
            "affects", "detection rate", "sensor payload", "the sensor payload", "ministry",
            "insurance guy", "voice memo", "machine", "the machine", "deck", "the deck",
            "dream", "stress", "whatever", "who knows", "plastic bag", "a plastic bag",
            "visible", "sleep", "mind at ease", "put my mind at ease", "on the boat",
            "from the boat", "im on the boat", "bank", "the bank", "regulator", "growers",
            "quid", "stock", "bankrupted", "neighbour", "swap", "battery", "battery left",
            "much battery left", "left on the battery", "time left", "before lunch",
            "after lunch", "lunch", "aqui", "aquí", "rapidito", "terminamos",
            "terminamos por hoy", "por hoy", "hoy", "hay mucho", "jist", "yer", "wondering",
            "i was wondering if", "was wondering if", "establish whether", "to establish whether",
            "brb", "sensor data", "the sensor data", "khh",
            "khhh", "kshh", "krrk", "static", "noise", "garbled", "control", "took", "growth data", "our growth data",
            "no action needed", "no action needed on that", "no action required", "rule out",
            "estimate", "to estimate", "during the inspection", "during inspection",
            "looking at the net", "facing the net", "pointing at the net", "towards the net",
            "shouldnt we", "should we", "taking a break", "on a break", "youve got it",
            "you have it", "over to you", "you have control", "youve got control",
            "done with inspections", "done with the inspection", "done with the inspections",
            "for all surface of net", "all surface of net", "all surface of the net",
            "after the soak", "once the soak is done",
            "quick quick", "the current comes from", "current comes from",
            "its been rubbing", "been rubbing", "rubbing",
            "going ahead", "executing", "proceeding", "so thats", "were going to",
            "we are going to", "im going to",
            "sure look", "grand job", "me son", "my son", "after arriving", "arriving",
            "before anything else", "throughout", "no deeper",
            "and dont leave the site", "dont leave the site", "leave the site", "nothing else",
            "too long", "thats too long", "thats too short", "existence", "confirm the existence of",
            "were done with inspections", "were done with the inspections",
            "we are done with inspections", "were done with the inspection",
            "during the survey", "during the pass", "while inspecting", "as you inspect",
            "to rule out", "my screen", "on my screen", "the screen",
            "check something", "something on my screen",
            // Work told as done, and how it went.
            "for handover", "handover", "already", "blurry", "was blurry", "got through",
            "i got through", "weve got through", "ive done", "we did", "i did", "done already",
            "already done",
            // People, doubts and asides around a request.
            "allowed", "supervisor", "unclear", "confusing", "forgot", "i forgot", "oh",
            "suspect", "i suspect", "treatment", "the treatment", "lice treatment", "test",
            "equipment", "equipment log", "the equipment log", "log", "like to ask",
            "id like to ask", "i would like to ask", "to ask the robot",
            // Repair said of the net crew's work, not asked of the vehicle.
            "repair area", "the repair area", "repair crew", "repair team", "repair work",
            "pre repair", "prerepair", "after the repair", "before the repair", "thats the maximum", "fog",
            "we cant see", "qa", "to qa",
            "we want to see whether", "i wanna see",
            "naman", "ng", "sa", "po ng",
            "never used", "never tried", "ive never seen", "growth study", "fouling study",
            "the growth study",
            "for the monthly report", "for the weekly report",
            "for the annual report", "for our report", "for my report", "for the licensing report",
            "for their report", "for the insurance report",
            "happy", "bad", "lovely", "sunny", "calm", "flat calm", "swell", "overnight",
            "settled", "rain", "wind", "windy", "gale", "gale warning", "warning", "storm",
            "weather", "turning", "forecast", "tide", "high tide", "low tide", "night", "week", "next week", "shift",
            "end of shift", "pick", "favour", "favor", "diver", "divers", "reported",
            "moving fish", "moving the fish",
            "insurer", "insurers", "adjuster", "loss adjuster", "team", "crew", "boss", "skipper",
            "client", "auditor", "surveyor", "owner", "office", "says", "said", "asks", "wants",
            "wanted", "told", "call", "called", "type", "word", "say", "shows", "showed", "day",
            "days", "new", "old", "morning", "good morning", "evening", "good evening",
            "afternoon", "weekend", "arvo", "mainly", "obviously", "honestly", "gusts", "gust",
            "builds", "waves", "choppy", "magazine", "settings", "compare", "vs", "versus",
            "hits", "coffee", "wet", "feed guys", "reckon", "reckons", "hanging", "quarterly",
            "contract", "regards", "ltd", "weird", "nothing fancy", "mentioned", "taken",
            "changing", "till", "prepare", "routine", "little robot", "current location",
            "dumb question", "camera feed", "feed", "watch", "underwriting", "purposes",
            "hammering", "handle", "teh", "the current location",
            "came back clean", "well see", "we will see", "lets see", "see how it goes",
            "then well see",
            "suspected", "spotted", "sighted", "noticed", "seen", "see you", "can see you", "see it",
            "murky", "someone", "saw", "flapping", "might", "bird", "birds",
            "blowing", "early", "sun", "sunshine", "visibility", "wide", "rn", "stressed",
            "knots", "currents", "seals", "seal", "lol", "scheduled", "feeding", "fed", "thin",
            "monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday",
            "january", "february", "march", "april", "june", "july", "august", "september",
            "october", "november", "december", "jan", "feb", "mar", "apr", "jun", "jul", "aug",
            "sep", "sept", "oct", "nov", "dec", "last night", "last week", "following",
            "sighting", "management", "asked", "vet", "vets", "meanwhile", "one more thing",
            "anyway", "require", "we require", "consolidated", "eh", "watching", "live feed",
            "food", "jellyfish", "bloom", "jellyfish bloom", "news",
            "came back", "buyer", "compass", "request",
            "harvest is", "harvest was", "harvest time", "harvest day", "for harvest",
            "before harvest", "the harvest",
            // Why the job is asked for: losses, alarms, boats, slang for a fouled net.
            "mortalities", "mortality", "morts", "dead fish", "alarm", "alarms", "wellboat",
            "well boat", "hairy",
            "bumped", "insurance", "claims", "boats",
        ],
        &[Context],
    ),
    // ----- Spanish, as Chilean and Argentine pilots mix it into English -----
    (
        &["revisa", "inspecciona", "chequea", "chequear"],
        &[verb(Inspect)],
    ),
    (&["busca", "buscar", "pa buscar", "para buscar"], &[weak(Detect)]),
    (&["detecta", "detectar"], &[verb(Detect)]),
    (&["toma", "tomar", "saca", "sacar", "sacale", "sácale", "tomale"], &[Take]),
    (&["ve a", "anda a", "ponte", "pasate por", "pásate por", "andate a"], &[weak(Move)]),
    (
        &["sube", "subir", "sube a la superficie", "superficie", "a la superficie"],
        &[verb(Act::Surface)],
    ),
    (&["quedate", "quédate", "quedarse"], &[verb(Hold)]),
    (&["manda", "mandas", "mandame", "envia", "envía", "enviame"], &[weak(Report)]),
    (&["después", "despues de eso", "luego de eso"], &[Conn(Conn::Then)]),
    (&["lado"], &[Side]),
    (
        &["izquierda", "la izquierda", "parte izquierda", "la parte izquierda"],
        &[Part(Part::Left)],
    ),
    (
        &["derecha", "la derecha", "parte derecha", "la parte derecha"],
        &[Part(Part::Right)],
    ),
    (&["abajo", "de abajo", "fondo", "del fondo"], &[Band(Band::Bottom)]),
    (&["arriba", "de arriba"], &[Band(Band::Top)]),
    (
        &["alrededor", "todo el contorno", "contorno", "toda la jaula", "toda la malla"],
        &[AllFaces],
    ),
    (&["cada"], &[Every]),
    (&["toma otra", "saca otra", "tomale otra"], &[Take, Image]),
    (&["cara este", "lado este"], &[Face(Face::East), Side]),
    (&["en", "cachai", "ahi", "ahí", "loco", "hace", "hacé", "mas", "más", "nomas"], &[Filler]),
    // ----- Tagalog, Indonesian and Turkish mixed into English by crews -----
    (
        &[
            "tapos", "pagkatapos", "terus", "lalu", "sudah itu", "setelah itu", "habis itu",
            "sonra",
        ],
        &[Conn(Conn::Then)],
    ),
    (
        &[
            "yung", "tayo", "natin", "dulu", "muna", "tolong", "tolong ya", "mo", "ka", "ang", "akin", "sa akin", "lang",
            "salamat", "sige", "kuya", "ate", "pare", "pak", "mbak", "hocam", "abla", "sama",
        ],
        &[Filler],
    ),
    (&["cek", "pakicheck", "pakitingnan", "tingnan", "periksa"], &[weak(Inspect)]),
    (&["cari", "hanapin"], &[weak(Detect)]),
    (&["punta", "punta ka", "pergi ke"], &[weak(Move)]),
    (
        &["pulang", "pulang ke base", "uwi", "uwi na", "eve don", "eve dön", "geri don"],
        &[verb(Return)],
    ),
    (&["lubang", "punit", "sobek", "delik", "yirtik"], &[Defect(DefectKind::Hole)]),
    (&["kerusakan", "sira", "hasar"], &[Defect(DefectKind::Any)]),
    (&["jaring", "lambat"], &[Net]),
    (&["bawah", "ilalim"], &[Band(Band::Bottom)]),
    (&["atas", "itaas"], &[Band(Band::Top)]),
    (&["kiri", "bagian kiri", "kaliwa"], &[Part(Part::Left)]),
    (&["kanan", "bagian kanan", "kanan na bahagi"], &[Part(Part::Right)]),
    (&["buong", "seluruh", "semua"], &[Whole]),
    (&["jarak dari jaring", "jarak"], &[Distance]),
    // ----- a pilot's notebook shorthand -----
    (&["zz"], &[Pattern(Pattern::Zigzag)]),
    (&["rpt"], &[verb(Report)]),
    (&["cn"], &[Filler]),
    // ----- said around the order: asking if it can, politeness, one more job -----
    (
        &[
            "are you able to", "r u able to", "are u able to", "r you able to", "able to",
            "one last thing", "last thing", "one last job", "one more job", "maam", "ma'am",
            "ye ken", "ken", "either way", "if none", "if all good",
            "as discussed", "as we discussed", "as agreed", "as we agreed", "as per our call",
            "as per the call", "on the phone", "over the phone", "based on", "based on the results",
            "well decide", "we will decide", "decide on",
            "i mixed them up", "mixed them up", "i mixed it up", "thanks for everything",
            "thank you for everything", "if that makes sense", "makes sense", "i only care about",
            "i care about", "all i care about is", "for the logbook", "for the log book",
            "last job", "see the live feed", "watch the live feed",
            "on the live feed", "caught", "congregating",
            // "we'd", "you'd" written without the apostrophe ("wed" is no "weed").
            "wed", "youd", "wed like",
        ],
        &[Filler],
    ),
    (&["cancel", "scratch"], &[Cancel]),
    (
        &["grid ref", "grid reference", "grid position", "grid point", "grid coordinates"],
        &[PointWord],
    ),
];
