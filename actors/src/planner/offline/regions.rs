//! Which regions of a net a clause names. "and" splits the region words into conjuncts that
//! each name one region, so "the north side and the bottom of the south side" is two regions,
//! not four; a conjunct missing a face borrows the next one's ("the top and bottom of the east
//! side"), and a bare face borrows the band and part before it ("the bottom of the north and
//! east sides").

use aquachat_runtime::plan::{Band, Face, Part};

use super::explain::Quoter;
use super::frame::{Frame, Slot, Span};

/// One region (face, band, part) and the words behind each key.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Choice {
    pub face: Face,
    pub band: Band,
    pub part: Part,
    pub words: [String; 3],
}

#[derive(Debug, Clone, Default)]
struct Conjunct {
    /// Faces with the part a compass corner fixes.
    faces: Vec<(Face, Option<Part>, String)>,
    bands: Vec<(Band, String)>,
    parts: Vec<(Part, String)>,
    /// Where its last face ends and its first band or part starts, in tokens.
    faces_end: usize,
    shape_start: usize,
}

impl Conjunct {
    fn is_empty(&self) -> bool {
        self.faces.is_empty() && self.bands.is_empty() && self.parts.is_empty()
    }

    fn shaped(&self) -> bool {
        !self.bands.is_empty() || !self.parts.is_empty()
    }
}

/// The part of `face` nearest the compass corner it shares with `other`, as seen facing the
/// net from outside (facing the north face, east is on the left).
pub(super) fn part_toward(face: Face, other: Face) -> Part {
    match (face, other) {
        (Face::North, Face::East)
        | (Face::East, Face::South)
        | (Face::South, Face::West)
        | (Face::West, Face::North) => Part::Left,
        _ => Part::Right,
    }
}

fn push_unique<T: PartialEq>(list: &mut Vec<(T, String)>, value: T, words: String) {
    if !list.iter().any(|(v, _)| *v == value) {
        list.push((value, words));
    }
}

/// The regions `f` names, at most `limit`. `single` keeps one region for a compass corner (a
/// place to go) instead of both faces that meet there. `depth_bands` are the bands a spoken
/// depth or depth range fell in, used where no band was named.
pub(super) fn choices(
    f: &Frame,
    q: &Quoter,
    single: bool,
    depth_bands: &[(Band, String)],
    limit: usize,
) -> Vec<Choice> {
    let conj_of = |span: Span| f.discourse.ands.iter().filter(|&&a| a < span.0).count();
    let mut conjs = vec![Conjunct::default(); f.discourse.ands.len() + 1];
    for s in &f.regions.faces {
        if let Some(c) = conjs.get_mut(conj_of(s.span))
            && !c.faces.iter().any(|x| x.0 == s.value)
        {
            c.faces.push((s.value, None, q.words(s.span)));
            c.faces_end = c.faces_end.max(s.span.1);
        }
    }
    for s in &f.regions.corners2 {
        let (a, b) = s.value;
        let w = q.words(s.span);
        if let Some(c) = conjs.get_mut(conj_of(s.span)) {
            c.faces.push((a, Some(part_toward(a, b)), w.clone()));
            if !(single || f.regions.corner) {
                c.faces.push((b, Some(part_toward(b, a)), w));
            }
        }
    }
    for s in &f.regions.bands {
        if let Some(c) = conjs.get_mut(conj_of(s.span)) {
            push_unique(&mut c.bands, s.value, q.words(s.span));
            c.shape_start = if c.shape_start == 0 {
                s.span.0
            } else {
                c.shape_start.min(s.span.0)
            };
        }
    }
    for s in &f.regions.parts {
        if let Some(c) = conjs.get_mut(conj_of(s.span)) {
            push_unique(&mut c.parts, s.value, q.words(s.span));
            c.shape_start = if c.shape_start == 0 {
                s.span.0
            } else {
                c.shape_start.min(s.span.0)
            };
        }
    }
    conjs.retain(|c| !c.is_empty());
    // "the east and west faces, top band": a band set off by a comma after the last of a
    // list of faces is every one's (not "the north side and the bottom of the south side").
    let comma_between = |a: usize, b: usize| {
        q.tokens
            .get(a..b)
            .is_some_and(|t| t.iter().any(|t| t.kind == super::normalise::TokKind::Comma))
    };
    // "the east and west faces in the bottom band": a plural says the list shares it.
    let plural_after = |end: usize| {
        q.tokens
            .get(end)
            .and_then(super::normalise::Token::word)
            .is_some_and(|w| matches!(w, "faces" | "sides" | "walls"))
    };
    for k in (1..conjs.len()).rev() {
        let trailing = conjs[k].shaped()
            && !conjs[k].faces.is_empty()
            && conjs[k].shape_start > conjs[k].faces_end
            && (comma_between(conjs[k].faces_end, conjs[k].shape_start)
                || plural_after(conjs[k].faces_end))
            && k == conjs.len() - 1;
        if trailing && !conjs[k - 1].shaped() && !conjs[k - 1].faces.is_empty() {
            conjs[k - 1].bands = conjs[k].bands.clone();
            conjs[k - 1].parts = conjs[k].parts.clone();
        }
    }
    for k in 1..conjs.len() {
        if !conjs[k].shaped() && conjs[k - 1].shaped() && !conjs[k - 1].faces.is_empty() {
            conjs[k].bands = conjs[k - 1].bands.clone();
            conjs[k].parts = conjs[k - 1].parts.clone();
        }
        // "south face, bottom band, left and right parts": the right part of the same band.
        if conjs[k].faces.is_empty() && conjs[k].bands.is_empty() && !conjs[k].parts.is_empty() {
            conjs[k].bands = conjs[k - 1].bands.clone();
        }
    }
    for k in (0..conjs.len().saturating_sub(1)).rev() {
        if conjs[k].faces.is_empty() && !conjs[k + 1].faces.is_empty() {
            conjs[k].faces = conjs[k + 1].faces.clone();
        }
    }
    // "the bottom of the east face and another at the top": the top of the east face.
    for k in 1..conjs.len() {
        if conjs[k].faces.is_empty() && conjs[k].shaped() && !conjs[k - 1].faces.is_empty() {
            conjs[k].faces = conjs[k - 1].faces.clone();
        }
    }
    if conjs.is_empty() {
        conjs.push(Conjunct::default());
    }
    let mut out = Vec::new();
    for c in conjs {
        for (face, corner_part, face_words) in faces_or_default(f, q, c.faces) {
            for (band, band_words) in bands_or_default(f, q, c.bands.clone(), depth_bands) {
                for (part, part_words) in parts_or_default(f, q, c.parts.clone()) {
                    let (part, part_words) = match corner_part {
                        Some(p) => (p, face_words.clone()),
                        None => (part, part_words),
                    };
                    let choice = Choice {
                        face,
                        band,
                        part,
                        words: [face_words.clone(), band_words.clone(), part_words],
                    };
                    let dup = out
                        .iter()
                        .any(|o: &Choice| (o.face, o.band, o.part) == (face, band, part));
                    if !dup && out.len() < limit {
                        out.push(choice);
                    }
                }
            }
        }
    }
    out
}

fn except_words(q: &Quoter, spans: Vec<Span>) -> String {
    format!("all but {}", q.words_of(&spans))
}

fn faces_or_default(
    f: &Frame,
    q: &Quoter,
    faces: Vec<(Face, Option<Part>, String)>,
) -> Vec<(Face, Option<Part>, String)> {
    if !faces.is_empty() {
        return faces;
    }
    if !f.regions.except_faces.is_empty() {
        let w = except_words(q, f.regions.except_faces.iter().map(|s| s.span).collect());
        return faces_except(&f.regions.except_faces)
            .into_iter()
            .map(|face| (face, None, w.clone()))
            .collect();
    }
    // "circle the pen", "inspect the net": the whole of what was named.
    let w = f
        .regions
        .all_faces
        .or(f.scope.net)
        .or(f.scope.cage.as_ref().map(|c| c.span))
        .map(|s| q.words(s))
        .unwrap_or_default();
    vec![(Face::All, None, w)]
}

fn faces_except(except: &[Slot<Face>]) -> Vec<Face> {
    [Face::North, Face::East, Face::South, Face::West]
        .into_iter()
        .filter(|f| !except.iter().any(|e| e.value == *f))
        .collect()
}

fn bands_or_default(
    f: &Frame,
    q: &Quoter,
    bands: Vec<(Band, String)>,
    depth_bands: &[(Band, String)],
) -> Vec<(Band, String)> {
    if let Some(all) = bands.iter().find(|b| b.0 == Band::All) {
        return vec![all.clone()];
    }
    if !bands.is_empty() {
        return bands;
    }
    if !f.regions.except_bands.is_empty() {
        let w = except_words(q, f.regions.except_bands.iter().map(|s| s.span).collect());
        return [Band::Top, Band::Middle, Band::Bottom]
            .into_iter()
            .filter(|b| !f.regions.except_bands.iter().any(|e| e.value == *b))
            .map(|b| (b, w.clone()))
            .collect();
    }
    if !depth_bands.is_empty() {
        return depth_bands.to_vec();
    }
    vec![(Band::All, String::new())]
}

fn parts_or_default(f: &Frame, q: &Quoter, parts: Vec<(Part, String)>) -> Vec<(Part, String)> {
    if !parts.is_empty() {
        return parts;
    }
    // "the east side but leave out the right part": the other two.
    if !f.regions.except_parts.is_empty() {
        let w = except_words(q, f.regions.except_parts.iter().map(|s| s.span).collect());
        return [Part::Left, Part::Center, Part::Right]
            .into_iter()
            .filter(|p| !f.regions.except_parts.iter().any(|e| e.value == *p))
            .map(|p| (p, w.clone()))
            .collect();
    }
    vec![(Part::All, String::new())]
}
