//! The explanation of a draft: which words produced each slot, and how sure the planner is.

use std::cell::RefCell;

use aquachat_runtime::plan::{Action, SlotTrace};

use super::frame::{Frame, Span};
use super::lexicon::{Act, Item, Sense};
use super::normalise::{TokKind, Token};

/// An action being built and the traces of its slots (action index filled in at the end).
#[derive(Debug, Clone)]
pub(super) struct Step {
    pub action: Action,
    pub traces: Vec<(String, String, String)>,
    /// Flown again because the operator said so ("twice", "do it again"), or said in
    /// sequence after other work.
    pub repeat: bool,
    /// An inspection no verb of inspecting asked for: read from a question, a wish or what
    /// to look for ("Is the net damaged anywhere?", "insurance wants photos of the net").
    pub indirect: bool,
    /// How many passes the inspection was given ("twice": 2; 1 where none was said).
    pub passes: u32,
}

impl Step {
    pub fn new(action: Action) -> Self {
        Self {
            action,
            traces: Vec::new(),
            repeat: false,
            indirect: false,
            passes: 1,
        }
    }

    /// True when the operator's words set `slot` (not a default).
    pub fn said(&self, slot: &str) -> bool {
        self.traces
            .iter()
            .any(|(s, _, words)| s == slot && !words.is_empty())
    }

    /// Sets the trace of `slot`, replacing an earlier one.
    pub fn trace(&mut self, slot: &str, value: impl Into<String>, words: impl Into<String>) {
        let (value, words) = (value.into(), words.into());
        match self.traces.iter_mut().find(|t| t.0 == slot) {
            Some(t) => {
                t.1 = value;
                t.2 = words;
            }
            None => self.traces.push((slot.to_string(), value, words)),
        }
    }
}

/// Quotes the operator's words back, and keeps the spans it quoted into the plan: a word the
/// explanation quotes is a word a slot used (see [`left_over`]).
#[derive(Clone, Copy)]
pub(super) struct Quoter<'a> {
    pub input: &'a str,
    pub tokens: &'a [Token],
    pub quoted: &'a RefCell<Vec<Span>>,
}

impl Quoter<'_> {
    /// The input text over a token span (empty for a default), recorded as used.
    pub fn words(&self, span: Span) -> String {
        if span.0 < span.1 {
            self.quoted.borrow_mut().push(span);
        }
        self.text(span)
    }

    /// The input text over a token span, not recorded: for a decision about the words, not
    /// a slot made of them.
    pub fn text(&self, span: Span) -> String {
        let (a, b) = span;
        if a >= b {
            return String::new();
        }
        let (Some(first), Some(last)) = (self.tokens.get(a), self.tokens.get(b - 1)) else {
            return String::new();
        };
        self.input
            .get(first.start..last.end)
            .unwrap_or_default()
            .to_string()
    }

    /// Several spans, joined by " + ".
    pub fn words_of(&self, spans: &[Span]) -> String {
        let mut out = String::new();
        for s in spans {
            let w = self.words(*s);
            if w.is_empty() || out.contains(&w) {
                continue;
            }
            if !out.is_empty() {
                out.push_str(" + ");
            }
            out.push_str(&w);
        }
        out
    }
}

/// Turns steps into actions and their traces.
pub(super) fn finish(steps: Vec<Step>) -> (Vec<Action>, Vec<SlotTrace>) {
    let mut actions = Vec::with_capacity(steps.len());
    let mut explain = Vec::new();
    for (i, step) in steps.into_iter().enumerate() {
        for (slot, value, words) in step.traces {
            explain.push(SlotTrace {
                action: i,
                slot,
                value,
                words,
            });
        }
        actions.push(step.action);
    }
    (actions, explain)
}

/// How much of the command the lexicon accounted for: 1.0 when every word had a meaning,
/// misspellings counting half, unknown words and stray numbers nothing.
pub(super) fn coverage(tokens: &[Token], items: &[Item], stray: &[Span]) -> f64 {
    let mut score = vec![0.0f64; tokens.len()];
    for it in items {
        // An unknown word is either chatter or left over (`left_over` says which, and a left
        // over word caps the confidence); here only misspellings cost.
        let v = if it.fuzzy { 0.5 } else { 1.0 };
        for s in score.iter_mut().take(it.end).skip(it.start) {
            *s = s.max(v);
        }
    }
    for &(a, b) in stray {
        for s in score.iter_mut().take(b).skip(a) {
            *s = 0.0;
        }
    }
    let mut total = 0.0;
    let mut known = 0.0;
    for (tok, s) in tokens.iter().zip(&score) {
        if matches!(tok.kind, TokKind::Comma | TokKind::Stop | TokKind::Question) {
            continue;
        }
        total += 1.0;
        known += s;
    }
    if total == 0.0 { 0.0 } else { known / total }
}

/// Which words of the command no slot of the plan used, as token spans (neighbours joined).
///
/// A word is used when the explanation quotes it (`quoted`), when it is a verb of an action
/// the plan has, or when it is negated ("don't take pictures" is understood by not taking
/// any). Articles, filler, connectives and cue words ("at", "distance") carry no value of
/// their own and are never left over; nor are the words of an opening or closing clause that
/// made nothing and names nothing the planner knows ("Hey there,", "Thanks a bunch!"). Everything else that carries a value
/// (a face, a number, a defect, a word the lexicon does not know) and was not used is left
/// over: the planner did not understand the whole command, so it must not be sure.
pub(super) fn left_over(
    tokens: &[Token],
    items: &[Item],
    quoted: &[Span],
    frames: &[Frame],
    produced: &[bool],
    actions: &[Action],
) -> Vec<Span> {
    let mut used = vec![false; tokens.len()];
    let mark = |(a, b): Span, used: &mut Vec<bool>| {
        for u in used.iter_mut().take(b).skip(a) {
            *u = true;
        }
    };
    for &s in quoted {
        mark(s, &mut used);
    }
    let last = frames.len().saturating_sub(1);
    for (k, (f, &made)) in frames.iter().zip(produced).enumerate() {
        for n in &f.verbs.negated {
            mark(n.span, &mut used);
        }
        let quoted_here = used
            .get(f.span.0..f.span.1)
            .is_some_and(|u| u.iter().any(|&u| u));
        let names_something = items
            .iter()
            .filter(|it| it.start >= f.span.0 && it.end <= f.span.1)
            .any(|it| carries_value(it.sense) && it.sense != Sense::Unknown);
        // Greetings open a command and thanks close it; words the planner does not know in
        // the middle of one may be work it missed.
        if !made && !quoted_here && !names_something && (k == 0 || k == last) {
            mark(f.span, &mut used);
        }
    }
    let is_used = |it: &Item| (it.start..it.end).any(|t| used.get(t) == Some(&true));
    // "a lawnmower sweep": two words for one value, one of them quoted.
    let said: Vec<Sense> = items
        .iter()
        .filter(|it| is_used(it))
        .map(|it| it.sense)
        .collect();
    let mut out: Vec<Span> = Vec::new();
    for (k, it) in items.iter().enumerate() {
        if !carries_value(it.sense) || is_used(it) || said.contains(&it.sense) {
            continue;
        }
        // "don't clean it", "never mind the fouling": work or a defect negated is understood
        // by not doing it. A place negated must show as an exclusion in the plan ("skip the
        // top band"), and a number is never negated ("no, 3 m" corrects): those stay.
        let negated = negation_before(items, k, 3);
        let work = matches!(
            it.sense,
            Sense::Unsupported
                | Sense::Defect(_)
                | Sense::Pattern(_)
                | Sense::Detail(_)
                | Sense::Verb { .. }
        );
        if negated && work {
            continue;
        }
        // "Gusts to 40 knots": a number told of the weather is context too.
        let near_context = |j: Option<usize>| {
            j.and_then(|j| items.get(j))
                .is_some_and(|x| x.sense == Sense::Context)
        };
        if matches!(it.sense, Sense::Number(_) | Sense::Length(_))
            && (near_context(k.checked_sub(1)) || near_context(Some(k + 1)))
        {
            continue;
        }
        // "skip the bottom band", "every face except the north one", "not the center": a
        // place left out is understood when the plan works nowhere there.
        if negation_before(items, k, 4) && left_out(it.sense, actions) {
            continue;
        }
        if let Sense::Verb { act, .. } = it.sense
            && actions.iter().any(|a| act.comes_with(a))
        {
            continue;
        }
        // "a visual inspection", "general condition survey", "post-storm damage survey", "a
        // reference image": words the planner does not know, qualifying the work the plan
        // does, say how or why, not what.
        if it.sense == Sense::Unknown && qualifies_work(items, k, actions) {
            continue;
        }
        // "surface": the action, the top band, or the net's face (`slots::resolve_surface`).
        if it.sense == Sense::Surface
            && actions.iter().any(|a| match a {
                Action::Surface => true,
                Action::Inspect { region, .. }
                | Action::MoveTo {
                    target: aquachat_runtime::plan::Target::Region { region },
                } => region.band == aquachat_runtime::plan::Band::Top,
                _ => false,
            })
        {
            continue;
        }
        // "all the way round": the whole circumference, which an inspection of all faces is,
        // or of the faces left when some were excluded.
        // ("Everything but the bottom band on the south face": all of it, less what is
        // left out.)
        let all_but = items[k + 1..]
            .iter()
            .take(3)
            .any(|x| x.sense == Sense::Except);
        if it.sense == Sense::AllFaces
            && (all_but || actions.iter().any(all_faces) || faces(actions) >= 2)
        {
            continue;
        }
        match out.last_mut() {
            Some(last) if last.1 == it.start => last.1 = it.end,
            _ => out.push((it.start, it.end)),
        }
    }
    out
}

/// True when the unknown words from item `k` run into a word for an inspection or a picture
/// ("visual inspection", "condition survey", "damage survey", "reference image") that the
/// plan does.
fn qualifies_work(items: &[Item], k: usize, actions: &[Action]) -> bool {
    let next = items[k + 1..]
        .iter()
        .find(|x| !matches!(x.sense, Sense::Unknown | Sense::Defect(_)));
    let work = match next.map(|x| x.sense) {
        Some(Sense::Verb {
            act: act @ (Act::Inspect | Act::Capture),
            ..
        }) => act,
        Some(Sense::Image) => Act::Capture,
        _ => return false,
    };
    // Adjacent: "visual inspection", not "visual, then inspect".
    let joined = items[k..]
        .windows(2)
        .take_while(|w| !matches!(w[0].sense, Sense::Verb { .. } | Sense::Image))
        .all(|w| w[1].start == w[0].end);
    joined && actions.iter().any(|a| work.comes_with(a))
}

/// A negation or an exception among the `within` items before item `k`.
fn negation_before(items: &[Item], k: usize, within: usize) -> bool {
    items[..k]
        .iter()
        .rev()
        .take(within)
        .any(|x| matches!(x.sense, Sense::Negation | Sense::Except))
}

/// True when no inspection or move of the plan is at the face, band or part `sense` names.
fn left_out(sense: Sense, actions: &[Action]) -> bool {
    use aquachat_runtime::plan::{Band, Face, Part, Target};
    let regions = actions.iter().filter_map(|a| match a {
        Action::Inspect { region, .. }
        | Action::MoveTo {
            target: Target::Region { region },
        } => Some(region),
        _ => None,
    });
    let mut regions = regions.peekable();
    if regions.peek().is_none() {
        return false;
    }
    match sense {
        Sense::Face(f) => regions.clone().all(|r| r.face != f && r.face != Face::All),
        Sense::Band(b) => regions.clone().all(|r| r.band != b && r.band != Band::All),
        Sense::Part(p) => regions.clone().all(|r| r.part != p && r.part != Part::All),
        _ => false,
    }
}

/// How many faces the plan inspects, one by one.
fn faces(actions: &[Action]) -> usize {
    let mut seen = Vec::new();
    for a in actions {
        if let Action::Inspect { region, .. } = a
            && !seen.contains(&region.face)
        {
            seen.push(region.face);
        }
    }
    seen.len()
}

fn all_faces(action: &Action) -> bool {
    use aquachat_runtime::plan::{Face, Target};
    match action {
        Action::Inspect { region, .. }
        | Action::MoveTo {
            target: Target::Region { region },
        } => region.face == Face::All,
        _ => false,
    }
}

/// The most a plan that left a word over can be trusted.
pub(super) const LEFT_OVER_CONFIDENCE: f64 = 0.5;

/// Senses that carry a value a slot must take; the rest are framing.
pub(super) fn carries_value(sense: Sense) -> bool {
    matches!(
        sense,
        Sense::Verb { .. }
            | Sense::Face(_)
            | Sense::FaceFirst(_)
            | Sense::BandFirst(_)
            | Sense::Corner2(..)
            | Sense::AllFaces
            | Sense::Relation(_)
            | Sense::Band(_)
            | Sense::Part(_)
            | Sense::Pattern(_)
            | Sense::Detail(_)
            | Sense::Defect(_)
            | Sense::Number(_)
            | Sense::Length(_)
            | Sense::Duration(_)
            | Sense::Base
            | Sense::Axis(_)
            | Sense::Relative
            | Sense::Closest
            | Sense::Close
            | Sense::Unsupported
            | Sense::Unmodelled
            | Sense::InsideNet
            | Sense::Surface
            | Sense::Unknown
            | Sense::Vague
    )
}

/// Confidence from coverage, the guesses the planner made (each a factor below 1) and the
/// words it left over: one left-over word puts it below any sensible threshold (0.5), each
/// further one lower still.
pub(super) fn confidence(coverage: f64, guesses: &[f64], left_over: usize) -> f64 {
    let base = 0.4 + 0.6 * coverage.clamp(0.0, 1.0);
    // As sure as the least sure guess: a long command makes more guesses, each no weaker.
    let mut c = guesses.iter().fold(base, |c, g| c.min(base * g));
    if left_over > 0 {
        c = c.min(LEFT_OVER_CONFIDENCE) * 0.8f64.powi(left_over as i32 - 1);
    }
    (c.clamp(0.05, 1.0) * 1000.0).round() / 1000.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn confidence_is_one_only_when_everything_was_understood() {
        assert_eq!(confidence(1.0, &[], 0), 1.0);
        assert!(confidence(1.0, &[0.9], 0) < 1.0);
        assert!(confidence(0.5, &[], 0) < confidence(0.9, &[], 0));
        assert!(confidence(0.0, &[0.1, 0.1], 0) >= 0.05);
        assert!(confidence(1.0, &[], 1) <= LEFT_OVER_CONFIDENCE);
        assert!(confidence(1.0, &[], 2) < confidence(1.0, &[], 1));
    }
}
