//! Work orders and tickets written as fields, one a line:
//!
//! ```text
//! WO-2291 | 2024-03-14
//! Task: Net inspection
//! Region: east face, bottom band
//! Pattern: zigzag
//! Detail: high
//! ```
//!
//! Such a record describes one job: its fields ("Region:", "Pattern:", "Standoff:") are the
//! settings of the inspection that one of its lines asks for, wherever in the record they
//! stand, and its bookkeeping ("Date:", "Ref:", "Requested by:", "Notes:") is no work at all.
//! Read line by line as sentences, every field would be an inspection of its own; so a record
//! is split into clauses here, with the fields joined to the inspection's clause.

use aquachat_runtime::plan::{Band, DefectKind, Detail};

use super::clauses::{self, Clause, Lead};
use super::lexicon::{Act, Item, Sense};
use super::normalise::Token;

/// Keys whose value is bookkeeping: the line asks for nothing.
const BOOKKEEPING: &[&str] = &[
    "subject",
    "title",
    "re",
    "attn",
    "date",
    "dated",
    "time",
    "ref",
    "reference",
    "ticket",
    "id",
    "no",
    "number",
    "priority",
    "requested",
    "requester",
    "raised",
    "by",
    "from",
    "to",
    "cc",
    "author",
    "notes",
    "note",
    "comments",
    "comment",
    "issue",
    "reason",
    "background",
    "status",
    "due",
    "deadline",
    "operator",
    "pilot",
    "weather",
    "conditions",
    "site",
    "customer",
    "client",
    "contact",
    "vessel",
    "assigned",
    "approved",
    "signed",
    "created",
    "wo",
    "sr",
    "job",
    "order",
];

/// A line of the command: its items, and the position of the colon ending its key, if the
/// line is a field.
struct Line {
    items: Vec<usize>,
    colon: Option<usize>,
}

/// The clauses of a command written as a record of fields, or `None` when it is not one (fewer
/// than two field lines). Bookkeeping lines and keys become filler in `items`.
pub(super) fn split(items: &mut [Item], tokens: &[Token], input: &str) -> Option<Vec<Clause>> {
    let lines = lines(items, tokens, input);
    if lines.iter().filter(|l| l.colon.is_some()).count() < 2 {
        return None;
    }
    let word = |it: &Item| tokens.get(it.start).and_then(Token::word);
    // "WO-2291 | 2024-03-14", "INSPECTION REQUEST": the lines before the first field name
    // the record; when they name no place and no quantity, the fields say the work.
    let first_field = lines.iter().position(|l| l.colon.is_some()).unwrap_or(0);
    for line in &lines[..first_field] {
        let names = line.items.iter().any(|&i| {
            matches!(
                items[i].sense,
                Sense::Face(_)
                    | Sense::Band(_)
                    | Sense::Part(_)
                    | Sense::Length(_)
                    | Sense::Duration(_)
                    | Sense::Base
            )
        });
        if !names {
            for &i in &line.items {
                items[i].sense = Sense::Filler;
            }
        }
    }
    // "Task: Mooring line photo" above "Action: go to waypoint, hold 20 s, take photo": the
    // task names the job the steps do.
    let key_word = |l: &Line| {
        l.colon
            .and_then(|c| l.items[..c].iter().find_map(|&i| word(&items[i])))
    };
    let has_steps = lines.iter().any(|l| {
        key_word(l).is_some_and(|w| {
            matches!(
                w,
                "action" | "actions" | "steps" | "procedure" | "instructions"
            )
        }) && l.colon.is_some_and(|c| {
            l.items[c..].iter().any(|&i| {
                matches!(
                    items[i].sense,
                    Sense::Verb { .. } | Sense::Take | Sense::Surface
                )
            })
        })
    });
    // (line, items), each field with its key made filler.
    let mut kept: Vec<(bool, Vec<Item>)> = Vec::new();
    for line in &lines[first_field..] {
        let Some(colon) = line.colon else {
            kept.push((false, line.items.iter().map(|&i| items[i]).collect()));
            continue;
        };
        let key = &line.items[..colon];
        // ("Requested action: inspect ...": what is asked for is the work, whoever asks.)
        let names_work = key.iter().filter_map(|&i| word(&items[i])).any(|w| {
            matches!(
                w,
                "action" | "actions" | "work" | "steps" | "scope" | "procedure" | "instructions"
            )
        });
        let bookkeeping = !names_work
            && key
                .iter()
                .filter_map(|&i| word(&items[i]))
                .next()
                .is_some_and(|w| BOOKKEEPING.contains(&w) || (has_steps && w == "task"));
        if bookkeeping {
            for &i in &line.items {
                items[i].sense = Sense::Filler;
            }
            continue;
        }
        // "Detail: high": the level of detail, not the top band.
        if key
            .iter()
            .any(|&i| matches!(items[i].sense, Sense::Detail(_)))
        {
            for &i in &line.items[colon..] {
                items[i].sense = match items[i].sense {
                    Sense::Band(Band::Top) => Sense::Detail(Detail::High),
                    Sense::Band(Band::Bottom) => Sense::Detail(Detail::Normal),
                    s => s,
                };
            }
        }
        // "Defects: any", "Defect type: all": every kind.
        if key
            .iter()
            .any(|&i| matches!(items[i].sense, Sense::Defect(_)))
        {
            for &i in &line.items[colon..] {
                if matches!(
                    word(&items[i]),
                    Some("any" | "all" | "everything" | "anything")
                ) {
                    items[i].sense = Sense::Defect(DefectKind::Any);
                }
            }
        }
        // "Detail: normal", "Defects: holes", "Region: ...": the key names the field, the
        // value says it. Cue words stay ("Standoff: 2 m", "Capture every: 0.5 m"), and so
        // does a verb ("Inspect: south face").
        // ("Location: cage-1 west face": where the work is, not a point to go to.)
        for &i in key {
            let where_key = matches!(
                tokens.get(items[i].start).and_then(Token::word),
                Some("location" | "where")
            );
            if where_key
                || matches!(
                    items[i].sense,
                    Sense::Unknown
                        | Sense::Detail(_)
                        | Sense::Defect(_)
                        | Sense::Side
                        | Sense::Area
                        | Sense::Number(_)
                )
            {
                items[i].sense = Sense::Filler;
            }
        }
        kept.push((true, line.items.iter().map(|&i| items[i]).collect()));
    }
    // ("Step 2: photo": a picture asked for, as a line of its own; its spacing was read above.)
    let asks = |it: &Item| {
        matches!(
            it.sense,
            Sense::Verb { .. } | Sense::Take | Sense::Surface | Sense::Image
        )
    };
    let mut fields: Vec<Item> = Vec::new();
    let mut fields_at = None;
    let mut out: Vec<Clause> = Vec::new();
    for (is_field, mut line) in kept {
        // "Photo interval: 0.5 m", "Capture every: 2 m": the spacing of the inspection's
        // pictures, not a picture of its own.
        let spacing = line
            .iter()
            .any(|it| matches!(it.sense, Sense::Every | Sense::Interval));
        if spacing {
            for it in &mut line {
                if matches!(
                    it.sense,
                    Sense::Image
                        | Sense::Verb {
                            act: Act::Capture,
                            ..
                        }
                ) {
                    it.sense = Sense::Filler;
                }
            }
        }
        if (is_field || spacing) && !line.iter().any(asks) {
            fields_at.get_or_insert(out.len());
            // Punctuation stays in the tokens, where the readers look for it; a clause holds
            // words.
            fields.extend(
                line.into_iter()
                    .filter(|it| !matches!(it.sense, Sense::Comma | Sense::Stop)),
            );
            continue;
        }
        let mut line_clauses = clauses::split(&line, tokens);
        if let Some(first) = line_clauses.first_mut()
            && !out.is_empty()
        {
            first.lead = Lead::Then;
            first.new_sentence = true;
        }
        out.extend(line_clauses);
    }
    if fields
        .iter()
        .all(|it| !super::explain::carries_value(it.sense))
    {
        return Some(out);
    }
    let inspects = |c: &Clause| {
        c.items.iter().any(|it| {
            matches!(
                it.sense,
                Sense::Verb {
                    act: Act::Inspect,
                    ..
                }
            )
        })
    };
    match out.iter_mut().find(|c| inspects(c)) {
        Some(clause) => clause.items.extend(fields),
        None => {
            let at = fields_at.unwrap_or(0).min(out.len());
            let clause = Clause {
                items: fields,
                lead: if at == 0 { Lead::Start } else { Lead::Then },
                new_sentence: at > 0,
                question: false,
                said_then: false,
            };
            out.insert(at, clause);
            if let Some(next) = out.get_mut(at + 1)
                && at == 0
            {
                next.lead = Lead::Then;
                next.new_sentence = true;
            }
        }
    }
    Some(out)
}

/// The command's fields, each with where its value starts after a short key ("Region:",
/// "Capture every:", "Task 1:", "face=north"). Fields stand one a line, or on one line
/// between `|`, `;` or ` / ` (a slash that a key follows: "region: east / middle / left" is
/// one field's values).
fn lines(items: &[Item], tokens: &[Token], input: &str) -> Vec<Line> {
    let bytes = input.as_bytes();
    let keyed_after = |k: usize| {
        bytes[k + 1..]
            .iter()
            .take_while(|&&b| !matches!(b, b'\n' | b';' | b'|' | b'/'))
            .any(|&b| matches!(b, b':' | b'='))
    };
    // "Ticket #901 - Subject: Kelp build-up - Location: cage-1 west face - Requested action:
    // inspect": a spaced dash, then a key of a word or three and its colon, parts fields
    // written on one line.
    let key_next = |k: usize| {
        let rest = input.get(k + 1..).unwrap_or("");
        let key = rest.split(':').next().unwrap_or("");
        rest.contains(':')
            && !key.trim().is_empty()
            && key.split_whitespace().count() <= 3
            && key
                .chars()
                .all(|c| c.is_alphabetic() || c == ' ' || c == '-')
    };
    let spaced = |k: usize| {
        k > 0
            && bytes[k - 1].is_ascii_whitespace()
            && bytes.get(k + 1).is_some_and(u8::is_ascii_whitespace)
    };
    let breaks: Vec<usize> = (0..bytes.len())
        .filter(|&k| {
            matches!(bytes[k], b'\n' | b';' | b'|')
                || (bytes[k] == b'/'
                    && k > 0
                    && bytes[k - 1].is_ascii_whitespace()
                    && keyed_after(k))
                || (bytes[k] == b'-' && spaced(k) && key_next(k))
        })
        .collect();
    let line_of = |it: &Item| {
        tokens
            .get(it.start)
            .map_or(0, |t| breaks.partition_point(|&b| b < t.start))
    };
    let mut out: Vec<Line> = Vec::new();
    let mut current = usize::MAX;
    for (i, it) in items.iter().enumerate() {
        let n = line_of(it);
        if n != current || out.is_empty() {
            current = n;
            out.push(Line {
                items: Vec::new(),
                colon: None,
            });
        }
        if let Some(line) = out.last_mut() {
            line.items.push(i);
        }
    }
    for line in &mut out {
        let is_colon = |k: usize| {
            let Some(t) = tokens.get(items[line.items[k]].start) else {
                return false;
            };
            let after_equals = k > 0
                && tokens
                    .get(items[line.items[k - 1]].end.saturating_sub(1))
                    .and_then(|p| input.get(p.end..t.start))
                    .is_some_and(|gap| gap.contains('='));
            input.get(t.start..t.end) == Some(":") || after_equals
        };
        // "detail=high" may read as one phrase: key and value in one item.
        let phrase_field = line.items.first().is_some_and(|&i| {
            let (Some(a), Some(b)) = (
                tokens.get(items[i].start),
                tokens.get(items[i].end.saturating_sub(1)),
            ) else {
                return false;
            };
            input.get(a.start..b.end).is_some_and(|s| s.contains('='))
        });
        if phrase_field {
            line.colon = Some(0);
            continue;
        }
        let Some(colon) = (0..line.items.len()).find(|&k| is_colon(k)) else {
            continue;
        };
        let key = &line.items[..colon];
        let short_key = (1..=4).contains(&key.len())
            && key.iter().any(|&i| tokens[items[i].start].word().is_some())
            && key
                .iter()
                .all(|&i| !matches!(items[i].sense, Sense::Comma | Sense::Stop));
        if short_key {
            line.colon = Some(colon);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::lexicon::Lexicon;
    use super::super::{normalise, numbers};
    use super::*;

    fn clauses(input: &str) -> Vec<Vec<Sense>> {
        let tokens = numbers::merge(normalise::tokenise(input));
        let mut items = Lexicon::new().scan(&tokens);
        split(&mut items, &tokens, input)
            .unwrap_or_default()
            .into_iter()
            .map(|c| c.items.into_iter().map(|it| it.sense).collect())
            .collect()
    }

    #[test]
    fn fields_join_the_inspection_wherever_they_stand() {
        let c =
            clauses("Region: east face, bottom band\nTask: inspect\nPattern: zigzag\nDate: 5/9");
        assert_eq!(c.len(), 1, "{c:?}");
        let has = |s: &dyn Fn(&Sense) -> bool| c[0].iter().any(s);
        assert!(has(&|s| matches!(s, Sense::Face(_))));
        assert!(has(&|s| matches!(s, Sense::Pattern(_))));
        assert!(
            !has(&|s| matches!(s, Sense::Number(_))),
            "the date is no work: {c:?}"
        );
    }

    #[test]
    fn steps_of_a_record_stay_apart_and_prose_is_no_record() {
        let c = clauses("Task 1: inspect the west face\nPattern: lawnmower\nTask 2: report");
        assert_eq!(c.len(), 2, "{c:?}");
        assert!(clauses("Inspect the east face: holes only").is_empty());
        let c = clauses("JOB: photo survey | AREA: west face | DETAIL: high");
        assert_eq!(c.len(), 1, "{c:?}");
        let c = clauses("mode=inspect; face=north; band=top; detail=high");
        assert_eq!(c.len(), 1, "{c:?}");
        assert!(clauses("inspect the north face. then report").is_empty());
    }
}
