//! What one clause says, as `slots` reads it: the frame that `compose` turns into steps.
//!
//! A frame is split by what its parts are about, so that a fix knows where it goes: the
//! [`Verbs`] (what to do), the [`Regions`] of the net with what was excluded, the
//! [`Manner`] of an inspection (pattern, detail, defects), the [`Quantities`] (lengths,
//! depths, times, a point), the [`Scope`] (which pen, the base, structures the site lacks),
//! and the [`Discourse`] (how the clause stands to the others, and the words nothing used).
//! Every value keeps the token span it came from, for `plan --explain`.

use aquachat_runtime::plan::{Band, DefectKind, Detail, Face, Part, Pattern};

use super::clauses::Lead;
use super::lexicon::{Act, Item, Rel};

/// Token range `start..end` that produced a value.
pub(super) type Span = (usize, usize);

/// A value and the words it came from.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Slot<T> {
    pub value: T,
    pub span: Span,
}

pub(super) fn slot<T>(value: T, it: &Item) -> Slot<T> {
    Slot {
        value,
        span: (it.start, it.end),
    }
}

/// A cage as the operator named it; `grounding` turns it into a pen id.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum CageRef {
    /// A pen id found verbatim.
    Id(String),
    /// "cage 2", "pen three".
    Number(f64),
    /// "the second cage".
    Ordinal(u32),
    /// "all cages", "both pens".
    All,
}

/// A number whose unit was assumed rather than said ("standoff 3").
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Measure {
    pub value: f64,
    /// No unit was said: metres or seconds were assumed from the cue word.
    pub guessed: bool,
}

/// Everything one clause says.
#[derive(Debug, Clone, Default)]
pub(super) struct Frame {
    /// The tokens of the whole clause.
    pub span: Span,
    pub verbs: Verbs,
    pub regions: Regions,
    pub manner: Manner,
    pub quantities: Quantities,
    pub scope: Scope,
    pub discourse: Discourse,
}

/// What the clause asks the vehicle to do.
#[derive(Debug, Clone, Default)]
pub(super) struct Verbs {
    /// The verbs, in the order said.
    pub acts: Vec<Slot<Act>>,
    /// Every verb was a weak one (check, go, find): the place or the object decides the work.
    pub weak_only: bool,
    /// Verbs under a negation ("don't take pictures").
    pub negated: Vec<Slot<Act>>,
    /// "take", "get", "grab": a picture is wanted if one is named.
    pub take: bool,
    /// A picture was named (photo, image, snapshot).
    pub image: Option<Span>,
    /// The picture was named as one known already ("the images"), not asked for.
    pub image_named_before: bool,
    /// How many pictures ("three photos").
    pub count: Option<Slot<u32>>,
    /// Work the vehicle has no tool for ("cut the net", "clean the net").
    pub unsupported: Option<Span>,
    /// A question of fact ("how deep is the net?"), not an order.
    pub fact: Option<Span>,
}

/// A face or a band said to come first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum First {
    Face(Face),
    Band(Band),
}

/// The parts of the net named, and those excluded from it.
#[derive(Debug, Clone, Default)]
pub(super) struct Regions {
    pub faces: Vec<Slot<Face>>,
    /// Two faces that name a corner between them ("the north-east corner").
    pub corners2: Vec<Slot<(Face, Face)>>,
    /// "all faces", "all the way around", "a 360".
    pub all_faces: Option<Span>,
    /// "the rest", "the other faces": of `all_faces`, those the command has not yet
    /// inspected.
    pub rest: Option<Span>,
    /// "the northeast face": a face the net does not have (it has four).
    pub no_such_face: Option<Span>,
    /// "the face opposite it", "the band below it": where the region lies from the last one
    /// (`compose` turns it into a face or a band).
    pub relation: Option<Slot<Rel>>,
    /// "everything except the north face", "not the west side".
    pub except_faces: Vec<Slot<Face>>,
    pub bands: Vec<Slot<Band>>,
    /// "skip the top and bottom bands": the bands left are the complement.
    pub except_bands: Vec<Slot<Band>>,
    pub parts: Vec<Slot<Part>>,
    pub except_parts: Vec<Slot<Part>>,
    /// "corner" was said.
    pub corner: bool,
    /// side, part, section: a region was named even if no slot came of it.
    pub region_noun: bool,
    /// "north first", "top first": which of the regions named comes first.
    pub first: Option<Slot<First>>,
    /// A place relative to the vehicle ("to your left", "starboard", "the other side"):
    /// the planner does not know where the vehicle will be, so it is refused.
    pub relative: Option<Span>,
}

/// How to inspect, and what to look for.
#[derive(Debug, Clone, Default)]
pub(super) struct Manner {
    pub pattern: Option<Slot<Pattern>>,
    /// The pattern a negation ruled out ("don't use a spiral"); `pattern` holds the other.
    pub not_pattern: Option<Pattern>,
    pub detail: Option<Slot<Detail>>,
    pub defects: Vec<Slot<DefectKind>>,
    /// Defects said under a negation or an exception ("not fouling, just holes").
    pub except_defects: Vec<Slot<DefectKind>>,
}

/// Lengths, depths, times and a point, each with the role its cue words gave it.
#[derive(Debug, Clone, Default)]
pub(super) struct Quantities {
    /// Distance from the net ("at 2 m", "3 m off the net").
    pub standoff: Option<Slot<Measure>>,
    /// "as close as you can": the site's minimum standoff.
    pub closest: Option<Span>,
    /// "no closer than 1 m": the least standoff the work may fly at.
    pub no_closer: Option<Slot<Measure>>,
    /// "tight standoff", "close to the net": the configured close standoff.
    pub close: Option<Span>,
    /// A depth to work or move at ("at 4 m depth", "dive to 3 m").
    pub depth: Option<Slot<Measure>>,
    /// "between 2 and 4 m deep", "from 1 to 3 m depth": the depths to work at (low, high).
    pub depth_range: Option<Slot<(f64, f64)>>,
    /// "stay above 3 m", "don't go deeper than 3 m": the deepest the work may go.
    pub max_depth: Option<Slot<Measure>>,
    /// "deeper than 2 m": the shallowest it may go.
    pub min_depth: Option<Slot<Measure>>,
    /// Distance between pictures while inspecting ("a photo every 2 m").
    pub every: Option<Slot<Measure>>,
    /// "every 5 seconds": a time interval the plan cannot express.
    pub time_every: Option<Span>,
    /// How long to hold ("hold for 30 s").
    pub duration: Option<Slot<Measure>>,
    /// Lengths with no cue; `after_to` when "to" came right before ("go to 5 m").
    pub loose: Vec<(Slot<Measure>, bool)>,
    /// "go up", "ascend": towards the surface.
    pub up: bool,
    /// "go down", "descend".
    pub down: bool,
    /// A point's north, east and depth ("north 5, east 0, depth 2").
    pub point: [Option<Slot<f64>>; 3],
    /// "6 m north of the pen centre": the point's north and east are from the pen's centre,
    /// and an axis not said is the centre's.
    pub from_pen_centre: Option<Span>,
    /// "waypoint", "position": a place to go was named.
    pub place_word: Option<Span>,
    /// "5 m north of the base": the point's north and east are from the base.
    pub from_base: Option<Span>,
    /// "same depth": the point's depth is the last point's.
    pub same_depth: Option<Span>,
}

/// Where the work is, beyond the net's regions.
#[derive(Debug, Clone, Default)]
pub(super) struct Scope {
    pub cage: Option<Slot<CageRef>>,
    /// net, cage, pen named.
    pub net: Option<Span>,
    /// A structure the site model lacks ("the mooring lines").
    pub unmodelled: Option<Span>,
    /// "the centre of the pen": inside the net.
    pub inside: Option<Span>,
    /// The base: home, dock, launch point.
    pub base: Option<Span>,
    /// "at base", "at the base": where something is done, not where to go.
    pub at_base: bool,
    /// Some word tied the clause to nets and vehicles.
    pub domain: bool,
}

/// How the clause stands to the rest of the command, and what it left unread.
#[derive(Debug, Clone, Default)]
pub(super) struct Discourse {
    /// What opened the clause (a sequence word, a correction, an aside).
    pub lead: Option<Lead>,
    /// "then", "after that" opened the clause.
    pub said_then: bool,
    /// The clause opens a sentence (after the command's first).
    pub new_sentence: bool,
    pub question: bool,
    /// A question wanting an answer ("any holes?"), not a polite request ("can you ...?").
    pub asks: bool,
    /// A statement of how things are ("the kelp has been building up on the west side",
    /// "visibility is about 4 m"): a subject, then is/are/was/been; no order.
    pub statement: bool,
    /// "again", "once more": the work before is done again.
    pub again: bool,
    /// "do the same on the west side", "the same face": what this clause leaves out comes
    /// from the one before.
    pub same: bool,
    /// "the bottom band of it", "its top band", "that face": the words that point back to
    /// the face named or moved to before.
    pub of_it: Option<Span>,
    /// "vegetation check on the same pass": look in the last inspection's imagery.
    pub same_pass: Option<Span>,
    /// "here": where the vehicle is now.
    pub here: Option<Span>,
    /// The clause asks "what ...?" ("what did you find?").
    pub asks_what: bool,
    /// The clause asks what a word of the work means or does ("what does detect do?", "how
    /// does the spiral work?"): a question about the planner, not an order.
    pub asks_meaning: bool,
    /// "snap a photo at each": a picture after every move of the run just said.
    pub at_each: Option<Span>,
    /// "same parameters": the last inspection flies as the one before it did.
    pub same_settings: Option<Span>,
    /// "twice", "three times": how many passes, and the words that said so.
    pub passes: Option<Slot<u32>>,
    /// "twice more", "two more times": the passes come after the one already said.
    pub more: bool,
    /// "all at 1.5 m", "both at high detail": the clause's settings from this token on are
    /// for every inspection so far ("helix at 1.5 m each": from the clause's start).
    pub to_all: Option<usize>,
    /// Token positions of the "and"s inside the clause: they separate region conjuncts.
    pub ands: Vec<usize>,
    /// Words the lexicon does not know.
    pub unknown: Vec<Span>,
    /// Words of context: the fish, the weather, the day.
    pub context: Vec<Span>,
    /// Numbers no slot took.
    pub stray_numbers: Vec<Span>,
    /// Words matched only through the misspelling fallback.
    pub fuzzy: usize,
}

impl Discourse {
    /// How many times the clause's work is done: once unless it said otherwise.
    pub fn passes(&self) -> u32 {
        self.passes.as_ref().map_or(1, |p| p.value.max(1))
    }
}

impl Verbs {
    /// An act that looks at the net: to inspect it, or to look for defects.
    pub fn looks(&self) -> bool {
        self.acts
            .iter()
            .any(|a| matches!(a.value, Act::Inspect | Act::Detect))
    }
}

impl Regions {
    /// The spans of the words naming a face, band or part, or all the way round.
    fn spans(&self) -> impl Iterator<Item = Span> + '_ {
        self.faces
            .iter()
            .map(|s| s.span)
            .chain(self.bands.iter().map(|s| s.span))
            .chain(self.parts.iter().map(|s| s.span))
            .chain(self.all_faces)
    }

    /// Where the first word naming a region was said, in tokens.
    pub fn start(&self) -> Option<usize> {
        self.spans().map(|s| s.0).min()
    }

    /// Where the last word naming a region ends, in tokens.
    pub fn end(&self) -> Option<usize> {
        self.spans().map(|s| s.1).max()
    }

    /// Takes what `other` leaves out: its excluded bands and parts, and its faces when
    /// `faces` is set.
    pub fn exclude_as(&mut self, other: &Regions, faces: bool) {
        if faces {
            self.except_faces.extend(other.except_faces.iter().cloned());
        }
        self.except_bands.extend(other.except_bands.iter().cloned());
        self.except_parts.extend(other.except_parts.iter().cloned());
    }
}

impl Quantities {
    /// True when a point was named: a coordinate, or a place measured from the pen centre.
    pub fn names_point(&self) -> bool {
        self.point.iter().any(Option::is_some)
            || self.from_pen_centre.is_some()
            || self.from_base.is_some()
    }
}

impl Frame {
    /// True when the frame names any part of a net.
    pub fn has_region(&self) -> bool {
        let r = &self.regions;
        !r.faces.is_empty()
            || !r.corners2.is_empty()
            || r.all_faces.is_some()
            || !r.bands.is_empty()
            || !r.parts.is_empty()
            || !r.except_faces.is_empty()
            || !r.except_bands.is_empty()
            || !r.except_parts.is_empty()
            || r.relation.is_some()
    }

    /// True when the frame sets how to inspect.
    pub fn has_inspect_slots(&self) -> bool {
        let q = &self.quantities;
        self.manner.pattern.is_some()
            || self.manner.detail.is_some()
            || q.standoff.is_some()
            || q.closest.is_some()
            || q.close.is_some()
            || q.every.is_some()
            || q.no_closer.is_some()
            || q.loose.iter().any(|(_, after_to)| !after_to)
    }
}
