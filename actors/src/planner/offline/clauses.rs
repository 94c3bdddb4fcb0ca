//! Splits a command into clauses, one intended step each, and puts them in the order the
//! operator means ("report, but first go to cage 2" goes to cage 2 first).
//!
//! "then", "before that", sentence ends always split. "and" and commas split only when a verb
//! follows, so "the north and east sides" or "holes and fouling" stay in one clause.

use super::lexicon::{Conn, Item, Sense};
use super::normalise::Token;

/// How a clause was introduced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Lead {
    /// The first clause.
    Start,
    /// then, after that, finally.
    Then,
    /// and, a comma: a plain continuation.
    Soft,
    /// before that, but first (or a late "first").
    BeforeThat,
    /// "before ...": a subordinate clause that happens after its main clause when it opens
    /// the sentence.
    BeforeSub,
    /// "after ...": happens before its main clause when it closes the sentence.
    AfterSub,
}

/// A clause: a range of items, how it was introduced, and whether it opens a sentence.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Clause {
    pub items: Vec<Item>,
    pub lead: Lead,
    pub new_sentence: bool,
    pub question: bool,
    /// A sequence word ("then", "after that") opened it, not just a new sentence.
    pub said_then: bool,
}

fn is_boundary(s: Sense) -> bool {
    matches!(
        s,
        Sense::Comma | Sense::Stop | Sense::QuestionMark | Sense::Conn(_)
    )
}

fn is_noise(s: Sense) -> bool {
    matches!(
        s,
        Sense::Article
            | Sense::Filler
            | Sense::Be
            | Sense::Context
            | Sense::Negation
            | Sense::Again
    )
}

/// True when the items from `from` up to the next boundary hold a verb, i.e. start a new
/// step rather than continue a list.
/// "..., after come back", "and after go up": "after" right before the last verb of its
/// sentence, in its bare form, means afterwards (as many non-native speakers say it), not
/// "after inspecting X" or "after you inspect X".
fn afterwards(items: &[Item], tokens: &[Token], i: usize) -> bool {
    let bare_verb_next = items.get(i + 1).is_some_and(|it| {
        matches!(it.sense, Sense::Verb { .. } | Sense::Surface | Sense::Take)
            && tokens
                .get(it.start)
                .and_then(Token::word)
                .is_some_and(|w| !w.ends_with("ing"))
    });
    // "West face inspect, after east face the same": a place, then "the same".
    let same_after = items[i + 1..]
        .iter()
        .take_while(|it| !matches!(it.sense, Sense::Stop | Sense::QuestionMark | Sense::Comma))
        .any(|it| it.sense == Sense::Same)
        && items
            .get(i + 1)
            .is_some_and(|it| matches!(it.sense, Sense::Face(_) | Sense::Band(_) | Sense::Part(_)));
    if same_after {
        return true;
    }
    if !bare_verb_next {
        return false;
    }
    // To the next step: "hold one minute, after take picture, after go back base".
    let rest = items[i + 1..].iter().take_while(|it| {
        !matches!(
            it.sense,
            Sense::Stop | Sense::QuestionMark | Sense::Comma | Sense::Conn(_)
        )
    });
    // "after go up to surface": one step, whose verb is said twice.
    let mut verbs = 0;
    let mut surfaces = 0;
    let mut first_is_verb = None;
    for it in rest {
        let verb = matches!(it.sense, Sense::Verb { .. } | Sense::Take);
        let surface = it.sense == Sense::Surface;
        if first_is_verb.is_none() && !is_noise(it.sense) {
            first_is_verb = Some(verb || surface);
        }
        verbs += usize::from(verb);
        surfaces += usize::from(surface);
    }
    first_is_verb == Some(true) && (verbs == 1 || (verbs == 0 && surfaces == 1))
}

/// "the west face with a spiral at 2 m and the south face with a lawnmower at 1.5 m": a
/// place with settings of its own after a place with its own is a step of its own (not "the
/// north and the east face with a spiral": there the spiral is both faces').
fn own_settings_follow(cur: &[Item], items: &[Item], from: usize) -> bool {
    // A pattern, or a distance said with "at", "from", "off" ("north 14, east 0 m" is a
    // point's coordinates, not two places).
    let settings = |list: &[&Item]| {
        list.iter().enumerate().any(|(k, it)| match it.sense {
            Sense::Pattern(_) => true,
            Sense::Length(_) => {
                k.checked_sub(1).is_some_and(|j| {
                    matches!(list[j].sense, Sense::At | Sense::From | Sense::Distance)
                }) || list.get(k + 1).is_some_and(|n| n.sense == Sense::Distance)
            }
            _ => false,
        })
    };
    let cur: Vec<&Item> = cur.iter().filter(|it| !is_noise(it.sense)).collect();
    if !settings(&cur) {
        return false;
    }
    let chunk: Vec<&Item> = items[from..]
        .iter()
        .take_while(|it| {
            !is_boundary(it.sense) && !matches!(it.sense, Sense::Comma | Sense::Conn(_))
        })
        .filter(|it| !is_noise(it.sense))
        .collect();
    let opens_with_place = chunk
        .first()
        .is_some_and(|it| matches!(it.sense, Sense::Face(_) | Sense::Band(_) | Sense::Part(_)));
    opens_with_place && settings(&chunk)
}

fn verb_follows(items: &[Item], tokens: &[Token], from: usize) -> bool {
    let mut first_content = true;
    // "depth 1.5, east 0, north 7 - go": a coordinate goes on past the comma.
    let coordinate = items
        .iter()
        .skip(from)
        .find(|it| !is_noise(it.sense))
        .zip(
            items
                .iter()
                .skip(from)
                .filter(|it| !is_noise(it.sense))
                .nth(1),
        )
        .is_some_and(|(a, b)| {
            let number = |s| matches!(s, Sense::Number(_) | Sense::Length(_));
            (matches!(a.sense, Sense::Face(_) | Sense::Depth) && number(b.sense))
                || (number(a.sense) && matches!(b.sense, Sense::Face(_)))
        });
    if coordinate {
        return false;
    }
    for (k, it) in items.iter().enumerate().skip(from) {
        if is_boundary(it.sense) {
            return false;
        }
        // "take a photo and another one", "and one more": another of the same, a step of its
        // own (not "go back and do it again": one step).
        let another = |k: usize| {
            items.get(k).is_some_and(|n| {
                matches!(n.sense, Sense::Number(v) if v == 1.0)
                    || matches!(n.sense, Sense::Filler | Sense::Comma | Sense::Stop)
            }) || k == items.len()
        };
        if it.sense == Sense::Again && first_content && another(k + 1) {
            return true;
        }
        if is_noise(it.sense) {
            continue;
        }
        // "east and west already inspected last night": work told as done is no new step.
        let told_done = || {
            let word = |t: usize| tokens.get(t).and_then(Token::word);
            word(it.start).is_some_and(|w| w.ends_with("ed"))
                && it
                    .start
                    .checked_sub(1)
                    .is_some_and(|t| matches!(word(t), Some("already" | "been" | "was" | "were")))
        };
        match it.sense {
            Sense::Verb { .. } if told_done() => return false,
            Sense::Verb { .. } | Sense::Take => return true,
            // "go to the south face, photo, move to ...": a bare "photo" is a step (not "and
            // keep the video feed on").
            Sense::Image
                if first_content
                    && items
                        .get(k + 1)
                        .is_none_or(|n| is_boundary(n.sense) || n.sense == Sense::Comma) =>
            {
                return true;
            }
            Sense::Surface | Sense::Pattern(_) | Sense::Same if first_content => return true,
            // "give the east face, middle band, centre section a close look": the place goes
            // on past the comma; an order opens with its verb. "point 10, 10, 2, hold ...": so
            // does a list of numbers.
            Sense::Band(_) | Sense::Part(_) | Sense::Number(_) if first_content => return false,
            _ => {}
        }
        first_content = false;
    }
    false
}

/// True when the items from `from` open a telling of how things are ("..., birds have been
/// pecking at it", "- the sea lion was at it again last night"): a subject the planner knows
/// nothing of (or the net), then is/was/have been, then nothing the planner would use. That
/// is a clause of its own (a statement), not more of the order before it. (Not "..., reckon
/// there's a tear down there": what to look for is the order's.)
fn told_follows(items: &[Item], from: usize) -> bool {
    let rest = &items[from.min(items.len())..];
    let rest = &rest[..rest
        .iter()
        .position(|it| is_boundary(it.sense))
        .unwrap_or(rest.len())];
    let Some(be) = rest.iter().position(|it| it.sense == Sense::Be) else {
        return false;
    };
    let (subject, told) = rest.split_at(be);
    // ("the net was rubbing on the mooring line": a structure the site lacks, told of.)
    let names_nothing = told.iter().all(|it| {
        matches!(it.sense, Sense::Unknown | Sense::Unmodelled)
            || !super::explain::carries_value(it.sense)
    });
    names_nothing
        && subject
            .iter()
            .any(|it| matches!(it.sense, Sense::Unknown | Sense::Context | Sense::Net))
        && subject.iter().all(|it| {
            matches!(
                it.sense,
                Sense::Unknown | Sense::Context | Sense::Article | Sense::Filler | Sense::Net
            )
        })
}

/// True when what came before the comma only told of the farm or the weather and a place
/// follows ("Storm hits in 10 - east face then west face"): the place opens the work.
fn place_after_telling(cur: &[Item], items: &[Item], from: usize) -> bool {
    let told = cur.iter().any(|it| it.sense == Sense::Context)
        && cur.iter().all(|it| {
            // ("in 10": when, told too.)
            matches!(
                it.sense,
                Sense::Unknown | Sense::Number(_) | Sense::Duration(_)
            ) || !(super::explain::carries_value(it.sense)
                || matches!(it.sense, Sense::Image | Sense::Take))
        });
    let place = items
        .iter()
        .skip(from)
        .find(|it| !is_noise(it.sense))
        .is_some_and(|it| {
            matches!(
                it.sense,
                Sense::Face(_)
                    | Sense::FaceFirst(_)
                    | Sense::Band(_)
                    | Sense::BandFirst(_)
                    | Sense::AllFaces
            )
        });
    told && place
}

/// "first" right before a pen ("the first cage") is an ordinal, not a sequence word.
fn first_is_ordinal(items: &[Item], at: usize) -> bool {
    items
        .iter()
        .skip(at + 1)
        .find(|it| {
            !matches!(
                it.sense,
                Sense::Article | Sense::Filler | Sense::Be | Sense::Context
            )
        })
        .is_some_and(|it| matches!(it.sense, Sense::Pen | Sense::Net | Sense::PenPlural))
}

fn later_then(items: &[Item], at: usize) -> bool {
    items
        .iter()
        .skip(at + 1)
        .any(|it| it.sense == Sense::Conn(Conn::Then))
}

/// Ends the clause being read; false (and nothing kept) when it held only noise.
fn close(
    clauses: &mut Vec<Clause>,
    cur: &mut Vec<Item>,
    lead: Lead,
    new_sentence: bool,
    question: bool,
    said_then: bool,
) -> bool {
    // "..., then do it again": a clause of "again" alone repeats the one before.
    if cur
        .iter()
        .any(|it| !is_noise(it.sense) || it.sense == Sense::Again)
    {
        clauses.push(Clause {
            items: std::mem::take(cur),
            lead,
            new_sentence,
            question,
            said_then,
        });
        true
    } else {
        cur.clear();
        false
    }
}

/// True when `it` opens an order of its own after a clause that already gave one and said
/// where or how ("go to the pen | inspect the top band"). Not a verb under a negation
/// ("... but don't take pictures"), nor one that goes on with the work ("... taking images").
fn run_on(cur: &[Item], it: &Item, rest: &[Item], tokens: &[Token]) -> bool {
    let gerund = tokens
        .get(it.start)
        .and_then(Token::word)
        .is_some_and(|w| w.ends_with("ing"));
    let negated = cur.last().is_some_and(|c| c.sense == Sense::Negation);
    // "take a picture every two metres while you inspect the south face": the work the
    // pictures are taken during, one order.
    let word = |c: &Item| tokens.get(c.start).and_then(Token::word);
    let during = cur.len() >= 2
        && matches!(word(&cur[cur.len() - 1]), Some("you" | "u"))
        && matches!(
            word(&cur[cur.len() - 2]),
            Some("while" | "whilst" | "as" | "when")
        );
    if during {
        return false;
    }
    // "... capture spacing 1 m", "... take a photo every metre": the inspection's spacing.
    let spacing = rest
        .iter()
        .take(3)
        .any(|r| matches!(r.sense, Sense::Every | Sense::Interval));
    if gerund || negated || spacing {
        return false;
    }
    let orders = |s: Sense| matches!(s, Sense::Take | Sense::Verb { .. });
    if !orders(it.sense) {
        return false;
    }
    let Some(last_verb) = cur
        .iter()
        .rposition(|c| orders(c.sense) || matches!(c.sense, Sense::Verb { .. }))
    else {
        return false;
    };
    // A place, a number, a defect: the order before said what it was about.
    cur[last_verb + 1..].iter().any(|c| {
        (super::explain::carries_value(c.sense)
            || matches!(
                c.sense,
                Sense::Pen | Sense::Net | Sense::PenPlural | Sense::Image
            ))
            && !matches!(c.sense, Sense::Verb { .. })
    })
}

/// "..., and give us a photo of it after, aye?", "..., ok?": a tag after a comma asks for
/// agreement; the order before it is no question.
fn tag_question(before: &[Item]) -> bool {
    let tag: Vec<&Item> = before
        .iter()
        .rev()
        .take_while(|x| x.sense != Sense::Comma)
        .collect();
    let after_comma = before
        .len()
        .checked_sub(tag.len() + 1)
        .is_some_and(|k| before[k].sense == Sense::Comma);
    (1..=2).contains(&tag.len())
        && after_comma
        && tag.iter().all(|x| {
            matches!(
                x.sense,
                Sense::Filler | Sense::Okay | Sense::Context | Sense::Article
            )
        })
}

/// Splits items into clauses.
pub(super) fn split(items: &[Item], tokens: &[Token]) -> Vec<Clause> {
    let mut clauses = Vec::new();
    let mut cur: Vec<Item> = Vec::new();
    let mut lead = Lead::Start;
    let mut new_sentence = false;
    let mut next_new_sentence = false;
    let mut said_then = false;
    // Speech-to-text gives no punctuation: "go to the pen inspect the top band at two meters
    // take a picture and then surface". There a new order starts at its verb.
    let unpunctuated = !items
        .iter()
        .any(|it| matches!(it.sense, Sense::Comma | Sense::Stop | Sense::QuestionMark));
    for (i, it) in items.iter().enumerate() {
        if unpunctuated && run_on(&cur, it, &items[i + 1..], tokens) {
            close(&mut clauses, &mut cur, lead, new_sentence, false, said_then);
            lead = Lead::Soft;
            said_then = false;
        }
        let boundary_lead = match it.sense {
            Sense::Stop | Sense::QuestionMark => {
                let q = it.sense == Sense::QuestionMark && !tag_question(&items[..i]);
                if close(&mut clauses, &mut cur, lead, new_sentence, q, said_then) {
                    lead = Lead::Then;
                    new_sentence = false;
                } else if q && let Some(last) = clauses.last_mut() {
                    last.question = true;
                }
                // "... send me a report afterwards? Thanks": a "then" that ends its sentence
                // leads nothing after it.
                said_then = false;
                next_new_sentence = true;
                continue;
            }
            Sense::Conn(Conn::Then) => Some(Lead::Then),
            Sense::Conn(Conn::BeforeThat) => Some(Lead::BeforeThat),
            Sense::Conn(Conn::Before) => Some(Lead::BeforeSub),
            Sense::Conn(Conn::After) if afterwards(items, tokens, i) => Some(Lead::Then),
            Sense::Conn(Conn::After) => Some(Lead::AfterSub),
            Sense::Conn(Conn::First) if first_is_ordinal(items, i) => {
                cur.push(Item {
                    sense: Sense::Ordinal(1),
                    ..*it
                });
                continue;
            }
            Sense::Conn(Conn::First) => {
                let opening = clauses.is_empty() || later_then(items, i);
                Some(if opening {
                    Lead::Then
                } else {
                    Lead::BeforeThat
                })
            }
            Sense::Conn(Conn::And) | Sense::Comma => {
                // ", while you inspect the south face": the work the clause is done during.
                let word = |k: usize| {
                    items
                        .get(k)
                        .and_then(|x| tokens.get(x.start))
                        .and_then(Token::word)
                };
                let during = matches!(word(i + 1), Some("while" | "whilst"))
                    && matches!(word(i + 2), Some("you" | "u"));
                // "a photo at north 6 east 0 depth 2, another at north 0 east 6 depth 2, and a
                // third at ...": each picture at its own place.
                let next_at = |k: usize| {
                    items[k..]
                        .iter()
                        .take(4)
                        .any(|x| matches!(x.sense, Sense::At | Sense::PointWord))
                };
                let another = items.get(i + 1).is_some_and(|n| {
                    matches!(n.sense, Sense::Again | Sense::Ordinal(_))
                        || (n.sense == Sense::Article
                            && items
                                .get(i + 2)
                                .is_some_and(|m| matches!(m.sense, Sense::Ordinal(_))))
                }) && next_at(i + 1)
                    && cur.iter().any(|c| {
                        matches!(
                            c.sense,
                            Sense::Number(_) | Sense::Length(_) | Sense::Face(_) | Sense::Band(_)
                        )
                    });
                // "..., hold 25 s, photo at the top of the east face": the picture noun is the
                // order of its own place.
                let picture_at = items.get(i + 1).is_some_and(|n| n.sense == Sense::Image)
                    && items.get(i + 2).is_some_and(|n| n.sense == Sense::At)
                    && cur.iter().any(|c| !is_noise(c.sense));
                // "..., report, home.", "up and home": the base said alone after a step is
                // the step of going there.
                let home = (it.sense == Sense::Comma
                    || cur.iter().any(|c| {
                        matches!(c.sense, Sense::Verb { .. } | Sense::Up | Sense::Surface)
                    }))
                    && items.get(i + 1).is_some_and(|n| n.sense == Sense::Base)
                    && items.get(i + 2).is_none_or(|n| is_boundary(n.sense));
                let splits = !during
                    && (another
                        || home
                        || picture_at
                        || verb_follows(items, tokens, i + 1)
                        || told_follows(items, i + 1)
                        || place_after_telling(&cur, items, i + 1)
                        || own_settings_follow(&cur, items, i + 1));
                if splits && cur.iter().any(|c| !is_noise(c.sense)) {
                    Some(Lead::Soft)
                } else {
                    if it.sense != Sense::Comma {
                        cur.push(*it);
                    }
                    continue;
                }
            }
            _ => None,
        };
        match boundary_lead {
            Some(next_lead) => {
                let had = close(&mut clauses, &mut cur, lead, new_sentence, false, said_then);
                if had || next_new_sentence {
                    new_sentence = next_new_sentence;
                    next_new_sentence = false;
                }
                // "then" after an empty clause ("and then", ", then") keeps the stronger lead.
                if had || !matches!(lead, Lead::BeforeThat | Lead::BeforeSub | Lead::AfterSub) {
                    lead = if clauses.is_empty() && next_lead == Lead::Then {
                        Lead::Start
                    } else {
                        next_lead
                    };
                    said_then = it.sense == Sense::Conn(Conn::Then);
                }
            }
            None => {
                if next_new_sentence && cur.is_empty() {
                    new_sentence = true;
                    next_new_sentence = false;
                }
                cur.push(*it);
            }
        }
    }
    close(&mut clauses, &mut cur, lead, new_sentence, false, said_then);
    clauses
}

/// The order to carry the clauses out in, as indices into `clauses`.
pub(super) fn order(clauses: &[Clause]) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::with_capacity(clauses.len());
    let mut sentence = 0..0; // positions in `out` of the current sentence
    let mut prev_sentence_start = 0;
    let mut cursor: Option<usize> = None;
    let mut deferred: Vec<usize> = Vec::new();
    for (k, c) in clauses.iter().enumerate() {
        if c.new_sentence && k > 0 {
            out.append(&mut deferred);
            prev_sentence_start = sentence.start;
            sentence = out.len()..out.len();
            cursor = None;
        }
        let first_in_sentence = sentence.is_empty() && deferred.is_empty();
        match c.lead {
            Lead::BeforeThat => {
                let at = if first_in_sentence {
                    prev_sentence_start
                } else {
                    sentence.start
                };
                out.insert(at, k);
                cursor = Some(at + 1);
            }
            Lead::BeforeSub if first_in_sentence => deferred.push(k),
            Lead::AfterSub if !first_in_sentence => {
                let at = out.iter().position(|&j| j + 1 == k).unwrap_or(out.len());
                out.insert(at, k);
            }
            Lead::Soft if cursor.is_some() => {
                let at = cursor.unwrap_or(out.len());
                out.insert(at, k);
                cursor = Some(at + 1);
            }
            _ => {
                out.push(k);
                cursor = None;
            }
        }
        sentence = sentence.start..out.len();
    }
    out.append(&mut deferred);
    out
}

/// Index ranges helper for tests.
#[cfg(test)]
fn spans(clauses: &[Clause]) -> Vec<std::ops::Range<usize>> {
    clauses
        .iter()
        .map(|c| {
            let s = c.items.first().map_or(0, |i| i.start);
            let e = c.items.last().map_or(0, |i| i.end);
            s..e
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::{lexicon::Lexicon, normalise::tokenise, numbers::merge};
    use super::*;

    fn texts(s: &str) -> Vec<String> {
        let lex = Lexicon::new();
        let tokens = merge(tokenise(s));
        let clauses = split(&lex.scan(&tokens), &tokens);
        let spans = spans(&clauses);
        order(&clauses)
            .into_iter()
            .map(|k| {
                let r = &spans[k];
                let (a, b) = (tokens[r.start].start, tokens[r.end - 1].end);
                s[a..b].to_string()
            })
            .collect()
    }

    #[test]
    fn and_splits_only_before_a_verb() {
        assert_eq!(
            texts("inspect the north and east sides and take a photo"),
            vec!["inspect the north and east sides", "take a photo"]
        );
        assert_eq!(
            texts("look for holes and fouling"),
            vec!["look for holes and fouling"]
        );
    }

    #[test]
    fn before_that_and_but_first_reorder() {
        assert_eq!(
            texts("Inspect the net and report. Before that, go to cage 2."),
            vec!["go to cage 2", "Inspect the net", "report"]
        );
        assert_eq!(
            texts("report, but first inspect the net"),
            vec!["inspect the net", "report"]
        );
        assert_eq!(
            texts("Before inspecting, go to cage 2"),
            vec!["go to cage 2", "inspecting"]
        );
        assert_eq!(
            texts("report after you inspect the net"),
            vec!["you inspect the net", "report"]
        );
        assert_eq!(
            texts("first go to cage 2, then inspect it and finally surface"),
            vec!["go to cage 2", "inspect it", "surface"]
        );
    }

    #[test]
    fn the_first_cage_is_not_a_sequence_word() {
        assert_eq!(
            texts("inspect the first cage"),
            vec!["inspect the first cage"]
        );
    }
}
