//! Clauses that lean on the clause after them. "Is there any weed on the north face? Check it
//! in high detail": the question says where and what, the order says how; a pilot flies one
//! inspection, not the question's and then the order's of the whole net. "The kelp has been
//! building up on the west side, can you have a look at the west face top band": the
//! statement says what to look for. A statement no order leans on is context ("the salmon
//! were jumping a lot", "visibility is about 4 m today"): a pilot hears past it.

use aquachat_runtime::plan::DefectKind;

use super::clauses::Lead;
use super::frame::{CageRef, Frame, Slot, Span};
use super::lexicon::Act;
use super::normalise::{TokKind, Token};

/// The frames to compose, with each question or statement folded into the order that
/// answers it, and the spans of statements that were only context.
pub(super) struct Folded {
    pub frames: Vec<Frame>,
    pub context: Vec<Span>,
}

/// Folds questions and statements about the net into the orders after them.
pub(super) fn fold(frames: Vec<Frame>) -> Folded {
    // (A question about the net asks for work too: "is the east face showing any tears?";
    // and so does a place and what to look for, said with no verb: "Next up: south face for
    // fouling".)
    let orders = frames.iter().any(|f| {
        !f.discourse.statement
            && (!f.verbs.acts.is_empty()
                || (f.discourse.asks && (f.has_region() || !f.manner.defects.is_empty()))
                || (f.has_region() && (!f.manner.defects.is_empty() || f.has_inspect_slots())))
    });
    let mut out: Vec<Frame> = Vec::with_capacity(frames.len());
    let mut context = Vec::new();
    // "go back and check if it's still there": back to the place the look takes the vehicle
    // to, not to the base (none is named). Dropped first, so that what was told before it
    // leans on the look.
    let backs: Vec<bool> = (0..frames.len())
        .map(|k| {
            frames
                .get(k + 1)
                .is_some_and(|next| back_to_look(&frames[k], next))
        })
        .collect();
    let frames: Vec<Frame> = frames
        .into_iter()
        .zip(backs)
        .filter_map(|(f, back)| {
            if back {
                context.push(f.span);
                None
            } else {
                Some(f)
            }
        })
        .collect();
    let mut frames = frames.into_iter().peekable();
    while let Some(f) = frames.next() {
        // "... the north and south faces for holes? North first.": the order of the work
        // before.
        if let (Some(first), Some(last)) = (&f.regions.first, out.last_mut())
            && f.verbs.acts.is_empty()
            && !f.has_region()
            && last.regions.first.is_none()
        {
            last.regions.first = Some(first.clone());
            continue;
        }
        // "is there weed on the south face? top band mainly.": the band narrows the order
        // before.
        let narrows = f.verbs.acts.is_empty()
            && f.manner.defects.is_empty()
            && !f.discourse.said_then
            && f.regions.faces.is_empty()
            && (!f.regions.bands.is_empty() || !f.regions.parts.is_empty())
            && !f.has_inspect_slots()
            && f.verbs.image.is_none();
        if let Some(last) = out.last_mut().filter(|l| {
            narrows
                && !l.regions.faces.is_empty()
                && l.regions.bands.is_empty()
                && l.regions.parts.is_empty()
                && l.verbs.looks()
        }) {
            last.regions.bands = f.regions.bands.clone();
            last.regions.parts = f.regions.parts.clone();
            continue;
        }
        // "Skip the north face this time; inspect the other faces", "skip W, do the rest":
        // what is left out, said before the work it is left out of.
        if only_exclusions(&f)
            && let Some(next) = frames.peek_mut()
            && (next.regions.all_faces.is_some() || !next.has_region())
            && (next.verbs.looks() || next.manner.pattern.is_some())
        {
            next.regions.exclude_as(&f.regions, true);
            if next.regions.all_faces.is_none() {
                next.regions.all_faces = f.regions.except_faces.first().map(|s| s.span);
            }
            context.push(f.span);
            continue;
        }
        // "inspect the north face. Skip the centre.": what is left out of the work just
        // said (not a face of its own: "the north face. Not the south face." names none of
        // it).
        if only_exclusions(&f)
            && f.regions.except_faces.is_empty()
            && frames
                .peek()
                .is_none_or(|next| !next.verbs.looks() && !next.has_region())
            && let Some(last) = out.last_mut()
            && (last.verbs.looks() || last.manner.pattern.is_some())
            && last.has_region()
            && !last.discourse.statement
        {
            last.regions.exclude_as(&f.regions, false);
            context.push(f.span);
            continue;
        }
        // "inspect the west face, parte izquierda... the left part, look for roturas": the
        // place said again (in other words) is the order's, not a new one.
        if let Some(last) = out.last()
            && restates_place(last, &f)
        {
            context.push(f.span);
            continue;
        }
        // "The new pen we ordered (cage-3) has arrived. Could you inspect it for holes?": the
        // pen told of is the one the next order works on (and is checked against the site).
        if f.discourse.statement
            && let Some(cage) = &f.scope.cage
            && matches!(cage.value, CageRef::Id(_) | CageRef::Number(_))
            && let Some(next) = frames.peek_mut()
            && next.scope.cage.is_none()
            && next.verbs.looks()
            && !next.discourse.statement
        {
            next.scope.cage = Some(cage.clone());
        }
        // "At 2 m depth, inspect the south face for growth": the depth of the work after it.
        if let Some(next) = frames.peek_mut()
            && depth_then_work(&f, next)
        {
            next.quantities.depth = f.quantities.depth.clone();
            context.push(f.span);
            continue;
        }
        // "Orbit the pen at 4 m standoff and inspect the top band": how to fly it, then
        // where, is one inspection.
        if let Some(next) = frames.peek_mut()
            && manner_then_place(&f, next)
        {
            fill_settings(next, &f);
            if next.manner.defects.is_empty() {
                next.manner.defects = f.manner.defects.clone();
            }
            context.push(f.span);
            continue;
        }
        let leans = frames.peek().is_some_and(|next| {
            ((asks_about_net(&f) || (orders && f.discourse.statement)) && answers(&f, next))
                || place_then_work(&f, next)
                || wanted_then_order(&f, next)
                || report_then_order(&f, next)
        });
        match frames.next_if(|_| leans) {
            // What the order took is quoted where it is used; the rest was said around it.
            Some(order) => {
                context.push(f.span);
                out.push(fold_into(&f, order));
            }
            // "Is the south face OK? Had a report of a rip.": what to look for, said after the
            // order.
            None if f.discourse.statement
                && !f.manner.defects.is_empty()
                && out.last().is_some_and(looks_for_anything) =>
            {
                if let Some(last) = out.last_mut() {
                    last.manner.defects = f.manner.defects.clone();
                }
                context.push(f.span);
            }
            None if orders && f.discourse.statement => context.push(f.span),
            // "what time is the feed boat coming in?": a question of what someone else is
            // doing (the only questions `is_statement` takes for tellings) is never work.
            None if f.discourse.statement && f.discourse.question => context.push(f.span),
            // "Is 10 minutes too much? Just hold for 5 minutes then.", "What's the difference
            // between helix and zigzag? Let's just do a spiral": a question about the system,
            // asked on the way to the order; the order says what to do.
            None if orders && side_question(&f) => context.push(f.span),
            // "what does detect do? ok just detect defects on the west face": what a word
            // means, asked on the way to the order.
            None if orders && f.discourse.asks_meaning => context.push(f.span),
            None => out.push(f),
        }
    }
    Folded {
        frames: out,
        context,
    }
}

/// A question that asks for no work: no verb of its own (not "... and send me the report?",
/// the end of a polite request), not about the net's state ("any holes on the east face?"),
/// and naming no place.
fn side_question(f: &Frame) -> bool {
    f.discourse.asks
        && f.verbs.acts.is_empty()
        && !f.verbs.take
        && f.verbs.image.is_none()
        && !asks_about_net(f)
        && f.manner.defects.is_empty()
        && !f.has_region()
        && f.scope.cage.is_none()
        && f.verbs.unsupported.is_none()
        // Nothing of the order's either ("..., maybe with a spiral?", "... and then home?",
        // "... then do it again but high detail this time?").
        && !f.has_inspect_slots()
        && f.manner.pattern.is_none()
        && f.quantities.depth.is_none()
        && f.quantities.duration.is_none()
        && !f.quantities.names_point()
        && f.scope.base.is_none()
        && !f.discourse.again
        && !f.discourse.same
        && f.discourse.passes.is_none()
}

/// An order that takes a picture ("take a photo there", "snap one"), not the spacing of an
/// inspection's ("photos every 0.5 m").
fn pictures(order: &Frame) -> bool {
    let takes = (order.verbs.take && order.verbs.image.is_some())
        || order.verbs.acts.iter().any(|a| a.value == Act::Capture);
    takes && order.quantities.every.is_none()
}

/// A clause that only leaves places out ("skip the north face", "not the top band").
fn only_exclusions(f: &Frame) -> bool {
    let r = &f.regions;
    let excludes =
        !r.except_faces.is_empty() || !r.except_bands.is_empty() || !r.except_parts.is_empty();
    excludes
        && r.faces.is_empty()
        && r.bands.is_empty()
        && r.parts.is_empty()
        && r.all_faces.is_none()
        && r.corners2.is_empty()
        && f.verbs.acts.is_empty()
        && !f.has_inspect_slots()
        && f.manner.defects.is_empty()
        && !f.quantities.names_point()
}

/// An order to look at the net for no defect in particular ("is it OK?", "check the east
/// face").
fn looks_for_anything(order: &Frame) -> bool {
    let any = |d: &Slot<DefectKind>| d.value == DefectKind::Any;
    (order.verbs.looks() && order.manner.defects.iter().all(any))
        || (order.discourse.question && order.manner.defects.iter().any(any))
}

/// "Is there weed on the north face?", "Are there tears near the top?": a question that
/// asks to look, and nothing else.
fn asks_about_net(question: &Frame) -> bool {
    let only_looks = question
        .verbs
        .acts
        .iter()
        .all(|a| matches!(a.value, Act::Inspect | Act::Detect));
    question.discourse.asks
        && only_looks
        && (question.has_region() || !question.manner.defects.is_empty())
}

/// True when `order` inspects what `said` was about: it names no place of its own ("check
/// it"), or the same faces.
fn answers(said: &Frame, order: &Frame) -> bool {
    // "Spiral it at 2 metres": a pattern said as the verb inspects too; "what does the east
    // centre look like? Take a photo there": a picture answers it.
    // ("lights seen near the west face. Take a photo there": a picture where it was seen.)
    let answers_with_picture = (said.discourse.asks || said.discourse.statement)
        && said
            .manner
            .defects
            .iter()
            .all(|d| d.value == DefectKind::Any)
        && said.has_region()
        && pictures(order)
        && !order.has_region();
    let inspects = order.manner.pattern.is_some() || order.verbs.looks() || answers_with_picture;
    let faces = |f: &Frame| {
        let mut v: Vec<_> = f.regions.faces.iter().map(|s| s.value).collect();
        v.sort_by_key(|face| face.as_str());
        v
    };
    // "Is there weed on the bottom band? Check the west and then the south face": the
    // question names the band, the order the faces.
    let bands_only = said.regions.faces.is_empty() && !said.regions.bands.is_empty();
    // "Lars mentioned barnacle growth on the south face. Have a look down there (bottom
    // band)": the order names the band, the statement the face.
    let face_said_before = !said.regions.faces.is_empty()
        && order.regions.faces.is_empty()
        && order.regions.all_faces.is_none()
        && order.regions.except_faces.is_empty();
    // "Hay mucho fouling en la malla? Check the west face, bottom band": the question names
    // no place; the order says where.
    let nowhere = !said.has_region();
    let complements = (bands_only && order.regions.bands.is_empty()) || face_said_before || nowhere;
    let same_place = !order.has_region() || faces(order) == faces(said) || complements;
    !order.discourse.statement && inspects && same_place && order.scope.cage.is_none()
}

/// "go back and check ...": a return alone, naming no base, then in the same sentence a look.
fn back_to_look(back: &Frame, next: &Frame) -> bool {
    !back.verbs.acts.is_empty()
        && back.verbs.acts.iter().all(|a| a.value == Act::Return)
        && back.scope.base.is_none()
        && !back.has_region()
        && !back.quantities.names_point()
        && next.verbs.looks()
        && next.discourse.lead == Some(Lead::Soft)
        && !next.discourse.new_sentence
}

/// A depth said alone, then the inspection it is for, which names no depth or band.
fn depth_then_work(depth: &Frame, next: &Frame) -> bool {
    let only_depth = depth.quantities.depth.is_some()
        && depth.verbs.acts.is_empty()
        && !depth.has_region()
        && !depth.has_inspect_slots()
        && depth.manner.defects.is_empty()
        && depth.verbs.image.is_none()
        && !depth.quantities.names_point()
        && depth.quantities.duration.is_none()
        && depth.discourse.unknown.is_empty()
        && !depth.discourse.statement;
    only_depth
        && next.verbs.looks()
        && next.quantities.depth.is_none()
        && next.regions.bands.is_empty()
        && !next.discourse.said_then
}

/// True when `f` says nothing but a part, band or face the inspection `last` already has.
fn restates_place(last: &Frame, f: &Frame) -> bool {
    fn within<T: PartialEq>(said: &[Slot<T>], had: &[Slot<T>]) -> bool {
        said.iter().all(|s| had.iter().any(|h| h.value == s.value))
    }
    let (r, l) = (&f.regions, &last.regions);
    last.verbs.looks()
        && !last.discourse.statement
        && f.verbs.acts.is_empty()
        && f.has_region()
        && !f.has_inspect_slots()
        && f.manner.defects.is_empty()
        && f.verbs.image.is_none()
        && f.discourse.unknown.is_empty()
        && !f.discourse.said_then
        && r.all_faces.is_none()
        && r.except_faces.is_empty()
        && r.except_bands.is_empty()
        && r.except_parts.is_empty()
        && r.corners2.is_empty()
        && r.relation.is_none()
        && within(&r.faces, &l.faces)
        && within(&r.bands, &l.bands)
        && within(&r.parts, &l.parts)
}

/// "Orbit the pen at 4 m and inspect the top band", "do a lawnmower at 2 m and inspect the
/// east face": a way to fly said with no place (or only the pen), then, in the same sentence,
/// the place to inspect with no way of its own.
fn manner_then_place(how: &Frame, next: &Frame) -> bool {
    // (Not "all four faces, circling, break, check the east face": a way said after a
    // comma is the work's before it.)
    let only_how = how.manner.pattern.is_some()
        && how.discourse.lead != Some(Lead::Soft)
        && !how.has_region()
        && how
            .verbs
            .acts
            .iter()
            .all(|a| matches!(a.value, Act::Inspect | Act::Detect))
        && !how.discourse.statement
        && !how.discourse.question
        && how.verbs.image.is_none()
        && !how.verbs.take
        && how.scope.cage.is_none()
        && !how.quantities.names_point();
    let place = next.verbs.looks()
        && next.has_region()
        && next.manner.pattern.is_none()
        && !next.has_inspect_slots()
        && next.discourse.lead == Some(Lead::Soft)
        && !next.discourse.said_then
        && !next.discourse.new_sentence
        && !next.discourse.statement;
    only_how && place
}

/// "Right part of the west face, top band: go there and hold 15 seconds", "South face middle
/// band, hold 2 min, photo", "north wall, left, low band, close look": a place said alone,
/// then what to do there.
fn place_then_work(place: &Frame, next: &Frame) -> bool {
    // Not "grab the loose rope near the east side", "scrub the north face": work of its own.
    let asks_nothing_else = place.verbs.unsupported.is_none()
        && place.scope.unmodelled.is_none()
        && place.scope.inside.is_none()
        && place.regions.relative.is_none()
        && place.verbs.fact.is_none()
        && !place.verbs.take
        && place.verbs.negated.is_empty()
        && place.discourse.unknown.is_empty();
    let only_place = place.verbs.acts.is_empty()
        && asks_nothing_else
        && (place.has_region() || place.quantities.names_point())
        && place.manner.defects.is_empty()
        && !place.has_inspect_slots()
        && place.verbs.image.is_none()
        && !place.discourse.statement;
    // "E fc top L, photo": a bare picture is work there too.
    // (Not "then the right part, and another photo": the place is the work before, again.)
    let picture =
        next.verbs.acts.is_empty() && next.verbs.image.is_some() && !place.discourse.said_then;
    let acts_there = picture
        || !next.verbs.acts.is_empty()
            && next.verbs.acts.iter().all(|a| match a.value {
                Act::Move | Act::Hold | Act::Capture => true,
                // Not "do the top band, then the bottom band, fouling check on each": there
                // the place is the work before, done again.
                Act::Inspect | Act::Detect => !place.discourse.said_then,
                _ => false,
            });
    // ("the top part of the net ..., can you check it for fouling all the way round": round
    // the band said first.)
    let round_only = next.regions.all_faces.is_some()
        && next.regions.faces.is_empty()
        && next.regions.bands.is_empty()
        && next.regions.parts.is_empty()
        && place.regions.faces.is_empty()
        && !place.regions.bands.is_empty();
    only_place
        && acts_there
        && (!next.has_region() || round_only)
        && !next.quantities.names_point()
        && next.scope.base.is_none()
}

/// "I need evidence of biofouling levels on the north face - please inspect it with photos
/// every metre": what is wanted, where, with no verb; then the order that does it, naming no
/// place of its own. Or "I'd like to rule out net damage. Could you inspect the south face
/// for holes?": what is wanted, nowhere in particular, then the order that says where.
fn wanted_then_order(wanted: &Frame, order: &Frame) -> bool {
    // One of them says where.
    // ("maybe kelp on east net. look top part and tell me": the order names only the band.)
    let one_place = wanted.has_region() != order.has_region()
        || (!wanted.regions.faces.is_empty()
            && order.regions.faces.is_empty()
            && order.regions.all_faces.is_none()
            && order.regions.except_faces.is_empty());
    // (Not "spiral the north face ...": the pattern is the verb; nor "redo the west face at
    // 1 m": the work again.)
    wanted.verbs.acts.is_empty()
        && one_place
        && !wanted.manner.defects.is_empty()
        && wanted.manner.pattern.is_none()
        && !wanted.has_inspect_slots()
        && !wanted.discourse.again
        && !wanted.discourse.statement
        && !wanted.discourse.question
        && wanted.verbs.image.is_none()
        && wanted.verbs.unsupported.is_none()
        && order.verbs.looks()
        && order.scope.cage.is_none()
        && !order.discourse.again
        && !order.quantities.names_point()
}

/// "Send me a report on the east face; inspect it first": the report of a place, then the
/// work there, naming no place of its own.
fn report_then_order(report: &Frame, order: &Frame) -> bool {
    !report.verbs.acts.is_empty()
        && report.verbs.acts.iter().all(|a| a.value == Act::Report)
        && report.has_region()
        && order.verbs.looks()
        && !order.has_region()
        && order.scope.cage.is_none()
        && !order.discourse.again
}

fn fold_into(said: &Frame, order: Frame) -> Frame {
    let mut out = order;
    // (The report said with it is asked for too; `compose` puts it after the work.)
    for a in said.verbs.acts.iter().filter(|a| a.value == Act::Report) {
        if !out.verbs.acts.iter().any(|x| x.value == Act::Report) {
            out.verbs.acts.push(a.clone());
        }
    }
    // "Position 2 m outside the north face: 4.5 north, 0 east, 2.5 deep. Hold 2 min there":
    // the point is the place; the face only says where it is.
    if said.quantities.names_point() && !out.has_region() && !out.quantities.names_point() {
        out.quantities.point = said.quantities.point.clone();
        out.quantities.from_pen_centre = said.quantities.from_pen_centre;
        out.quantities.from_base = said.quantities.from_base;
        out.quantities.same_depth = said.quantities.same_depth;
        if out.quantities.depth.is_none() {
            out.quantities.depth = said.quantities.depth.clone();
        }
        out.scope.domain = true;
        return out;
    }
    if out.regions.bands.is_empty() && out.has_region() && said.regions.faces.is_empty() {
        out.regions.bands = said.regions.bands.clone();
    }
    if out.has_region()
        && out.regions.faces.is_empty()
        && out.regions.all_faces.is_none()
        && out.regions.except_faces.is_empty()
    {
        out.regions.faces = said.regions.faces.clone();
    }
    if !out.has_region() {
        out.regions = said.regions.clone();
        if out.quantities.depth.is_none() {
            out.quantities.depth = said.quantities.depth.clone();
        }
    }
    // (A picture answers how a place looks; it looks for nothing in it.)
    let only_pictures = pictures(&out) && !out.verbs.looks();
    if out.manner.defects.is_empty() && !only_pictures {
        out.manner.defects = said.manner.defects.clone();
    }
    // "Any chance you could check the west face from 20 feet? Looking for tears.": how to
    // look, said in the question.
    let (m, q) = (&said.manner, &said.quantities);
    out.manner.pattern = out.manner.pattern.take().or_else(|| m.pattern.clone());
    out.manner.detail = out.manner.detail.take().or_else(|| m.detail.clone());
    let o = &mut out.quantities;
    o.standoff = o.standoff.take().or_else(|| q.standoff.clone());
    o.every = o.every.take().or_else(|| q.every.clone());
    o.closest = o.closest.or(q.closest);
    o.close = o.close.or(q.close);
    out.scope.domain = true;
    out
}

/// "the north face and then the south face, lawnmower, 3 m", "the south face for holes, then
/// the west face for holes, 2 m, high detail": settings set off by a comma after the last of
/// a run of inspections said in one sentence are for every one of the run that gave none of
/// its own ("the north face at 1 m, then the south face, 3 m off" keeps the 1 m).
pub(super) fn share_trailing_settings(frames: &mut [Frame], tokens: &[Token]) {
    let has = |a: usize, b: usize, kinds: &[TokKind]| {
        tokens
            .get(a..b)
            .is_some_and(|ts| ts.iter().any(|t| kinds.contains(&t.kind)))
    };
    let stop_in = |a: usize, b: usize| has(a, b, &[TokKind::Stop, TokKind::Question]);
    for k in 1..frames.len() {
        let f = &frames[k];
        let settings = settings_starts(f);
        if settings.is_empty() {
            continue;
        }
        let first_setting = settings.iter().copied().min().unwrap_or(0);
        // The frame whose inspection the settings follow: this one, when its region comes
        // first and a comma sets the settings off, or the one before, when the settings
        // stand alone ("..., then the south face, lawnmower, 3 m").
        // "..., then west face zigzag at 2 m, both high detail": settings for all the run,
        // said so, after the last one's own.
        let for_all = |end: usize| {
            settings.iter().any(|&s| {
                s >= end
                    && (end..s).any(|t| {
                        tokens.get(t).map(|t| &t.kind) == Some(&TokKind::Comma)
                            && matches!(
                                tokens.get(t + 1).and_then(Token::word),
                                Some("both" | "each" | "all")
                            )
                    })
            })
        };
        let last = match f.regions.end() {
            Some(end) if first_setting >= end && has(end, first_setting, &[TokKind::Comma]) => k,
            Some(end) if for_all(end) => k,
            None if f.verbs.acts.is_empty()
                && !f.discourse.said_then
                && !stop_in(frames[k - 1].span.1, f.span.0) =>
            {
                k - 1
            }
            _ => continue,
        };
        if !frames[last].discourse.said_then || !frames[last].has_region() {
            continue;
        }
        let donor = frames[k].clone();
        let mut j = last;
        while j > 0 {
            let (before, after) = (frames[j - 1].span.1, frames[j].span.0);
            let chained = frames[j].discourse.said_then && !stop_in(before, after);
            let prev = &mut frames[j - 1];
            let inspects = prev.has_region()
                && !prev.discourse.statement
                && !prev.discourse.question
                && (prev.verbs.looks() || prev.verbs.acts.is_empty());
            if !chained || !inspects {
                break;
            }
            fill_settings(prev, &donor);
            j -= 1;
        }
    }
}

/// Gives `to` the settings of `from` it has none of.
fn fill_settings(to: &mut Frame, from: &Frame) {
    let (m, q) = (&mut to.manner, &mut to.quantities);
    m.pattern = m.pattern.take().or_else(|| from.manner.pattern.clone());
    m.detail = m.detail.take().or_else(|| from.manner.detail.clone());
    let own_standoff = q.standoff.is_some()
        || q.closest.is_some()
        || q.close.is_some()
        || q.loose.iter().any(|(_, after_to)| !after_to);
    if !own_standoff {
        let from = &from.quantities;
        q.standoff = from.standoff.clone();
        q.closest = from.closest;
        q.close = from.close;
        q.loose
            .extend(from.loose.iter().filter(|(_, after_to)| !after_to).cloned());
    }
    q.every = q.every.take().or_else(|| from.quantities.every.clone());
}

/// Where each setting of how to inspect was said, in tokens.
fn settings_starts(f: &Frame) -> Vec<usize> {
    let (m, q) = (&f.manner, &f.quantities);
    [
        m.pattern.as_ref().map(|s| s.span.0),
        m.detail.as_ref().map(|s| s.span.0),
        q.standoff.as_ref().map(|s| s.span.0),
        q.every.as_ref().map(|s| s.span.0),
        q.closest.map(|s| s.0),
        q.close.map(|s| s.0),
    ]
    .into_iter()
    .flatten()
    .chain(
        q.loose
            .iter()
            .filter(|(_, after_to)| !after_to)
            .map(|(s, _)| s.span.0),
    )
    .collect()
}
