//! Orders given in fragments, a sentence each: "west. bottom. weed. 2 m off.", "south. top.
//! left. inspect. high detail. now.", "Correction: not north, east face. East face, top band,
//! left part." Each fragment names one part of one order (a place, a setting, what to look
//! for, the bare verb); a pilot hears one order, not one inspection a sentence. A fragment
//! that names another face or band than the run so far starts a new order ("north face.
//! south face." are two).

use super::frame::{Frame, Slot};
use super::lexicon::Act;

/// Tokens (punctuation too) a fragment may span: longer sentences are orders of their own.
const MAX_FRAGMENT_TOKENS: usize = 12;

/// The frames, with each run of two or more fragments joined into one.
pub(super) fn join(frames: Vec<Frame>) -> Vec<Frame> {
    let mut out: Vec<Frame> = Vec::with_capacity(frames.len());
    // Whether the last frame of `out` is a fragment (or a run of them) that may take more.
    let mut open = false;
    let n = frames.len();
    let starts: Vec<bool> = frames
        .iter()
        .enumerate()
        .map(|(k, f)| k == 0 || f.discourse.new_sentence)
        .collect();
    for (k, f) in frames.into_iter().enumerate() {
        // A fragment is a sentence of its own: it opens one and the next frame opens another
        // (not "inspect the whole net, helix, 2 m standoff", split at its commas).
        let whole_sentence = starts[k] && (k + 1 == n || starts[k + 1]);
        let fragment = whole_sentence && is_fragment(&f);
        // (A run names a place: "standoff 1.2 m. detect fouling." after an inspection are
        // that inspection's, not an order of their own.)
        let places = |run: &Frame| run.has_region() || f.has_region() || pause(run, &f);
        match out.last_mut() {
            Some(run) if open && fragment && places(run) && !conflicts(run, &f) => absorb(run, f),
            Some(run) if whole_sentence && narrows(run, &f) => absorb(run, f),
            _ => {
                open = fragment;
                out.push(f);
            }
        }
    }
    out
}

/// One part of an order, said alone: a place, a setting, what to look for, or the bare verb.
fn is_fragment(f: &Frame) -> bool {
    let short = f.span.1.saturating_sub(f.span.0) <= MAX_FRAGMENT_TOKENS;
    let d = &f.discourse;
    let plain = !d.statement
        && !d.question
        && !d.again
        && !d.same
        && d.passes.is_none()
        && d.unknown.is_empty()
        && f.verbs.unsupported.is_none()
        && f.verbs.fact.is_none()
        && f.verbs.image.is_none()
        && !f.verbs.take
        && f.scope.unmodelled.is_none()
        && f.scope.inside.is_none()
        && f.scope.base.is_none()
        && f.regions.relative.is_none()
        && !f.quantities.names_point();
    // "hold. 30 seconds.": the verb of a pause and its length, said apart (not "Stay above
    // 20 m.": a limit on the work).
    let q = &f.quantities;
    let bare_hold = f.verbs.acts.len() == 1
        && f.verbs.acts[0].value == Act::Hold
        && q.duration.is_none()
        && q.max_depth.is_none()
        && q.min_depth.is_none()
        && q.depth.is_none()
        && !f.has_inspect_slots()
        && !f.has_region();
    let only_time = f.verbs.acts.is_empty()
        && f.quantities.duration.is_some()
        && !f.has_region()
        && !f.has_inspect_slots();
    // "inspect.": the verb alone; an order with its own place is whole already.
    let bare_look = !f.verbs.acts.is_empty()
        && f.verbs
            .acts
            .iter()
            .all(|a| matches!(a.value, Act::Inspect | Act::Detect))
        && !f.has_region()
        && !f.has_inspect_slots()
        && f.quantities.duration.is_none();
    let says_part = f.verbs.acts.is_empty()
        && f.quantities.duration.is_none()
        && (f.has_region() || f.has_inspect_slots() || !f.manner.defects.is_empty());
    short && plain && (bare_look || says_part || bare_hold || only_time)
}

/// "any kelp on the bag? bottom section", "there's a rip on the east side? maybe the
/// bottom?": a place said alone after a question or a telling of a defect says where that
/// defect is (the question or telling is then folded into the order it leans on, or heard as
/// one, by `references`).
/// So does a face said alone after an order that named a band or part but no face
/// ("Could you inspect the middle part? Of the north face I mean, the center bit.").
fn narrows(told: &Frame, place: &Frame) -> bool {
    let asks = (told.discourse.question || told.discourse.statement)
        && !told.manner.defects.is_empty()
        && told.verbs.acts.is_empty();
    let r = &told.regions;
    let faceless_order = told.verbs.looks()
        && !told.discourse.statement
        && (!r.bands.is_empty() || !r.parts.is_empty())
        && r.faces.is_empty()
        && r.all_faces.is_none()
        && r.corners2.is_empty()
        && r.except_faces.is_empty()
        && !place.regions.faces.is_empty();
    let d = &place.discourse;
    let only_place = place.span.1.saturating_sub(place.span.0) <= MAX_FRAGMENT_TOKENS
        && place.has_region()
        && place.verbs.acts.is_empty()
        && !place.has_inspect_slots()
        && place.manner.defects.is_empty()
        && place.quantities.duration.is_none()
        && !place.quantities.names_point()
        && d.unknown.is_empty()
        && !d.statement
        && place.scope.base.is_none()
        && place.regions.relative.is_none();
    (asks || faceless_order) && only_place && !conflicts(told, place)
}

/// "hold." then "30 seconds.": a pause and how long.
fn pause(run: &Frame, next: &Frame) -> bool {
    let holds = |f: &Frame| f.verbs.acts.iter().any(|a| a.value == Act::Hold);
    (holds(run) && next.quantities.duration.is_some())
        || (run.quantities.duration.is_some() && holds(next))
}

/// True when `next` names another face, band or part than the run: a new order.
fn conflicts(run: &Frame, next: &Frame) -> bool {
    fn differ<T: PartialEq>(a: &[Slot<T>], b: &[Slot<T>]) -> bool {
        !a.is_empty() && !b.is_empty() && !b.iter().all(|x| a.iter().any(|y| y.value == x.value))
    }
    let (r, n) = (&run.regions, &next.regions);
    differ(&r.faces, &n.faces)
        || differ(&r.bands, &n.bands)
        || differ(&r.parts, &n.parts)
        || (run.verbs.looks() && next.verbs.looks())
        || (run.quantities.duration.is_some() && next.quantities.duration.is_some())
        || (pause(run, next) && (run.has_region() || next.has_region()))
        || (run.manner.pattern.is_some() && next.manner.pattern.is_some())
        || (run.quantities.standoff.is_some() && next.quantities.standoff.is_some())
}

/// Joins `next` into `run`: what it names is added, what both name stays once.
fn absorb(run: &mut Frame, next: Frame) {
    fn add<T: PartialEq>(to: &mut Vec<Slot<T>>, from: Vec<Slot<T>>) {
        for s in from {
            if !to.iter().any(|x| x.value == s.value) {
                to.push(s);
            }
        }
    }
    run.span.1 = next.span.1;
    let (r, n) = (&mut run.regions, next.regions);
    add(&mut r.faces, n.faces);
    add(&mut r.bands, n.bands);
    add(&mut r.parts, n.parts);
    add(&mut r.except_faces, n.except_faces);
    add(&mut r.except_bands, n.except_bands);
    add(&mut r.except_parts, n.except_parts);
    add(&mut r.corners2, n.corners2);
    r.all_faces = r.all_faces.or(n.all_faces);
    r.region_noun |= n.region_noun;
    let (m, nm) = (&mut run.manner, next.manner);
    m.pattern = m.pattern.take().or(nm.pattern);
    m.detail = m.detail.take().or(nm.detail);
    add(&mut m.defects, nm.defects);
    add(&mut m.except_defects, nm.except_defects);
    let (q, nq) = (&mut run.quantities, next.quantities);
    q.standoff = q.standoff.take().or(nq.standoff);
    q.closest = q.closest.or(nq.closest);
    q.close = q.close.or(nq.close);
    q.every = q.every.take().or(nq.every);
    q.depth = q.depth.take().or(nq.depth);
    q.max_depth = q.max_depth.take().or(nq.max_depth);
    q.min_depth = q.min_depth.take().or(nq.min_depth);
    q.loose.extend(nq.loose);
    q.duration = q.duration.take().or(nq.duration);
    let v = &mut run.verbs;
    for a in next.verbs.acts {
        if !v.acts.iter().any(|x| x.value == a.value) {
            v.acts.push(a);
        }
    }
    v.weak_only &= next.verbs.weak_only || v.acts.is_empty();
    v.negated.extend(next.verbs.negated);
    let (d, nd) = (&mut run.discourse, next.discourse);
    d.context.extend(nd.context);
    d.stray_numbers.extend(nd.stray_numbers);
    d.fuzzy += nd.fuzzy;
    run.scope.domain |= next.scope.domain;
    run.scope.net = run.scope.net.or(next.scope.net);
}

#[cfg(test)]
mod tests {
    use aquachat_runtime::plan::{Band, Face};

    use super::*;

    fn place(face: Option<Face>, band: Option<Band>, at: usize) -> Frame {
        let mut f = Frame {
            span: (at, at + 2),
            ..Frame::default()
        };
        f.discourse.new_sentence = true;
        if let Some(face) = face {
            f.regions.faces.push(Slot {
                value: face,
                span: (at, at + 1),
            });
        }
        if let Some(band) = band {
            f.regions.bands.push(Slot {
                value: band,
                span: (at, at + 1),
            });
        }
        f
    }

    #[test]
    fn fragments_of_one_order_join_and_another_face_starts_a_new_one() {
        let joined = join(vec![
            place(Some(Face::West), None, 0),
            place(None, Some(Band::Bottom), 2),
        ]);
        assert_eq!(joined.len(), 1);
        assert_eq!(joined[0].regions.faces.len(), 1);
        assert_eq!(joined[0].regions.bands.len(), 1);
        let apart = join(vec![
            place(Some(Face::North), None, 0),
            place(Some(Face::South), None, 2),
        ]);
        assert_eq!(apart.len(), 2);
        // The same face said again, with more, refines the order.
        let refined = join(vec![
            place(Some(Face::East), None, 0),
            place(Some(Face::East), Some(Band::Top), 2),
        ]);
        assert_eq!(refined.len(), 1);
    }
}
