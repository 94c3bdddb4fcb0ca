//! Self-corrections: "inspect the north, no wait, the south side", "use the spiral, no
//! actually the lawnmower", "the east side, sorry, I meant west". What follows a correction
//! replaces what came before it of the same kind: those earlier words are dropped, and the two
//! halves read as one clause.

use super::lexicon::{Act, Conn, Item, Sense};
use super::normalise::Token;

/// The kinds of value a correction replaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Face,
    Band,
    Part,
    Pattern,
    Detail,
    Measure,
    /// "hold 5 minutes, actually make it 2".
    Duration,
    Defect,
    Verb,
    /// A place to go: "cage 1, no, go home".
    Place,
}

fn kind(s: Sense) -> Option<Kind> {
    Some(match s {
        Sense::Face(_) | Sense::Corner2(..) | Sense::AllFaces | Sense::Whole => Kind::Face,
        Sense::Band(_) | Sense::Deep => Kind::Band,
        Sense::Part(_) => Kind::Part,
        Sense::Pattern(_) => Kind::Pattern,
        Sense::Detail(_) => Kind::Detail,
        // "three times, no wait, twice": a count is a number too.
        Sense::Length(_) | Sense::Number(_) | Sense::Twice => Kind::Measure,
        Sense::Duration(_) => Kind::Duration,
        Sense::Defect(_) => Kind::Defect,
        Sense::Verb { .. } => Kind::Verb,
        Sense::Base | Sense::Pen | Sense::PenPlural => Kind::Place,
        // "surface" as the end of a dive: "surface, actually no, just hold".
        Sense::Surface => Kind::Verb,
        _ => return None,
    })
}

/// Where a step ends for a correction: a new sentence or a sequence word.
fn ends_step(s: Sense) -> bool {
    matches!(
        s,
        Sense::Stop | Sense::QuestionMark | Sense::Conn(Conn::Then | Conn::BeforeThat)
    )
}

/// A verb of looking at the net: to inspect it, or to look for defects.
fn looks(s: Sense) -> bool {
    matches!(
        s,
        Sense::Verb {
            act: Act::Inspect | Act::Detect,
            ..
        }
    )
}

fn is_punct(s: Sense) -> bool {
    matches!(s, Sense::Comma | Sense::Stop)
}

/// A correction that only says new places, patterns, details or defects ("Actually make it
/// the bottom band"), none of whose kinds the last step of the sentence before has: each new
/// value takes the place of the last of its kind earlier in that sentence, where it was said,
/// so that it goes to the step it corrects. False (nothing changed) when that is not so.
fn restate_in_place(
    items: &mut [Item],
    m: usize,
    after_end: usize,
    last_step: usize,
    end_before: usize,
) -> bool {
    let placed = |s: Sense| {
        matches!(
            kind(s),
            Some(
                Kind::Face | Kind::Band | Kind::Part | Kind::Pattern | Kind::Detail | Kind::Defect
            )
        )
    };
    let new: Vec<usize> = (m + 1..after_end)
        .filter(|&j| kind(items[j].sense).is_some())
        .collect();
    if new.is_empty() || !new.iter().all(|&j| placed(items[j].sense)) {
        return false;
    }
    let kinds: Vec<Option<Kind>> = new.iter().map(|&j| kind(items[j].sense)).collect();
    if (last_step..end_before).any(|i| kinds.contains(&kind(items[i].sense))) {
        return false;
    }
    let sentence = (0..end_before)
        .rev()
        .find(|&j| matches!(items[j].sense, Sense::Stop | Sense::QuestionMark))
        .map_or(0, |j| j + 1);
    let targets: Vec<Option<usize>> = new
        .iter()
        .map(|&j| {
            (sentence..last_step)
                .rev()
                .find(|&i| kind(items[i].sense) == kind(items[j].sense))
        })
        .collect();
    if targets.iter().any(Option::is_none) {
        return false;
    }
    for (&j, target) in new.iter().zip(targets) {
        if let Some(i) = target {
            items[i] = items[j];
            items[j].sense = Sense::Filler;
        }
    }
    for it in &mut items[m..after_end] {
        if !matches!(it.sense, Sense::Stop | Sense::QuestionMark) {
            it.sense = Sense::Filler;
        }
    }
    true
}

/// A bare "no" between commas, or before a new value: "north, no, the south side".
fn bare_no(items: &[Item], tokens: &[Token], i: usize) -> bool {
    let it = &items[i];
    let is_no = it.sense == Sense::Negation
        && it.end == it.start + 1
        && tokens.get(it.start).and_then(Token::word) == Some("no");
    let after_punct = i > 0 && is_punct(items[i - 1].sense);
    let before_value = items.get(i + 1).is_some_and(|n| {
        // "inspect the net, no fouling checks", "no report", "no lawnmower please" negate;
        // they correct nothing.
        matches!(n.sense, Sense::Comma | Sense::Article)
            || kind(n.sense)
                .is_some_and(|k| !matches!(k, Kind::Defect | Kind::Verb | Kind::Pattern))
    });
    is_no && after_punct && before_value
}

/// The unit a duration was said in, in seconds: "five minutes" is in minutes.
fn time_unit(tokens: &[Token], it: &Item, input: &str) -> f64 {
    let said = it
        .end
        .checked_sub(1)
        .and_then(|k| tokens.get(k))
        .and_then(|t| input.get(t.start..t.end))
        .unwrap_or_default()
        .to_ascii_lowercase();
    let last = said
        .rsplit(|c: char| !c.is_alphabetic())
        .find(|w| !w.is_empty())
        .unwrap_or_default();
    match super::numbers::unit(last) {
        Some(super::numbers::Unit::Time(s)) => s,
        _ => 1.0,
    }
}

/// Drops what each correction replaces, in place.
pub(super) fn apply(items: &mut [Item], tokens: &[Token], input: &str) {
    let mut prev_cue: Option<usize> = None;
    for m in 0..items.len() {
        // "never mind the fouling" leaves the fouling out; "never mind, go home" cancels.
        if items[m].sense == Sense::Cancel
            && items.get(m + 1).is_some_and(|n| {
                !is_punct(n.sense)
                    && !ends_step(n.sense)
                    && !matches!(n.sense, Sense::Verb { .. } | Sense::Conn(_))
            })
        {
            items[m].sense = Sense::Negation;
            continue;
        }
        let cancel = items[m].sense == Sense::Cancel;
        if !cancel && items[m].sense != Sense::Correction && !bare_no(items, tokens, m) {
            continue;
        }
        // "actually make it every 2 m", "no wait, make it 3": two cues of one correction;
        // the first already replaced what came before (a second would take the number
        // before that too).
        if let Some(p) = prev_cue
            && items[p + 1..m]
                .iter()
                .all(|it| is_punct(it.sense) || it.sense == Sense::Filler)
        {
            items[m].sense = Sense::Filler;
            prev_cue = Some(m);
            continue;
        }
        prev_cue = Some(m);
        let after_end = (m + 1..items.len())
            .find(|&j| ends_step(items[j].sense))
            .unwrap_or(items.len());
        // "hold five minutes, actually make it two": the new number keeps the old one's unit.
        let replaced_duration = items[..m]
            .iter()
            .rev()
            .take_while(|it| !ends_step(it.sense))
            .find_map(|it| match it.sense {
                Sense::Duration(_) => Some(time_unit(tokens, it, input)),
                _ => None,
            });
        if let Some(unit) = replaced_duration
            && let Some(new) = items[m + 1..after_end]
                .iter_mut()
                .find(|it| matches!(it.sense, Sense::Number(_) | Sense::Duration(_)))
            && let Sense::Number(v) = new.sense
        {
            new.sense = Sense::Duration(v * unit);
        }
        let mut kinds: Vec<Kind> = items[m + 1..after_end]
            .iter()
            .filter_map(|it| kind(it.sense))
            .collect();
        // "go home" names its place.
        if items[m + 1..after_end].iter().any(|it| {
            matches!(
                it.sense,
                Sense::Verb {
                    act: Act::Return | Act::Surface,
                    ..
                }
            )
        }) {
            kinds.push(Kind::Place);
        }
        // "go to the south face, scratch that, go home": a new place to go replaces the
        // face the vehicle was sent to (not the face an inspection works on).
        let before_inspects = items[..m]
            .iter()
            .rev()
            .take_while(|it| !ends_step(it.sense))
            .any(|it| {
                matches!(
                    it.sense,
                    Sense::Verb {
                        act: Act::Inspect,
                        ..
                    }
                )
            });
        // ("Go to point 5, 5, 2. Scratch that, go to base": and the point's numbers.)
        let new_place = kinds.contains(&Kind::Place) && !before_inspects;
        if new_place {
            kinds.extend([Kind::Face, Kind::Band, Kind::Part]);
        }
        // "Go to the west face top band and hold 30 seconds, then take a photo. Actually make
        // it the bottom band.": the value is corrected in the step that said it.
        if !cancel
            && let Some(end_before) = m.checked_sub(1)
            && matches!(items[end_before].sense, Sense::Stop | Sense::QuestionMark)
        {
            let last_step = (0..end_before)
                .rev()
                .find(|&j| ends_step(items[j].sense))
                .map_or(0, |j| j + 1);
            if restate_in_place(items, m, after_end, last_step, end_before) {
                continue;
            }
        }
        // The punctuation just before the correction joins the halves.
        let mut start = m;
        while start > 0 && is_punct(items[start - 1].sense) {
            start -= 1;
            items[start].sense = Sense::Filler;
        }
        let mut before_start = (0..start)
            .rev()
            .find(|&j| ends_step(items[j].sense))
            .map_or(0, |j| j + 1);
        // "go check the west face... actually no, skip it": a cancel that opens its step
        // cancels the step before.
        let opens_step = items[before_start..start].iter().all(|it| {
            matches!(
                it.sense,
                Sense::Filler
                    | Sense::Be
                    | Sense::Context
                    | Sense::Correction
                    | Sense::Comma
                    | Sense::Article
                    | Sense::Negation
            )
        });
        // "Go to point 5, 5, 2. Scratch that, go to base.": a correction that opens its
        // sentence corrects the one before, as a cancel does.
        if opens_step && before_start > 0 {
            let end_before = before_start - 1;
            before_start = (0..end_before)
                .rev()
                .find(|&j| ends_step(items[j].sense))
                .map_or(0, |j| j + 1);
            // "could you inspect the right side of the south face? I mean the right part":
            // a correction that only says a value again (no work of its own) joins the step
            // it corrects, as one clause.
            let only_values = !kinds.is_empty()
                && !items[m + 1..after_end]
                    .iter()
                    .any(|it| matches!(it.sense, Sense::Verb { .. } | Sense::Take | Sense::Image));
            if only_values
                && !cancel
                && matches!(items[end_before].sense, Sense::Stop | Sense::QuestionMark)
            {
                items[end_before].sense = Sense::Filler;
            }
        }
        // "hang on, make it 1.5 m", "the west side, wait, I meant the east": the pause to
        // correct, not a hold. ("then wait, actually 20 seconds" corrects the hold itself.)
        let corrects_a_hold = items[m + 1..after_end]
            .iter()
            .any(|it| matches!(it.sense, Sense::Duration(_)));
        if let Some(j) = start.checked_sub(1).filter(|&j| j >= before_start)
            && !corrects_a_hold
            && matches!(items[j].sense, Sense::Verb { act: Act::Hold, .. })
            && matches!(
                tokens.get(items[j].start).and_then(Token::word),
                Some("hang" | "hold" | "wait")
            )
        {
            items[j].sense = Sense::Filler;
        }
        if cancel {
            for it in &mut items[before_start..start] {
                it.sense = Sense::Filler;
            }
        }
        // "at 2 metres, er, no, 2.5": the new number keeps the unit of the one it replaces.
        let replaced_length = items[before_start..start]
            .iter()
            .rev()
            .find_map(|it| match it.sense {
                Sense::Length(_) => Some(()),
                _ => None,
            })
            .is_some();
        if replaced_length
            && let Some(new) = items[m + 1..after_end]
                .iter_mut()
                .find(|it| matches!(it.sense, Sense::Number(_) | Sense::Length(_)))
            && let Sense::Number(v) = new.sense
        {
            new.sense = Sense::Length(v);
        }
        // A number corrects the last number said ("north 5 east 3 depth 2, no, depth 4"
        // keeps the 5 and the 3); other values replace every one of their kind.
        // "at 2 m standoff, pictures every 2 m - actually drop the standoff to 1.5": a
        // correction that names the standoff corrects the standoff's number.
        let names_standoff = |range: std::ops::Range<usize>| {
            range
                .into_iter()
                .any(|j| items.get(j).is_some_and(|it| it.sense == Sense::Distance))
        };
        let standoff_number = names_standoff(m + 1..after_end)
            .then(|| {
                (before_start..start).rev().find(|&j| {
                    matches!(items[j].sense, Sense::Length(_))
                        && names_standoff(j.saturating_sub(1)..(j + 2).min(start))
                })
            })
            .flatten();
        let last_number = standoff_number.or_else(|| {
            items[before_start..start]
                .iter()
                .rposition(|it| matches!(kind(it.sense), Some(Kind::Measure | Kind::Duration)))
                .map(|k| before_start + k)
        });
        // (A look with something to look for or at: not "so you can actually see".)
        let new_looks = items[m + 1..after_end].iter().any(|it| looks(it.sense))
            && items[m + 1..after_end].iter().any(|it| {
                matches!(
                    kind(it.sense),
                    Some(Kind::Defect | Kind::Face | Kind::Band | Kind::Part)
                )
            });
        // (And the look said again is no new step: "... check it for fouling instead".)
        let looked_before = items[before_start..start].iter().any(|it| looks(it.sense));
        if new_looks && looked_before {
            for it in &mut items[m + 1..after_end] {
                if looks(it.sense) {
                    it.sense = Sense::Filler;
                }
            }
        }
        let mut dropped_pen = false;
        for (k, it) in items[before_start..start].iter_mut().enumerate() {
            // "cage 1": the pen's number goes with it.
            let pen_number = dropped_pen && matches!(it.sense, Sense::Number(_));
            dropped_pen = false;
            let number = matches!(kind(it.sense), Some(Kind::Measure | Kind::Duration));
            let coordinate = new_place
                && matches!(
                    it.sense,
                    Sense::Number(_)
                        | Sense::Length(_)
                        | Sense::PointWord
                        | Sense::Axis(_)
                        | Sense::Depth
                );
            // "hold for 30, no, 40 seconds": a bare number is replaced by the next with a
            // unit, whatever the unit.
            let bare_number = matches!(it.sense, Sense::Number(_))
                && kinds
                    .iter()
                    .any(|k| matches!(k, Kind::Measure | Kind::Duration));
            // "Inspect the south face for holes. Actually, check it for fouling instead": the
            // look stays (what it looks for changes), its place and settings with it.
            let same_look = looks(it.sense) && new_looks;
            let replaced = coordinate
                || ((bare_number || kind(it.sense).is_some_and(|k| kinds.contains(&k)))
                    && (!number || Some(before_start + k) == last_number)
                    && !same_look);
            if pen_number || replaced {
                dropped_pen = matches!(it.sense, Sense::Pen | Sense::PenPlural);
                it.sense = Sense::Filler;
            }
        }
        items[m].sense = Sense::Filler;
        if let Some(next) = items.get_mut(m + 1)
            && next.sense == Sense::Comma
        {
            next.sense = Sense::Filler;
        }
    }
}

#[cfg(test)]
mod tests {
    use aquachat_runtime::plan::{Face, Pattern};

    use super::super::lexicon::Lexicon;
    use super::super::{normalise::tokenise, numbers::merge};
    use super::*;

    fn corrected(s: &str) -> Vec<Sense> {
        let tokens = merge(tokenise(s));
        let mut items = Lexicon::new().scan(&tokens);
        apply(&mut items, &tokens, s);
        items
            .into_iter()
            .map(|i| i.sense)
            .filter(|s| {
                !matches!(
                    s,
                    Sense::Filler | Sense::Article | Sense::Be | Sense::Context
                )
            })
            .collect()
    }

    #[test]
    fn a_corrected_duration_keeps_its_unit() {
        let got = corrected("hold for five minutes, actually make it two");
        assert!(got.contains(&Sense::Duration(120.0)), "{got:?}");
        assert!(!got.contains(&Sense::Duration(300.0)), "{got:?}");
        let got = corrected("hover thirty seconds, sorry, forty-five");
        assert!(got.contains(&Sense::Duration(45.0)), "{got:?}");
        assert!(!got.contains(&Sense::Duration(30.0)), "{got:?}");
    }

    #[test]
    fn the_correction_replaces_only_values_of_its_kind() {
        let got = corrected("inspect the north side in a spiral, no wait, the south");
        assert!(got.contains(&Sense::Face(Face::South)), "{got:?}");
        assert!(!got.contains(&Sense::Face(Face::North)), "{got:?}");
        assert!(got.contains(&Sense::Pattern(Pattern::Helix)), "{got:?}");
        // The two halves are one clause now: no comma is left between them.
        assert!(!got.contains(&Sense::Comma), "{got:?}");
    }

    #[test]
    fn a_correction_stops_at_the_step_before() {
        let got = corrected("inspect the north side. then the east side, sorry, the west");
        assert!(got.contains(&Sense::Face(Face::North)), "{got:?}");
        assert!(!got.contains(&Sense::Face(Face::East)), "{got:?}");
        assert!(got.contains(&Sense::Face(Face::West)), "{got:?}");
    }

    #[test]
    fn a_value_said_again_in_the_next_sentence_joins_the_step_it_corrects() {
        let got = corrected("could you inspect the south face? I mean the right part.");
        assert!(got.contains(&Sense::Face(Face::South)), "{got:?}");
        assert!(!got.contains(&Sense::QuestionMark), "{got:?}");
        // A correction with work of its own stays a step of its own.
        let got = corrected("Go to point 5, 5, 2. Scratch that, go to base.");
        assert!(
            !got.iter().any(|s| matches!(s, Sense::Number(_))),
            "{got:?}"
        );
    }

    #[test]
    fn a_no_that_negates_is_no_correction() {
        let got = corrected("inspect the north side, no photos");
        assert!(got.contains(&Sense::Face(Face::North)), "{got:?}");
        assert!(got.contains(&Sense::Negation), "{got:?}");
    }
}
