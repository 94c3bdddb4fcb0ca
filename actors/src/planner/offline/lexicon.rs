//! What words mean. Each entry of `GROUPS` is a list of spellings (single words or phrases)
//! that share one or more senses; later passes read senses only, never spellings. Ambiguous
//! words get their own sense (`Surface`, `Deep`, `First`) and are resolved with their
//! neighbours in `slots`.

use std::collections::HashMap;

use aquachat_runtime::plan::{Band, DefectKind, Detail, Face, Part, Pattern};

use super::normalise::{TokKind, Token};
use super::words::GROUPS;

/// An action a verb asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Act {
    Inspect,
    Move,
    Capture,
    Detect,
    Report,
    Surface,
    Hold,
    Return,
}

impl Act {
    /// Whether `action` does what this verb asks for: an inspection moves the vehicle and
    /// takes pictures, surfacing is a move ("go up").
    pub fn comes_with(self, action: &aquachat_runtime::plan::Action) -> bool {
        use aquachat_runtime::plan::{Action, Target};
        match (self, action) {
            (Act::Inspect, Action::Inspect { .. })
            | (Act::Move, Action::MoveTo { .. } | Action::Surface | Action::Inspect { .. })
            | (Act::Capture, Action::Capture | Action::Inspect { .. })
            | (Act::Detect, Action::Detect { .. })
            | (Act::Report, Action::Report)
            | (Act::Surface, Action::Surface)
            | (Act::Hold, Action::Hold { .. }) => true,
            (Act::Return, Action::MoveTo { target }) => *target == Target::Base,
            _ => false,
        }
    }
}

/// Clause connectors: how the next clause relates to the one before.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Conn {
    /// then, after that, finally: next in order.
    Then,
    /// before that, but first: goes before what was said.
    BeforeThat,
    /// "X before Y" / "before Y, X".
    Before,
    /// "X after Y" / "after Y, X".
    After,
    /// first, to start: a sequence opener (or "before that" when it comes late).
    First,
    /// and, also, plus: a clause boundary only when a verb follows.
    And,
}

/// A region named by where it lies from the one named or worked last.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Rel {
    /// "the face opposite it": north for south, east for west.
    Opposite,
    /// "the band above it": the next band towards the surface, on the same face.
    Above,
    /// "the band below it": the next band down.
    Below,
}

/// The meaning of a word, a phrase, a number or a punctuation mark.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Sense {
    /// A verb; `weak` verbs (check, go, find) need a domain word to be in scope.
    Verb {
        act: Act,
        weak: bool,
    },
    Face(Face),
    /// "north first", "top first": the face or band to do first of those the clause names
    /// (set by `headings`, never by a spelling).
    FaceFirst(Face),
    /// "inspect the west face, same parameters": the settings of the inspection before.
    SameSettings,
    /// "for a bit", "a few minutes": a length of time no plan can take as said.
    Vague,
    BandFirst(Band),
    /// A compass corner, north or south first: north-east is (North, East).
    Corner2(Face, Face),
    /// Every side: around, whole, entire, 360.
    AllFaces,
    /// "the rest", "the other faces": every face not excluded and not yet inspected.
    Rest,
    /// "the face opposite it", "the band below it".
    Relation(Rel),
    /// "on the same pass", "during that pass": what to look for in the inspection just
    /// flown, not a new one.
    SamePass,
    /// "no closer than": the number after it is the least standoff.
    NoCloser,
    /// "here": wherever the vehicle is, which a plan cannot know ("move over here").
    Here,
    /// A band; `Band::All` is an explicit "top to bottom".
    Band(Band),
    Part(Part),
    Pattern(Pattern),
    Detail(Detail),
    Defect(DefectKind),
    /// net, mesh, netting.
    Net,
    /// cage, pen, enclosure (singular).
    Pen,
    /// cages, pens (plural: "all cages").
    PenPlural,
    /// side, face, wall.
    Side,
    /// part, section, area: names a region, no value of its own.
    Area,
    Corner,
    /// photo, picture, image.
    Image,
    /// take, grab, get (a picture).
    Take,
    /// base, home, dock.
    Base,
    /// "surface": the action, the top band, or the net itself; see `slots`.
    Surface,
    Up,
    Down,
    /// forward, turn, rotate: body-relative moves the plan cannot express.
    Relative,
    /// "as close as possible": the minimum standoff.
    Closest,
    /// "tight standoff", "close to the net": the planner's close standoff.
    Close,
    /// clean, repair, remove: work the vehicle has no tool for.
    Unsupported,
    /// "how deep", "how many": a question of fact, not a mission.
    FactQuestion,
    /// "cancel that", "never mind": drops everything said before it in the step.
    Cancel,
    /// "all at 1.5 m", "both in high detail": the settings are for every inspection.
    ToAll,
    Every,
    /// intervals, apart, spacing.
    Interval,
    /// distance, standoff, away, off, within.
    Distance,
    /// depth, below, beneath.
    Depth,
    /// "deep": a depth after a number, else the bottom band.
    Deep,
    /// "shallower than", "above", "not below": the number after it is the deepest the work
    /// may go.
    Shallower,
    /// "no more than", "at most": a depth bound beside a depth word, else nothing.
    AtMost,
    /// "at least": a floor beside a depth word ("at least 1 m below the surface"), else
    /// nothing.
    AtLeast,
    /// "the same", "likewise": refers to the clause before.
    Same,
    /// "ok", "intact": in a question ("is the net ok?"), a check for any defect.
    Okay,
    /// Structures the site model lacks (moorings, the bird net, the feed barge).
    Unmodelled,
    /// "the centre of the pen", "inside the net": where the vehicle never goes.
    InsideNet,
    /// "deeper than": the shallowest the work may go, or under a negation ("don't go deeper
    /// than") the deepest.
    Deeper,
    From,
    /// "between 2 and 4 m".
    Between,
    At,
    To,
    For,
    /// x, y, z as coordinate names.
    Axis(u8),
    /// point, coordinates, waypoint.
    PointWord,
    Ordinal(u32),
    /// all, both, every (before plural pens).
    All,
    Conn(Conn),
    /// "no wait", "actually", "I meant": what follows replaces what came before.
    Correction,
    Negation,
    Except,
    Again,
    Twice,
    /// is, are, was, been: a statement of how things are ("the kelp has been building up on
    /// the west side"), framing like filler everywhere else.
    Be,
    /// The fish, the weather, the day, the people: context a pilot hears past. Framing,
    /// except that a clause of nothing else asks for nothing ("check the weather forecast").
    Context,
    /// whole, entire, full: all of the region named, or the whole net when none is.
    Whole,
    /// "then 0 north 6 east, same depth": the depth of the point before.
    SameDepth,
    /// "snap a photo at each", "at both points": the picture is taken at every place of the
    /// run of moves just said.
    AtEach,
    /// what, how, where ...: a question.
    Question,
    Article,
    /// rov, vehicle, robot.
    Vehicle,
    /// In-domain words with no slot: aquaculture, fish, results.
    Domain,
    /// Words that carry no meaning here: please, can, you.
    Filler,
    Number(f64),
    Length(f64),
    Duration(f64),
    Comma,
    Stop,
    QuestionMark,
    Unknown,
}

impl Sense {
    /// True for senses that tie a clause to the vehicle's domain.
    pub fn is_domain(self) -> bool {
        !matches!(
            self,
            Sense::Verb { .. }
                | Sense::Take
                | Sense::Up
                | Sense::Down
                | Sense::Every
                | Sense::Interval
                | Sense::From
                | Sense::Between
                | Sense::At
                | Sense::To
                | Sense::For
                | Sense::Ordinal(_)
                | Sense::All
                | Sense::Conn(_)
                | Sense::Correction
                | Sense::AtMost
                | Sense::AtLeast
                | Sense::Okay
                | Sense::Same
                | Sense::Negation
                | Sense::Except
                | Sense::Again
                | Sense::Twice
                | Sense::Question
                | Sense::Article
                | Sense::Filler
                | Sense::Be
                | Sense::Context
                | Sense::Number(_)
                | Sense::Comma
                | Sense::Stop
                | Sense::QuestionMark
                | Sense::Unknown
                | Sense::Unsupported
                | Sense::FactQuestion
                | Sense::Cancel
                | Sense::ToAll
                | Sense::Relative
        )
    }
}

/// One meaning found in the command, over tokens `start..end`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Item {
    pub sense: Sense,
    pub start: usize,
    pub end: usize,
    /// Matched through the misspelling fallback.
    pub fuzzy: bool,
}

type Phrase = (Vec<&'static str>, &'static [Sense]);

/// The word and phrase tables, indexed once per planner.
pub(super) struct Lexicon {
    words: HashMap<&'static str, &'static [Sense]>,
    /// Phrases by first word, longest first.
    phrases: HashMap<&'static str, Vec<Phrase>>,
    /// Words long enough for the misspelling fallback, by first letter.
    fuzzy: HashMap<char, Vec<&'static str>>,
    /// Slips of short words of the work, as typed: "wset" (two letters swapped), "noth" (one
    /// dropped), "weeed" (one added); `None` where a slip could be two words.
    short_slips: HashMap<String, Option<&'static [Sense]>>,
}

/// "wset", "hlod", "bnad" for the four-letter words that name part of the work; "noth" for
/// five-letter compass and band words ("plan" is no "plant"); "weeed" for four-letter
/// defect, compass and band words.
fn short_slips(
    words: &HashMap<&'static str, &'static [Sense]>,
) -> HashMap<String, Option<&'static [Sense]>> {
    let names_work = |senses: &[Sense]| {
        senses.iter().any(|s| {
            matches!(
                s,
                Sense::Face(_)
                    | Sense::Band(_)
                    | Sense::Part(_)
                    | Sense::Verb { .. }
                    | Sense::Defect(_)
                    | Sense::Pattern(_)
                    | Sense::Base
                    | Sense::Side
                    | Sense::Area
            )
        })
    };
    let place = |senses: &[Sense]| {
        senses
            .iter()
            .any(|s| matches!(s, Sense::Face(_) | Sense::Band(_)))
    };
    let mut slips: HashMap<String, Option<&'static [Sense]>> = HashMap::new();
    let mut add = |slip: String, senses: &'static [Sense]| {
        if words.contains_key(slip.as_str()) {
            return;
        }
        let entry = slips.entry(slip).or_insert(Some(senses));
        if *entry != Some(senses) {
            *entry = None;
        }
    };
    for (&word, &senses) in words {
        let chars: Vec<char> = word.chars().collect();
        if !chars.iter().all(char::is_ascii_lowercase) {
            continue;
        }
        if chars.len() == 4 && names_work(senses) {
            for k in 0..3 {
                let mut c = chars.clone();
                c.swap(k, k + 1);
                if c != chars {
                    add(c.into_iter().collect(), senses);
                }
            }
        }
        // "esst", "hugh", "tale a photo", "go hime": a letter inside the word hit for its
        // neighbour on the keyboard (not the last: "easy" is no "east").
        // (Only words of one meaning: "hugh detail" is no top band.)
        let one_meaning = senses.iter().all(|s| {
            matches!(
                s,
                Sense::Face(_) | Sense::Verb { .. } | Sense::Base | Sense::Defect(_) | Sense::Take
            )
        });
        if chars.len() == 4 && one_meaning {
            for k in 1..3 {
                for &near in keyboard_neighbours(chars[k]) {
                    let mut c = chars.clone();
                    c[k] = near;
                    add(c.into_iter().collect(), senses);
                }
            }
        }
        if chars.len() == 5 && (place(senses) || senses.contains(&Sense::Image)) {
            for k in 0..5 {
                let mut c = chars.clone();
                c.remove(k);
                add(c.into_iter().collect(), senses);
            }
        }
        // Tablet shorthand drops vowels and doubled letters: "helx", "orbt", "rght", "nrml",
        // "stndoff", "dpth", "fce", "mddl".
        let shorthand = names_work(senses)
            || senses.iter().any(|s| {
                matches!(
                    s,
                    Sense::Detail(_)
                        | Sense::Distance
                        | Sense::Depth
                        | Sense::Interval
                        | Sense::Image
                        | Sense::Surface
                )
            });
        if chars.len() >= 4 && shorthand {
            for short in without_vowels(&chars) {
                add(short, senses);
            }
        }
        if chars.len() == 4
            && senses
                .iter()
                .any(|s| matches!(s, Sense::Defect(_) | Sense::Face(_) | Sense::Band(_)))
        {
            for k in 0..=4 {
                for extra in 'a'..='z' {
                    let mut c = chars.clone();
                    c.insert(k, extra);
                    add(c.into_iter().collect(), senses);
                }
            }
        }
    }
    slips
}

/// The keys beside a letter on a QWERTY keyboard, in its row and the rows above and below.
fn keyboard_neighbours(c: char) -> &'static [char] {
    match c {
        'q' => &['w', 'a'],
        'w' => &['q', 'e', 's', 'a'],
        'e' => &['w', 'r', 'd', 's'],
        'r' => &['e', 't', 'f', 'd'],
        't' => &['r', 'y', 'g', 'f'],
        'y' => &['t', 'u', 'h', 'g'],
        'u' => &['y', 'i', 'j', 'h'],
        'i' => &['u', 'o', 'k', 'j'],
        'o' => &['i', 'p', 'l', 'k'],
        'p' => &['o', 'l'],
        'a' => &['q', 'w', 's', 'z'],
        's' => &['a', 'd', 'w', 'e', 'z', 'x'],
        'd' => &['s', 'f', 'e', 'r', 'x', 'c'],
        'f' => &['d', 'g', 'r', 't', 'c', 'v'],
        'g' => &['f', 'h', 't', 'y', 'v', 'b'],
        'h' => &['g', 'j', 'y', 'u', 'b', 'n'],
        'j' => &['h', 'k', 'u', 'i', 'n', 'm'],
        'k' => &['j', 'l', 'i', 'o', 'm'],
        'l' => &['k', 'o', 'p'],
        'z' => &['a', 's', 'x'],
        'x' => &['z', 'c', 's', 'd'],
        'c' => &['x', 'v', 'd', 'f'],
        'v' => &['c', 'b', 'f', 'g'],
        'b' => &['v', 'n', 'g', 'h'],
        'n' => &['b', 'm', 'h', 'j'],
        'm' => &['n', 'j', 'k'],
        _ => &[],
    }
}

/// The word written with some or all of its vowels after the first letter left out, and
/// with doubled letters written once: "helix" gives "helx", "hlx"; "bottom" gives "bttm",
/// "btm". Only forms of three letters or more (two-letter forms name too many things).
fn without_vowels(chars: &[char]) -> Vec<String> {
    let vowels: Vec<usize> = (1..chars.len())
        .filter(|&k| matches!(chars[k], 'a' | 'e' | 'i' | 'o' | 'u'))
        .collect();
    if vowels.is_empty() || vowels.len() > 5 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for mask in 1u32..(1 << vowels.len()) {
        let kept: Vec<char> = (0..chars.len())
            .filter(|k| {
                vowels
                    .iter()
                    .position(|v| v == k)
                    .is_none_or(|bit| mask & (1 << bit) == 0)
            })
            .map(|k| chars[k])
            .collect();
        let mut single = kept.clone();
        single.dedup();
        for form in [kept, single] {
            if form.len() >= 3 {
                out.push(form.into_iter().collect());
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

impl Lexicon {
    pub fn new() -> Self {
        let mut words = HashMap::new();
        let mut phrases: HashMap<&'static str, Vec<Phrase>> = HashMap::new();
        let mut fuzzy: HashMap<char, Vec<&'static str>> = HashMap::new();
        for (spellings, senses) in GROUPS {
            for s in *spellings {
                if s.contains(' ') {
                    let parts: Vec<&'static str> = s.split(' ').collect();
                    if let Some(first) = parts.first() {
                        phrases.entry(*first).or_default().push((parts, *senses));
                    }
                } else {
                    // The first group that names a word wins, so order in GROUPS matters.
                    words.entry(*s).or_insert(*senses);
                    // A misspelling is never read as work to refuse ("simple" is no "sample",
                    // "keep clear" no "clean").
                    let refusable = senses.contains(&Sense::Unsupported);
                    if s.chars().count() >= 5
                        && !refusable
                        && let Some(c) = s.chars().next()
                    {
                        fuzzy.entry(c).or_default().push(*s);
                    }
                }
            }
        }
        for list in phrases.values_mut() {
            list.sort_by_key(|p| std::cmp::Reverse(p.0.len()));
        }
        let short_slips = short_slips(&words);
        Self {
            words,
            phrases,
            fuzzy,
            short_slips,
        }
    }

    /// The senses of one word: as written, as a spelling or inflection of a known word, or
    /// (for words of five letters or more) as a likely misspelling. The bool says "fuzzy".
    pub fn word(&self, w: &str) -> Option<(&'static [Sense], bool)> {
        if let Some(s) = self.words.get(w) {
            return Some((s, false));
        }
        let mut found = None;
        for_each_variant(w, |v| {
            if found.is_none()
                && let Some(s) = self.words.get(v)
            {
                found = Some(*s);
            }
        });
        // "weeed" is "weed" mistyped, not "wee" + "ed": an inflection that only makes filler
        // gives way to a slip of a word for the work.
        let slip = self.short_slips.get(w).copied().flatten();
        let filler = |s: &[Sense]| {
            s.iter()
                .all(|s| matches!(s, Sense::Filler | Sense::Context))
        };
        if let Some(s) = found
            && (slip.is_none() || !filler(s))
        {
            return Some((s, false));
        }
        self.misspelt(w).map(|s| (s, true))
    }

    fn misspelt(&self, w: &str) -> Option<&'static [Sense]> {
        let n = w.chars().count();
        if let Some(senses) = self.short_slips.get(w) {
            return *senses;
        }
        if n == 4 {
            return None;
        }
        if !(5..=20).contains(&n) {
            return None;
        }
        let first = w.chars().next()?;
        let budget = if n >= 8 { 2 } else { 1 };
        let mut best: Option<(usize, &'static str)> = None;
        for cand in self.fuzzy.get(&first)? {
            let m = cand.chars().count();
            if m.abs_diff(n) > budget {
                continue;
            }
            let d = edit_distance(w, cand);
            if d <= budget && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, cand));
            }
        }
        best.and_then(|(_, cand)| self.words.get(cand).copied())
    }

    /// Reads the tokens into items: phrases first (longest match), then words, numbers and
    /// punctuation.
    pub fn scan(&self, tokens: &[Token]) -> Vec<Item> {
        let mut items = Vec::with_capacity(tokens.len() + 4);
        let mut i = 0;
        while i < tokens.len() {
            if let Some((len, senses)) = self.phrase_at(tokens, i) {
                for s in senses {
                    items.push(Item {
                        sense: *s,
                        start: i,
                        end: i + len,
                        fuzzy: false,
                    });
                }
                i += len;
                continue;
            }
            let one = |sense| Item {
                sense,
                start: i,
                end: i + 1,
                fuzzy: false,
            };
            match &tokens[i].kind {
                TokKind::Word(w) => match self.word(w) {
                    Some((senses, fuzzy)) => {
                        for s in senses {
                            items.push(Item { fuzzy, ..one(*s) });
                        }
                    }
                    // "one after another", "one last spiral": numbers left "one" a word.
                    None if w == "one" => items.push(one(Sense::Filler)),
                    // "return_to_base", "daily_check": a machine's name of words joined by
                    // underscores, read word by word (the plan's own field names are in the
                    // lexicon whole: "standoff_m").
                    None if w.contains('_') => {
                        for part in w.split('_').filter(|p| !p.is_empty()) {
                            match self.word(part) {
                                Some((senses, fuzzy)) => {
                                    for s in senses {
                                        items.push(Item { fuzzy, ..one(*s) });
                                    }
                                }
                                None => items.push(one(Sense::Unknown)),
                            }
                        }
                    }
                    None => items.push(one(Sense::Unknown)),
                },
                // "360" as in "a 360 of the net".
                TokKind::Num(v) if (*v - 360.0).abs() < 1e-9 => items.push(one(Sense::AllFaces)),
                TokKind::Num(v) => items.push(one(Sense::Number(*v))),
                TokKind::Ordinal(n) => items.push(one(Sense::Ordinal(*n))),
                TokKind::Length(m) => items.push(one(Sense::Length(*m))),
                TokKind::Duration(s) => items.push(one(Sense::Duration(*s))),
                TokKind::Comma => items.push(one(Sense::Comma)),
                TokKind::Stop => items.push(one(Sense::Stop)),
                TokKind::Question => items.push(one(Sense::QuestionMark)),
            }
            i += 1;
        }
        items
    }

    fn phrase_at(&self, tokens: &[Token], i: usize) -> Option<(usize, &'static [Sense])> {
        let first = tokens.get(i)?.word()?;
        let candidates = self.phrases.get(first)?;
        candidates.iter().find_map(|(parts, senses)| {
            let all = parts.iter().enumerate().all(|(k, p)| {
                tokens
                    .get(i + k)
                    .and_then(Token::word)
                    .is_some_and(|w| w == *p || singular(w) == Some(p))
            });
            all.then_some((parts.len(), *senses))
        })
    }
}

fn singular(w: &str) -> Option<&str> {
    w.strip_suffix('s').filter(|s| s.len() >= 3)
}

/// Calls `f` with the spellings and inflections `w` may be a form of: American spellings of
/// British words, singulars, and stems of -ing, -ed, -ly forms.
fn for_each_variant(w: &str, mut f: impl FnMut(&str)) {
    let mut buf = String::with_capacity(w.len() + 2);
    let mut try_with = |stem: &str, suffix: &str, f: &mut dyn FnMut(&str)| {
        buf.clear();
        buf.push_str(stem);
        buf.push_str(suffix);
        f(&buf);
    };
    let swaps: [(&str, &str); 9] = [
        ("tres", "ters"),
        ("tre", "ter"),
        ("ise", "ize"),
        ("ised", "ized"),
        ("ising", "izing"),
        ("yse", "yze"),
        ("our", "or"),
        ("lled", "led"),
        ("lling", "ling"),
    ];
    for (gb, us) in swaps {
        if let Some(stem) = w.strip_suffix(gb) {
            try_with(stem, us, &mut f);
        }
    }
    if let Some(stem) = w.strip_suffix("es").filter(|s| s.len() >= 3) {
        f(stem);
    }
    if let Some(stem) = singular(w) {
        f(stem);
    }
    // "lookin", "checkin": the g dropped.
    if let Some(stem) = w.strip_suffix("in").filter(|s| s.len() >= 3) {
        try_with(stem, "ing", &mut f);
        f(stem);
    }
    for suffix in ["ing", "ed"] {
        if let Some(stem) = w.strip_suffix(suffix).filter(|s| s.len() >= 3) {
            f(stem);
            try_with(stem, "e", &mut f);
            // scanning -> scan
            let mut chars = stem.chars().rev();
            if let (Some(a), Some(b)) = (chars.next(), chars.next())
                && a == b
            {
                f(&stem[..stem.len() - a.len_utf8()]);
            }
        }
    }
    if let Some(stem) = w.strip_suffix("ly").filter(|s| s.len() >= 3) {
        f(stem);
    }
    if let Some(stem) = w.strip_suffix("ily") {
        try_with(stem, "y", &mut f);
    }
}

/// Optimal-string-alignment distance (Levenshtein with adjacent transpositions), on chars.
/// Inputs are at most 20 chars, so the fixed buffers never spill.
pub(super) fn edit_distance(a: &str, b: &str) -> usize {
    const MAX: usize = 24;
    let mut ac = ['\0'; MAX];
    let mut bc = ['\0'; MAX];
    let mut n = 0;
    for c in a.chars().take(MAX - 1) {
        ac[n] = c;
        n += 1;
    }
    let mut m = 0;
    for c in b.chars().take(MAX - 1) {
        bc[m] = c;
        m += 1;
    }
    let mut d = [[0usize; MAX]; MAX];
    for (i, row) in d.iter_mut().enumerate().take(n + 1) {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate().take(m + 1) {
        *cell = j;
    }
    for i in 1..=n {
        for j in 1..=m {
            let cost = usize::from(ac[i - 1] != bc[j - 1]);
            let mut v = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && ac[i - 1] == bc[j - 2] && ac[i - 2] == bc[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[n][m]
}

#[cfg(test)]
mod tests {
    use super::super::{normalise::tokenise, numbers::merge};
    use super::*;

    fn senses(s: &str) -> Vec<Sense> {
        let lex = Lexicon::new();
        lex.scan(&merge(tokenise(s)))
            .into_iter()
            .map(|i| i.sense)
            .collect()
    }

    #[test]
    fn spellings_and_inflections_reach_the_same_sense() {
        let lex = Lexicon::new();
        for w in [
            "inspecting",
            "inspected",
            "scanning",
            "spiralling",
            "centre",
            "summarise",
        ] {
            assert!(lex.word(w).is_some_and(|(_, fuzzy)| !fuzzy), "{w}");
        }
    }

    #[test]
    fn misspellings_of_long_words_are_caught() {
        let lex = Lexicon::new();
        let (s, fuzzy) = lex.word("inspcet").expect("inspcet");
        assert!(fuzzy);
        assert!(matches!(
            s[0],
            Sense::Verb {
                act: Act::Inspect,
                ..
            }
        ));
        assert!(lex.word("qwzzy").is_none());
        assert!(lex.word("cake").is_none());
    }

    #[test]
    fn a_key_beside_the_right_one_inside_a_short_word_is_caught() {
        let lex = Lexicon::new();
        let sense = |w: &str| lex.word(w).map(|(s, _)| s[0]);
        assert_eq!(sense("esst"), sense("east"));
        assert_eq!(sense("hime"), sense("home"));
        assert_eq!(sense("tale"), sense("take"));
        // Not the last letter, and not a word of two meanings ("high": a band, a detail).
        assert!(lex.word("easy").is_none());
        assert!(lex.word("hugh").is_none());
    }

    #[test]
    fn phrases_win_over_words() {
        assert_eq!(
            senses("back and forth"),
            vec![Sense::Pattern(Pattern::Zigzag)]
        );
        assert!(senses("take a close look").contains(&Sense::Detail(Detail::High)));
        assert_eq!(
            senses("north-east")[0],
            Sense::Corner2(Face::North, Face::East)
        );
    }

    #[test]
    fn shorthand_drops_vowels_and_doubled_letters() {
        let forms = without_vowels(&"bottom".chars().collect::<Vec<_>>());
        for f in ["bttm", "btm", "bottm", "bttom"] {
            assert!(forms.iter().any(|x| x == f), "{f}: {forms:?}");
        }
        // Two letters name too many things; the first letter always stays.
        assert!(forms.iter().all(|x| x.len() >= 3 && x.starts_with('b')));
        let lex = Lexicon::new();
        assert_eq!(
            lex.word("helx").map(|w| w.0),
            lex.word("helix").map(|w| w.0)
        );
        assert_eq!(
            lex.word("nrml").map(|w| w.0),
            lex.word("normal").map(|w| w.0)
        );
        // No work the vehicle cannot do is read into shorthand.
        assert!(
            lex.word("cln")
                .is_none_or(|(s, _)| !s.contains(&Sense::Unsupported))
        );
    }

    #[test]
    fn distance_is_osa() {
        assert_eq!(edit_distance("inspcet", "inspect"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
    }

    #[test]
    fn every_spelling_reads_as_its_own_senses() {
        // Catches entries that number merging or another phrase would swallow.
        let lex = Lexicon::new();
        let mut unreachable = Vec::new();
        for (spellings, want) in GROUPS {
            for s in *spellings {
                let got: Vec<Sense> = lex
                    .scan(&merge(tokenise(s)))
                    .into_iter()
                    .map(|i| i.sense)
                    .collect();
                if got != *want {
                    unreachable.push(format!("{s:?} reads as {got:?}"));
                }
            }
        }
        assert!(unreachable.is_empty(), "{}", unreachable.join("\n"));
    }

    #[test]
    fn every_group_is_reachable() {
        // A spelling listed in two groups is a mistake: the second would never be used.
        let mut seen = std::collections::HashSet::new();
        for (spellings, _) in GROUPS {
            for s in *spellings {
                assert!(seen.insert(*s), "`{s}` is listed twice");
            }
        }
    }
}
