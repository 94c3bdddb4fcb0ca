//! The explanation of a draft: which words produced each slot, and how sure the planner is.

use aquachat_runtime::plan::{Action, SlotTrace};

use super::lexicon::{Item, Sense};
use super::normalise::{TokKind, Token};
use super::slots::Span;

/// An action being built and the traces of its slots (action index filled in at the end).
#[derive(Debug, Clone)]
pub(super) struct Step {
    pub action: Action,
    pub traces: Vec<(String, String, String)>,
}

impl Step {
    pub fn new(action: Action) -> Self {
        Self {
            action,
            traces: Vec::new(),
        }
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

/// Quotes the operator's words back.
#[derive(Clone, Copy)]
pub(super) struct Quoter<'a> {
    pub input: &'a str,
    pub tokens: &'a [Token],
}

impl Quoter<'_> {
    /// The input text over a token span (empty for a default).
    pub fn words(&self, span: Span) -> String {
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
        let v = match it.sense {
            Sense::Unknown => 0.0,
            _ if it.fuzzy => 0.5,
            _ => 1.0,
        };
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

/// Confidence from coverage and the guesses the planner made (each a factor below 1).
pub(super) fn confidence(coverage: f64, guesses: &[f64]) -> f64 {
    let base = 0.4 + 0.6 * coverage.clamp(0.0, 1.0);
    let c = guesses.iter().fold(base, |c, g| c * g);
    (c.clamp(0.05, 1.0) * 1000.0).round() / 1000.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn confidence_is_one_only_when_everything_was_understood() {
        assert_eq!(confidence(1.0, &[]), 1.0);
        assert!(confidence(1.0, &[0.9]) < 1.0);
        assert!(confidence(0.5, &[]) < confidence(0.9, &[]));
        assert!(confidence(0.0, &[0.1, 0.1]) >= 0.05);
    }
}
