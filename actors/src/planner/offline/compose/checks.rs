//! The composer's special cases, one named check each, with the utterance it is for. Each
//! reads a frame (and what the composer knows of the clauses before it) and says whether the
//! case holds; `compose` decides what to do about it.

use aquachat_runtime::plan::Part;

use super::super::clauses::Lead;
use super::super::frame::Frame;
use super::super::lexicon::Act;
use super::super::normalise::{TokKind, Token};

/// "stay 5 feet off the net and lawnmower the south face": the clause after a pending
/// modifier inspects (a pattern used as a verb inspects too).
pub(super) fn inspects(f: &Frame) -> bool {
    f.verbs.looks()
        || (f.verbs.acts.is_empty() && f.manner.pattern.is_some() && f.manner.not_pattern.is_none())
}

/// "At 3 m, scan the net", "stay 2 m off the net and scan it": how-to words waiting for
/// the inspection that follows (a "stay" that keeps a distance is no pause). Not "Circle the
/// pen at 4 metres, then ...": a pattern flown round the pen is an inspection of its own.
pub(super) fn modifier_only(f: &Frame, after_inspection: bool) -> bool {
    let keeps_distance = f.verbs.acts.iter().all(|a| a.value == Act::Hold)
        && f.quantities.standoff.is_some()
        && f.quantities.duration.is_none();
    let flies_the_pen =
        f.manner.pattern.is_some() && (f.scope.cage.is_some() || f.scope.net.is_some());
    (f.verbs.acts.is_empty() || keeps_distance)
        && !flies_the_pen
        && f.verbs.image.is_none()
        && !f.has_region()
        && f.manner.defects.is_empty()
        && f.has_inspect_slots()
        && !after_inspection
}

/// Some word tied the clause to the net, a pen or a point.
pub(super) fn in_scope(f: &Frame) -> bool {
    // ("Up, then home": up alone is the way to the surface.)
    let bare_up = f.quantities.up && f.span.1.saturating_sub(f.span.0) <= 2 && !f.has_region();
    f.scope.domain || f.scope.cage.is_some() || f.quantities.names_point() || bare_up
}

/// "Sorry to bother you, can you ...": a verbless opening is a pleasantry, not a task.
pub(super) fn preamble(f: &Frame) -> bool {
    f.discourse.lead == Some(Lead::Start) && f.verbs.acts.is_empty() && f.verbs.negated.is_empty()
}

/// "Thanks for the last dive. Now ...": thanks, whatever verb it names. `text` is the
/// clause as written.
pub(super) fn thanks(f: &Frame, text: &str) -> bool {
    let opening = text.trim_start().to_lowercase();
    f.discourse.lead == Some(Lead::Start)
        && (opening.starts_with("thanks for")
            || opening.starts_with("thank you for")
            || (opening.starts_with("thank") && f.verbs.acts.is_empty()))
}

/// "Right, plan for this morning: ...": "right" alone opening a command is no part.
pub(super) fn opening_right(f: &Frame, tokens: &[Token]) -> bool {
    f.discourse.lead == Some(Lead::Start)
        && f.verbs.acts.is_empty()
        && tokens.get(f.span.0).and_then(Token::word) == Some("right")
        && matches!(
            tokens.get(f.span.0 + 1).map(|t| &t.kind),
            Some(TokKind::Comma | TokKind::Stop)
        )
        && f.verbs.negated.is_empty()
        && !f.regions.parts.is_empty()
        && f.regions.parts.iter().all(|p| p.value == Part::Right)
        && f.regions.relative.is_none()
        && f.regions.faces.is_empty()
        && f.regions.bands.is_empty()
        && f.regions.all_faces.is_none()
        && f.scope.net.is_none()
        && f.scope.cage.is_none()
        && f.manner.defects.is_empty()
        && !f.has_inspect_slots()
}

/// "just surface and come home. long night.", "check the weather forecast", "..., then bake
/// a cake": words the planner does not know, or only context, and nothing of the net.
pub(super) fn off_topic(f: &Frame) -> bool {
    let context_only = !f.discourse.context.is_empty() && f.verbs.weak_only;
    !in_scope(f)
        && (!f.discourse.unknown.is_empty() || context_only)
        && (f.verbs.weak_only || f.discourse.unknown.len() >= 2)
}

/// "the top band of the east face, then the middle band", "..., then the right part": the
/// same face. A pattern said as the verb makes a new inspection of its own ("orbit the top
/// band"), one said after the place does not ("and the bottom band in a spiral"); after a
/// hold or a move there is no side to keep.
pub(super) fn shape_only(f: &Frame, prev_act: Option<Act>) -> bool {
    let pattern_after_place = f
        .manner
        .pattern
        .as_ref()
        .is_none_or(|p| f.regions.start().is_some_and(|start| start < p.span.0));
    f.verbs.acts.is_empty()
        && pattern_after_place
        && matches!(prev_act, Some(Act::Inspect | Act::Capture | Act::Detect))
        && (!f.regions.bands.is_empty() || !f.regions.parts.is_empty())
        && f.regions.faces.is_empty()
        && f.regions.corners2.is_empty()
        && f.regions.all_faces.is_none()
        && f.scope.cage.is_none()
        && f.scope.base.is_none()
}

/// "check the north face for holes, then the east": the same work on another place (not
/// "after that, take a photo of the east face": a picture is work of its own).
pub(super) fn place_only(f: &Frame, prev_act: Option<Act>) -> bool {
    f.verbs.acts.is_empty()
        && f.verbs.image.is_none()
        && !f.verbs.take
        && f.discourse.said_then
        && f.has_region()
        && !f.has_inspect_slots()
        && f.manner.defects.is_empty()
        && matches!(prev_act, Some(Act::Inspect | Act::Detect))
        && f.scope.cage.is_none()
        && f.scope.base.is_none()
        && f.quantities.point.iter().all(Option::is_none)
}

/// "then at 1.5 m in high detail": settings for the inspections just planned, said as a
/// step of their own.
pub(super) fn then_settings(f: &Frame, after_inspection: bool) -> bool {
    f.discourse.said_then
        && f.verbs.acts.is_empty()
        && !f.has_region()
        && f.has_inspect_slots()
        && after_inspection
}

/// "1) pen 2) top band east face 3) report": a step of nothing but the pen.
pub(super) fn pen_only(f: &Frame) -> bool {
    f.scope.net.is_some()
        && f.verbs.acts.is_empty()
        && f.verbs.negated.is_empty()
        && !f.has_region()
        && !f.has_inspect_slots()
        && f.manner.defects.is_empty()
        && f.verbs.image.is_none()
        && f.discourse.unknown.is_empty()
        && f.discourse.context.is_empty()
        && !f.discourse.question
        && f.span.1 - f.span.0 <= 3
}

/// "Btm band. all round.": all the way round, said of an inspection already all round.
pub(super) fn restates_all_round(f: &Frame) -> bool {
    f.regions.all_faces.is_some()
        && f.verbs.acts.is_empty()
        && f.regions.faces.is_empty()
        && f.regions.bands.is_empty()
        && f.regions.parts.is_empty()
        && f.regions.corners2.is_empty()
        && !f.has_inspect_slots()
        && f.manner.defects.is_empty()
        && f.scope.cage.is_none()
}

/// "there's a hole on the south side, can you check?": a bare "check" after an inspection
/// asks for that one, not a second of the whole net.
pub(super) fn bare_check(f: &Frame, acts: &[Act]) -> bool {
    acts == [Act::Inspect]
        && !f.has_region()
        && !f.has_inspect_slots()
        && f.manner.defects.is_empty()
        && f.scope.cage.is_none()
        && f.scope.net.is_none()
        && !f.discourse.again
}

/// "inspect the west face, right part, close look": a look that only says how closely is
/// the inspection just asked for, not a second one of the whole net.
pub(super) fn only_how(f: &Frame, acts: &[Act]) -> bool {
    acts == [Act::Inspect]
        && !f.has_region()
        && f.scope.cage.is_none()
        && f.scope.net.is_none()
        && f.manner.defects.is_empty()
        && f.manner.detail.as_ref().is_some_and(|d| {
            f.verbs
                .acts
                .iter()
                .any(|a| a.value == Act::Inspect && a.span == d.span)
        })
}
