//! Clauses that lean on the clause after them. "Is there any weed on the north face? Check it
//! in high detail": the question says where and what, the order says how; a pilot flies one
//! inspection, not the question's and then the order's of the whole net.

use super::frame::Frame;
use super::lexicon::Act;

/// Folds each question about the net into the order that answers it.
pub(super) fn fold_questions(frames: Vec<Frame>) -> Vec<Frame> {
    let mut out: Vec<Frame> = Vec::with_capacity(frames.len());
    let mut frames = frames.into_iter().peekable();
    while let Some(f) = frames.next() {
        let answered = frames.peek().is_some_and(|next| answers(&f, next));
        match (answered, frames.next_if(|_| answered)) {
            (true, Some(order)) => out.push(fold(&f, order)),
            _ => out.push(f),
        }
    }
    out
}

/// True when `order` inspects what `question` asked about: it names no place of its own
/// ("check it"), or the same faces.
fn answers(question: &Frame, order: &Frame) -> bool {
    // "Is there ...?", "Are there tears ...?" ask to look, and nothing else.
    let only_looks = question
        .verbs
        .acts
        .iter()
        .all(|a| matches!(a.value, Act::Inspect | Act::Detect));
    let asks_about_net = question.discourse.asks
        && only_looks
        && (question.has_region() || !question.manner.defects.is_empty());
    let inspects = order
        .verbs
        .acts
        .iter()
        .any(|a| matches!(a.value, Act::Inspect | Act::Detect));
    let faces = |f: &Frame| {
        let mut v: Vec<_> = f.regions.faces.iter().map(|s| s.value).collect();
        v.sort_by_key(|face| face.as_str());
        v
    };
    let same_place = !order.has_region() || faces(order) == faces(question);
    asks_about_net && inspects && same_place && order.scope.cage.is_none()
}

fn fold(question: &Frame, order: Frame) -> Frame {
    let mut out = order;
    if !out.has_region() {
        out.regions = question.regions.clone();
    }
    if out.manner.defects.is_empty() {
        out.manner.defects = question.manner.defects.clone();
    }
    out.scope.domain = true;
    out
}
