//! Headings of work orders and checklists: "Work order WO-2291.", "Step 1:", "Final step:",
//! "Items: (1) ... (2) ...", "Task 3 -". They frame the work and name none of it, so their
//! words and numbers become filler before anything reads a number as a depth or a count.

use super::asides;
use super::lexicon::{Act, Conn, Item, Sense};
use super::normalise::Token;

/// Words that head a numbered step or name a ticket.
const HEADS: &[&str] = &[
    "procedure",
    "qa",
    "amendment",
    "revision",
    "rev",
    "check",
    "point",
    "step",
    "steps",
    "item",
    "items",
    "task",
    "tasks",
    "stage",
    "phase",
    "ticket",
    "wo",
    "ref",
    "order",
    "job",
    "checklist",
    "sop",
    "case",
    "request",
    "section",
    "clause",
    "para",
    "paragraph",
    "annex",
];

/// Marks headings as filler.
pub(super) fn apply(items: &mut [Item], tokens: &[Token], input: &str) {
    title(items, tokens, input);
    title_line(items, tokens, input);
    lead_ins(items, tokens, input);
    asides::reasons(items, tokens);
    asides::purpose(items, tokens);
    each_pass(items, tokens);
    framing(items, tokens, input);
    dates(items, tokens, input);
    asides::sign_off(items, tokens, input);
    asides::names(items, tokens, input);
    asides::speaker(items, tokens);
    asides::detail_noun(items, tokens);
    asides::still_adverb(items, tokens);
    asides::limit_remarks(items, tokens);
    let word = |it: &Item| {
        (it.end == it.start + 1)
            .then(|| tokens.get(it.start).and_then(Token::word))
            .flatten()
    };
    // How many "1)", "2)" markers the command holds.
    let inline_markers = items
        .iter()
        .filter(|it| {
            matches!(it.sense, Sense::Number(v) if v.fract() == 0.0 && (1.0..=20.0).contains(&v))
                && tokens
                    .get(it.start)
                    .is_some_and(|t| input.as_bytes().get(t.end) == Some(&b')'))
        })
        .count();
    inline_lists(items, tokens, input);
    standoff_shorthand(items, tokens, input);
    for i in 0..items.len() {
        // "TICKET #A-2209", "ref STM-0412": a short code may stand between head and number.
        let code = usize::from(
            items.get(i + 1).is_some_and(|c| {
                matches!(c.sense, Sense::Article | Sense::Unknown)
                    && word(c).is_some_and(|w| w.len() <= 4)
            }) && items
                .get(i + 2)
                .is_some_and(|n| matches!(n.sense, Sense::Number(_))),
        );
        let number_next = items
            .get(i + 1 + code)
            .is_some_and(|n| matches!(n.sense, Sense::Number(_)));
        // "Step 1", "WO 2291", "task 3": the head and its number, when one number follows.
        let two_numbers = items
            .get(i + 2 + code)
            .is_some_and(|n| matches!(n.sense, Sense::Number(_)));
        if number_next
            && !two_numbers
            // "work order 7781": a phrase ending in a head word heads too.
            && tokens
                .get(items[i].end.saturating_sub(1))
                .and_then(Token::word)
                .is_some_and(|w| HEADS.contains(&w))
            // ("Section 2" names a part of the order: "section" is a part of a face too.)
            && matches!(
                items[i].sense,
                Sense::Unknown | Sense::Filler | Sense::Context | Sense::Area
            )
        {
            for it in &mut items[i..i + 2 + code] {
                it.sense = Sense::Filler;
            }
            ticket_title(items, i + 2 + code);
            continue;
        }
        // "1. inspect ...", "(2) inspect ...": a list number opening a step, right before
        // its verb. Not "standoff 1.5, report": a number after a word is that word's.
        let opens = i == 0
            || matches!(
                items[i - 1].sense,
                Sense::Comma | Sense::Stop | Sense::Filler
            );
        // (Not "point 10, 10, 2, hold ...": the last of a list of numbers.)
        let comma_next = items.get(i + 1).is_some_and(|n| n.sense == Sense::Comma);
        let after_number = items[..i]
            .iter()
            .rev()
            .find(|b| !matches!(b.sense, Sense::Comma | Sense::Stop))
            .is_some_and(|b| matches!(b.sense, Sense::Number(_) | Sense::Length(_)));
        let verb_next = !(comma_next && after_number)
            && items[i + 1..]
                .iter()
                .find(|n| !matches!(n.sense, Sense::Stop | Sense::Comma))
                .is_some_and(|n| {
                    matches!(n.sense, Sense::Verb { .. } | Sense::Take)
                    // "2. Surface.", "3. Capture.": marked as a list number ("2 pics" is a
                    // count).
                    || (matches!(n.sense, Sense::Surface | Sense::Image)
                        && tokens
                            .get(items[i].start)
                            .is_some_and(|t| input.as_bytes().get(t.end) == Some(&b'.')))
                });
        // "2) photo", "4. home": a list number opening its line, whatever follows; and
        // "1) pen 2) top band east face 3) report": list numbers inline.
        let bytes = input.as_bytes();
        let inline_list = inline_markers >= 2
            && tokens
                .get(items[i].start)
                .is_some_and(|t| bytes.get(t.end) == Some(&b')'))
            && matches!(items[i].sense, Sense::Number(v) if v.fract() == 0.0 && (1.0..=20.0).contains(&v));
        // Each item of an inline list is a step of its own: its number ends the one before.
        if inline_list {
            items[i].sense = Sense::Stop;
            continue;
        }
        let listed = tokens.get(items[i].start).is_some_and(|t| {
            let before = input[..t.start].trim_end_matches([' ', '\t']);
            let line_start = before.is_empty() || before.ends_with('\n');
            let marked = matches!(bytes.get(t.end), Some(b')' | b'.'))
                && bytes.get(t.end + 1).is_none_or(u8::is_ascii_whitespace);
            line_start && marked
        });
        if opens && (verb_next || listed) && matches!(items[i].sense, Sense::Number(_)) {
            items[i].sense = Sense::Filler;
        }
    }
    // (After the heads: "Ticket NM-1043" is a head and its code.)
    codes(items, tokens, input);
}

/// "Work order WO-8887 (cage-1 net inspection). 1) hold ...": what a ticket is about, up to
/// the end of its sentence, when the steps follow in sentences of their own. It names the
/// job; the steps say the work.
fn ticket_title(items: &mut [Item], from: usize) {
    let Some(len) = items
        .get(from..)
        .and_then(|rest| rest.iter().position(|it| it.sense == Sense::Stop))
    else {
        return;
    };
    let title = from..from + len;
    let steps_follow = items.get(from + len + 1..).is_some_and(|rest| {
        rest.iter()
            .any(|it| matches!(it.sense, Sense::Verb { .. } | Sense::Take))
    });
    let plain = items[title.clone()].iter().enumerate().all(|(k, it)| {
        let after_pen = k > 0 && matches!(items[from + k - 1].sense, Sense::Pen | Sense::Net);
        matches!(
            it.sense,
            Sense::Comma
                | Sense::Article
                | Sense::Filler
                | Sense::Be
                | Sense::Context
                | Sense::Pen
                | Sense::Net
                | Sense::PenPlural
                | Sense::Domain
                | Sense::Unknown
                | Sense::Vehicle
                | Sense::Verb {
                    act: Act::Inspect,
                    ..
                }
        ) || (after_pen && matches!(it.sense, Sense::Number(_)))
    });
    if steps_follow && plain {
        for it in &mut items[title] {
            it.sense = Sense::Filler;
        }
    }
}

/// Words that frame a command rather than say it: "Right, ..." opening it, a radio "break"
/// between two calls, the "four" of "all four faces".
fn framing(items: &mut [Item], tokens: &[Token], input: &str) {
    let word = |it: &Item| tokens.get(it.start).and_then(Token::word);
    let punct = |k: Option<&Item>| k.is_none_or(|k| matches!(k.sense, Sense::Comma | Sense::Stop));
    for i in 0..items.len() {
        let (before, after) = (i.checked_sub(1).map(|k| &items[k]), items.get(i + 1));
        // "Right, ...", "Grand job. Right, back to base": opening a sentence.
        let opening_right = (i == 0 || before.is_some_and(|b| b.sense == Sense::Stop))
            && word(&items[i]) == Some("right")
            && after.is_some_and(|a| a.sense == Sense::Comma);
        // "..., break, report ...".
        let radio_break = word(&items[i]) == Some("break") && punct(before) && punct(after);
        // Unpunctuated, "get a photo break report your findings": the break ends a call.
        let spoken_break = word(&items[i]) == Some("break")
            && !punct(before)
            && before.is_some_and(|b| b.sense != Sense::Negation)
            && after.is_some_and(|a| matches!(a.sense, Sense::Verb { .. } | Sense::Take));
        // "quick! get to ...", "quick, hover ...": hurry, not a quick look.
        let hurry = matches!(word(&items[i]), Some("quick" | "quickly" | "fast"))
            && punct(before)
            && after.is_some_and(|a| matches!(a.sense, Sense::Comma | Sense::Stop));
        // "the west one", "ROV one": a number that names, not counts ("west 1, north 5" is
        // a point: no article before its direction).
        // ("except the middle one": a band named so too.)
        let the_face = i >= 2
            && matches!(
                items[i - 1].sense,
                Sense::Face(_) | Sense::Band(_) | Sense::Part(_)
            )
            && items[i - 2].sense == Sense::Article;
        // "one shot per metre": the spacing, not a count of pictures.
        let one_per = after.is_some_and(|a| a.sense == Sense::Image)
            && items.get(i + 2).is_some_and(|e| e.sense == Sense::Every);
        let naming_one = matches!(items[i].sense, Sense::Number(v) if v == 1.0)
            && (the_face || one_per || before.is_some_and(|b| b.sense == Sense::Vehicle));
        let all_four = matches!(items[i].sense, Sense::Number(v) if v == 4.0)
            && before.is_some_and(|b| b.sense == Sense::All)
            && after.is_some_and(|a| a.sense == Sense::Side);
        // "no, make that ...": the "no" is part of the correction, not a negation of what
        // follows.
        let no_correction = items[i].sense == Sense::Negation
            && word(&items[i]) == Some("no")
            && after.is_some_and(|a| a.sense == Sense::Correction);
        // "send the ROV round the north face", "at around eight feet": a preposition, or
        // about that much; not all the way round.
        let next_content = items[i + 1..].iter().find(|a| a.sense != Sense::Article);
        let round_word = matches!(word(&items[i]), Some("round" | "around" | "roon"))
            && items[i].end == items[i].start + 1
            && items[i].sense == Sense::AllFaces;
        let preposition = round_word
            && next_content.is_some_and(|a| {
                matches!(
                    a.sense,
                    Sense::Face(_) | Sense::Number(_) | Sense::Length(_) | Sense::Duration(_)
                )
            });
        // "inspect the net in depth one meter": a depth, not a thorough look.
        let in_depth = matches!(items[i].sense, Sense::Detail(_))
            && tokens.get(items[i].start).and_then(Token::word) == Some("in")
            && after.is_some_and(|a| matches!(a.sense, Sense::Number(_) | Sense::Length(_)));
        // "rtb n surface", "holes n weed": "n" typed for "and" between two of a kind.
        let work = |a: Option<&Item>| {
            a.is_some_and(|a| {
                matches!(
                    a.sense,
                    Sense::Verb { .. }
                        | Sense::Surface
                        | Sense::Take
                        | Sense::Defect(_)
                        | Sense::Image
                        | Sense::Base
                )
            })
        };
        let n_and = word(&items[i]) == Some("n")
            && items[i].end == items[i].start + 1
            && work(before)
            && work(after);
        // "Barge to ROV, ...": who calls whom, opening a radio call.
        let caller = (i == 0 || punct(before))
            && items[i].end == items[i].start + 1
            && after.is_some_and(|a| a.sense == Sense::To)
            && items.get(i + 2).is_some_and(|v| v.sense == Sense::Vehicle);
        // "ROV one, Topside, ...", "Topside out": the station calling, not the place to go.
        let named_vehicle = |k: usize| {
            items.get(k).is_some_and(|v| v.sense == Sense::Vehicle)
                || (k > 0
                    && matches!(items[k].sense, Sense::Number(_) | Sense::Filler)
                    && items[k - 1].sense == Sense::Vehicle)
        };
        let station = word(&items[i]) == Some("topside")
            && items[i].end == items[i].start + 1
            && ((i >= 2
                && before.is_some_and(|b| b.sense == Sense::Comma)
                && named_vehicle(i - 2))
                || (after
                    .and_then(word)
                    .is_some_and(|w| matches!(w, "out" | "over"))
                    && punct(items.get(i + 2))));
        // "Pen check complete? Negative. Inspect ...": a question the caller answers himself,
        // no, asks for nothing.
        let answered_no = matches!(word(&items[i]), Some("negative" | "no" | "nope"))
            && before.is_some_and(|b| b.sense == Sense::QuestionMark)
            && punct(after);
        // "Inspect east. No. South.": a correction said in sentences of a word.
        let no_sentence = matches!(word(&items[i]), Some("no" | "nope" | "negative"))
            && before.is_some_and(|b| b.sense == Sense::Stop)
            && after.is_some_and(|a| a.sense == Sense::Stop)
            && items.get(i + 2).is_some_and(|n| {
                matches!(
                    n.sense,
                    Sense::Face(_) | Sense::Band(_) | Sense::Part(_) | Sense::Pattern(_)
                )
            });
        // "... Zigzag. 0.8 off. High.": a bare "high" among settings is the detail.
        let lone_high = matches!(word(&items[i]), Some("high" | "hi"))
            && items[i].end == items[i].start + 1
            && i > 0
            && punct(before)
            && punct(after)
            && items[..i].iter().any(|b| {
                matches!(
                    b.sense,
                    Sense::Pattern(_) | Sense::Distance | Sense::Length(_) | Sense::Band(_)
                )
            });
        // "you look for everything: holes, growing, weed": every kind of defect, not every face.
        let everything = matches!(word(&items[i]), Some("everything" | "anything"))
            && before.is_some_and(|b| {
                b.sense == Sense::For
                    || matches!(
                        b.sense,
                        Sense::Verb {
                            act: Act::Detect,
                            ..
                        }
                    )
            });
        if everything {
            // ("everything: holes, growing, weed" lists them.)
            let listed = items[i + 1..]
                .iter()
                .take_while(|n| !matches!(n.sense, Sense::Stop | Sense::QuestionMark))
                .any(|n| matches!(n.sense, Sense::Defect(_)));
            items[i].sense = if listed {
                Sense::Filler
            } else {
                Sense::Defect(aquachat_runtime::plan::DefectKind::Any)
            };
            continue;
        }
        if lone_high {
            items[i].sense = Sense::Detail(aquachat_runtime::plan::Detail::High);
            continue;
        }
        if no_sentence {
            items[i - 1].sense = Sense::Comma;
            items[i + 1].sense = Sense::Comma;
            continue;
        }
        if answered_no {
            let start = items[..i - 1]
                .iter()
                .rposition(|b| matches!(b.sense, Sense::Stop | Sense::QuestionMark))
                .map_or(0, |k| k + 1);
            for b in &mut items[start..i] {
                b.sense = Sense::Filler;
            }
            items[i].sense = Sense::Filler;
            continue;
        }
        // "top first", "north first then east": the order of the regions named, not a
        // region of its own nor a new step.
        // ("South first please.": a please may come between.)
        let first_next = after.is_some_and(|a| a.sense == Sense::Conn(Conn::First))
            && items[i + 2..]
                .iter()
                .find(|n| n.sense != Sense::Filler)
                .is_none_or(|n| {
                    matches!(
                        n.sense,
                        Sense::Comma | Sense::Stop | Sense::Conn(_) | Sense::QuestionMark
                    )
                });
        // "then do the north face top band too", "the east face as well": the same work,
        // said again of another place.
        let too = matches!(word(&items[i]), Some("too") | Some("well"))
            && (word(&items[i]) == Some("too") || before.and_then(word) == Some("as"))
            && before.is_some_and(|b| !matches!(b.sense, Sense::Be | Sense::Negation))
            && punct(after);
        // ", both 1 m off", "all 2 m off": for every inspection said so far; and "helix at
        // 1.5 m each" (the settings before it).
        let to_all = (matches!(word(&items[i]), Some("both" | "all" | "each"))
            && punct(before)
            && after.is_some_and(|a| matches!(a.sense, Sense::Length(_))))
            || (word(&items[i]) == Some("each")
                && punct(after)
                && before.is_some_and(|b| {
                    matches!(
                        b.sense,
                        Sense::Length(_) | Sense::Pattern(_) | Sense::Detail(_)
                    )
                }));
        // "thanks x": a kiss closing a message, not the x axis.
        let kiss = word(&items[i]) == Some("x")
            && items[i + 1..]
                .iter()
                .all(|a| matches!(a.sense, Sense::Stop | Sense::Comma | Sense::QuestionMark));
        // "go there and take one": a picture; "and another one": another of the same.
        let lone_one = matches!(items[i].sense, Sense::Number(v) if v == 1.0)
            && tokens
                .get(items[i].start)
                .and_then(|t| input.get(t.start..t.end))
                .is_some_and(|w| w.eq_ignore_ascii_case("one"))
            && punct(after);
        let take_one = lone_one && before.is_some_and(|b| b.sense == Sense::Take);
        // "and another one", "take another one" (the phrase "take another" is the picture).
        let last_word = |b: &Item| {
            b.end
                .checked_sub(1)
                .and_then(|k| tokens.get(k))
                .and_then(Token::word)
        };
        let another_one = lone_one
            && before.is_some_and(|b| b.sense == Sense::Again || last_word(b) == Some("another"));
        // "Hi, quick one: ...": a quick request, not a quick look at one thing.
        let quick_one = word(&items[i]) == Some("quick")
            && after.is_some_and(|a| matches!(a.sense, Sense::Number(v) if v == 1.0))
            && punct(before);
        if quick_one {
            items[i + 1].sense = Sense::Filler;
        }
        if opening_right
            || radio_break
            || all_four
            || no_correction
            || hurry
            || naming_one
            || kiss
            || quick_one
            || preposition
            || caller
            || station
        {
            items[i].sense = Sense::Filler;
        }
        if all_four {
            items[i - 1].sense = Sense::AllFaces;
        }
        if in_depth {
            items[i].sense = Sense::Depth;
        }
        if spoken_break {
            items[i].sense = Sense::Stop;
        }
        if take_one {
            items[i].sense = Sense::Image;
        }
        if another_one {
            items[i].sense = Sense::Filler;
        }
        if n_and {
            items[i].sense = Sense::Conn(Conn::And);
        }
        let first_of = match items[i].sense {
            Sense::Face(face) if first_next => Some(Sense::FaceFirst(face)),
            Sense::Band(band) if first_next => Some(Sense::BandFirst(band)),
            _ => None,
        };
        if too {
            items[i].sense = Sense::Same;
        }
        if to_all {
            items[i].sense = Sense::ToAll;
        }
        // "each one with a standoff of 2.5 m": every inspection, not a picture every metre.
        let each_one = word(&items[i]) == Some("each")
            && items.get(i + 1).is_some_and(|n| {
                matches!(n.sense, Sense::Number(v) if v == 1.0)
                    && tokens
                        .get(n.start)
                        .and_then(|t| input.get(t.start..t.end))
                        .is_some_and(|w| w.eq_ignore_ascii_case("one"))
            })
            && items
                .get(i + 2)
                .and_then(word)
                .is_some_and(|w| matches!(w, "with" | "at" | "in"));
        // "S top ctr zz 3m", "W all bnds": a compass letter opening a terse order is a face;
        // "E fc top L", "btm R": a letter after a band is a part.
        let letter = (items[i].end == items[i].start + 1)
            .then(|| word(&items[i]))
            .flatten()
            .filter(|w| w.len() == 1);
        let shape_next = items.get(i + 1).is_some_and(|a| {
            matches!(
                a.sense,
                Sense::Band(_) | Sense::Part(_) | Sense::Side | Sense::All | Sense::AllFaces
            )
        });
        let opens = i == 0
            || punct(i.checked_sub(1).map(|k| &items[k]))
            // "insp N top", "chk veg W bot": after the verb or what to look for, too.
            || i.checked_sub(1).is_some_and(|k| {
                matches!(
                    items[k].sense,
                    Sense::Verb { .. } | Sense::Defect(_) | Sense::Pattern(_)
                )
            });
        // "then same again on the W", "skip W, do the rest": a letter alone after "the" or
        // an exception, ending its phrase.
        let named_alone = i > 0
            && (word(&items[i - 1]) == Some("the")
                || matches!(items[i - 1].sense, Sense::Except | Sense::Negation))
            && punct(items.get(i + 1));
        let face_letter = match letter {
            Some("n") => Some(aquachat_runtime::plan::Face::North),
            Some("e") => Some(aquachat_runtime::plan::Face::East),
            Some("s") => Some(aquachat_runtime::plan::Face::South),
            Some("w") => Some(aquachat_runtime::plan::Face::West),
            _ => None,
        };
        if let (Some(face), true, Sense::Unknown | Sense::Filler) = (
            face_letter,
            (opens && shape_next) || named_alone,
            items[i].sense,
        ) {
            items[i].sense = Sense::Face(face);
        }
        let after_band = i > 0
            && matches!(
                items[i - 1].sense,
                Sense::Band(_) | Sense::Side | Sense::Face(_)
            );
        let part_letter = match letter {
            Some("l") => Some(aquachat_runtime::plan::Part::Left),
            Some("r") => Some(aquachat_runtime::plan::Part::Right),
            Some("c") => Some(aquachat_runtime::plan::Part::Center),
            _ => None,
        };
        if let (Some(part), true, Sense::Unknown | Sense::Filler) =
            (part_letter, after_band, items[i].sense)
        {
            items[i].sense = Sense::Part(part);
        }
        // "position November five, Echo minus four": the radio alphabet's N before a number
        // (the month otherwise).
        if word(&items[i]) == Some("november")
            && items
                .get(i + 1)
                .is_some_and(|n| matches!(n.sense, Sense::Number(_)))
        {
            items[i].sense = Sense::Face(aquachat_runtime::plan::Face::North);
        }
        // "whole net, auto, 2m, any": any defect, in a list of settings.
        if word(&items[i]) == Some("any")
            && items[i].end == items[i].start + 1
            && punct(i.checked_sub(1).map(|k| &items[k]))
            && punct(items.get(i + 1))
            && i > 0
        {
            items[i].sense = Sense::Defect(aquachat_runtime::plan::DefectKind::Any);
        }
        if each_one {
            items[i].sense = Sense::ToAll;
            items[i + 1].sense = Sense::Filler;
        }
        if let Some(first) = first_of {
            items[i].sense = first;
            items[i + 1].sense = Sense::Filler;
        }
    }
}

/// "the north face twice, once at 3 m and once at 1 m", "two times, first time far, five
/// meter, second time near, one meter": each pass its own settings. Read as the first pass,
/// then the second said as "again": "the north face at 3 m. Again at 1 m".
fn each_pass(items: &mut [Item], tokens: &[Token]) {
    let word = |it: &Item| tokens.get(it.start).and_then(Token::word);
    let last_word = |it: &Item| {
        it.end
            .checked_sub(1)
            .and_then(|k| tokens.get(k))
            .and_then(Token::word)
    };
    let Some(twice) = items.iter().position(|it| {
        it.sense == Sense::Twice
            || (matches!(it.sense, Sense::Number(v) if v == 2.0)
                && tokens.get(it.end).and_then(Token::word) == Some("times"))
    }) else {
        return;
    };
    let marks: Vec<usize> = (twice + 1..items.len())
        .filter(|&k| {
            matches!(word(&items[k]), Some("once" | "first" | "second"))
                || matches!(last_word(&items[k]), Some("time"))
                    && matches!(word(&items[k]), Some("first" | "second"))
                // "one with spiral and one with lawnmower"
                || (matches!(items[k].sense, Sense::Number(v) if v == 1.0)
                    && matches!(
                        tokens.get(items[k].end).and_then(Token::word),
                        Some("with" | "at" | "from" | "in" | "using")
                    ))
        })
        .collect();
    // "first at 3 m standoff, then at 1 m standoff".
    let then_after =
        |a: usize| (a + 1..items.len()).find(|&k| items[k].sense == Sense::Conn(Conn::Then));
    let (first, second) = match marks[..] {
        [a, b] => (a, b),
        [a] if word(&items[a]) == Some("first") => match then_after(a) {
            Some(b) => (a, b),
            None => return,
        },
        _ => return,
    };
    items[twice].sense = Sense::Filler;
    items[first].sense = Sense::Filler;
    items[second].sense = Sense::Again;
    // The pass said second starts a step of its own.
    if let Some(k) = (first + 1..second)
        .rev()
        .find(|&k| matches!(items[k].sense, Sense::Comma | Sense::Conn(_)))
    {
        items[k].sense = Sense::Stop;
    }
}

/// "SO 1.5", "SO 2m": the standoff in a pilot's shorthand, in capitals before its number
/// ("so" is a word too: "so 2 photos").
fn standoff_shorthand(items: &mut [Item], tokens: &[Token], input: &str) {
    for k in 0..items.len().saturating_sub(1) {
        let (Some(a), Some(b)) = (tokens.get(items[k].start), tokens.get(items[k + 1].start))
        else {
            continue;
        };
        let spaced = input
            .get(a.end..b.start)
            .is_some_and(|g| g.trim().is_empty());
        if input.get(a.start..a.end) == Some("SO")
            && spaced
            && matches!(items[k + 1].sense, Sense::Number(_) | Sense::Length(_))
        {
            items[k].sense = Sense::Distance;
        }
    }
}

/// "IR-22", "WO-6001", "TC-14", "NM-1042": two to four capitals joined to a number by a
/// hyphen name a ticket or a card, and are no quantity ("N-8", "E-3", "NE-4" are compass
/// words, so they stay).
fn codes(items: &mut [Item], tokens: &[Token], input: &str) {
    for k in 0..items.len().saturating_sub(1) {
        let (code, number) = (&items[k], &items[k + 1]);
        let (Some(a), Some(b)) = (tokens.get(code.start), tokens.get(number.start)) else {
            continue;
        };
        let letters = input.get(a.start..a.end).unwrap_or("");
        let capitals =
            (2..=4).contains(&letters.len()) && letters.chars().all(|c| c.is_ascii_uppercase());
        let hyphen = input.get(a.end..b.start) == Some("-");
        // ("IR" is also Spanish for "go".)
        let compass = matches!(
            code.sense,
            Sense::Face(_) | Sense::Corner2(..) | Sense::Axis(_) | Sense::Depth
        );
        if !compass
            && code.end == code.start + 1
            && capitals
            && hyphen
            && matches!(number.sense, Sense::Number(_))
        {
            items[k].sense = Sense::Filler;
            items[k + 1].sense = Sense::Filler;
        }
    }
}

/// "Steps: 1. inspect the south face 2. inspect the west face 3. report", "Tasks: (a)
/// inspect ..., (b) report, (c) surface": markers of an inline list, two or more in order,
/// each ending the step before it.
fn inline_lists(items: &mut [Item], tokens: &[Token], input: &str) {
    let bytes = input.as_bytes();
    let text = |it: &Item| {
        tokens
            .get(it.start)
            .and_then(|t| input.get(t.start..t.end))
            .unwrap_or("")
    };
    let after = |it: &Item| tokens.get(it.start).and_then(|t| bytes.get(t.end).copied());
    let before = |it: &Item| {
        tokens
            .get(it.start)
            .and_then(|t| t.start.checked_sub(1))
            .and_then(|b| bytes.get(b).copied())
    };
    let work_next = |k: usize| {
        items[k + 1..]
            .iter()
            .find(|n| !matches!(n.sense, Sense::Comma | Sense::Stop))
            .is_some_and(|n| {
                matches!(
                    n.sense,
                    Sense::Verb { .. } | Sense::Take | Sense::Surface | Sense::Image
                )
            })
    };
    // "2. inspect": a number, a full stop, a space and work, not opening a line (those are
    // read as list numbers already).
    let dotted: Vec<usize> = (0..items.len())
        .filter(|&k| {
            matches!(items[k].sense, Sense::Number(v) if v.fract() == 0.0 && (1.0..=20.0).contains(&v))
                && after(&items[k]) == Some(b'.')
                && work_next(k)
        })
        .collect();
    // "(b) report": a letter in parentheses, or before one.
    let lettered: Vec<usize> = (0..items.len())
        .filter(|&k| {
            let t = text(&items[k]);
            t.len() == 1
                && t.chars()
                    .all(|c| ('a'..='h').contains(&c.to_ascii_lowercase()))
                && after(&items[k]) == Some(b')')
                && matches!(before(&items[k]), Some(b'(' | b' ' | b'\n') | None)
        })
        .collect();
    let in_order = |marks: &[usize], value: &dyn Fn(usize) -> Option<u32>| {
        marks.len() >= 2
            && marks
                .windows(2)
                .all(|w| matches!((value(w[0]), value(w[1])), (Some(a), Some(b)) if b == a + 1))
    };
    let number = |k: usize| match items[k].sense {
        Sense::Number(v) => Some(v as u32),
        _ => None,
    };
    let letter = |k: usize| {
        text(&items[k])
            .chars()
            .next()
            .map(|c| c.to_ascii_lowercase() as u32)
    };
    let mut marks = Vec::new();
    if in_order(&dotted, &number) {
        marks.extend(dotted.iter().copied());
    }
    if in_order(&lettered, &letter) {
        marks.extend(lettered.iter().copied());
    }
    for k in marks {
        items[k].sense = Sense::Stop;
    }
}

/// "2025-01-20", "03.10.2025", "02/05/2025": numbers joined by date separators, with no
/// space between, are a date and no quantity.
fn dates(items: &mut [Item], tokens: &[Token], input: &str) {
    let joined = |a: &Token, b: &Token| {
        a.end == b.start
            || (b.start == a.end + 1
                && matches!(input.as_bytes().get(a.end), Some(b'/' | b'.' | b'-')))
    };
    let mut k = 0;
    while k < items.len() {
        let run_end = (k..items.len())
            .take_while(|&j| {
                matches!(items[j].sense, Sense::Number(_))
                    && (j == k
                        || tokens
                            .get(items[j - 1].start)
                            .zip(tokens.get(items[j].start))
                            .is_some_and(|(a, b)| joined(a, b)))
            })
            .count();
        // (Not "go to -15/-15/4": no date is negative.)
        let signed = items[k..k + run_end]
            .iter()
            .any(|it| matches!(it.sense, Sense::Number(v) if v < 0.0));
        if run_end >= 3 && !signed {
            for it in &mut items[k..k + run_end] {
                it.sense = Sense::Filler;
            }
        }
        k += run_end.max(1);
    }
}

/// "Post-storm damage survey\n1. Inspect the whole net ...", "Quick look\n1) ...": a first
/// line with no colon (or one that ends it), above a numbered list, names the job the steps
/// do. It is framing when it names no measure and no place the steps do not name too ("Kelp
/// check - south side" above "1. Inspect south face top band").
fn title_line(items: &mut [Item], tokens: &[Token], input: &str) {
    let Some(line_end) = input.find('\n') else {
        return;
    };
    let rest = input[line_end + 1..].trim_start();
    let numbered = rest.starts_with("1.") || rest.starts_with("1)") || rest.starts_with("(1)");
    let first = &input[..line_end];
    // ("Net survey - band by band:" ends in the colon that opens the list.)
    let first_line = first.trim_end().trim_end_matches(':');
    if !numbered || first_line.contains(':') || first_line.split_whitespace().count() > 7 {
        return;
    }
    let head: Vec<usize> = (0..items.len())
        .filter(|&i| {
            tokens
                .get(items[i].start)
                .is_some_and(|t| t.end <= line_end)
        })
        .collect();
    // ("Kelp check - south side": a place the steps name too is the job's, not more work.)
    let steps_name = |s: Sense| {
        items
            .iter()
            .skip_while(|it| tokens.get(it.start).is_none_or(|t| t.end <= line_end))
            .any(|it| it.sense == s)
    };
    let names_work = head.iter().any(|&i| {
        let place = matches!(
            items[i].sense,
            Sense::Face(_) | Sense::Band(_) | Sense::Part(_)
        );
        // (A bare number in a title is an id or a date: "cage-1", "(week 12)".)
        (place && !steps_name(items[i].sense))
            || matches!(
                items[i].sense,
                Sense::Length(_)
                    | Sense::Duration(_)
                    | Sense::Base
                    | Sense::Unsupported
                    | Sense::Surface
            )
    });
    if !names_work {
        for i in head {
            items[i].sense = Sense::Filler;
        }
    }
}

/// "We'd like to monitor it: please inspect the east face middle and bottom bands", "Here's
/// the job: ...": a sentence that only leads in to what follows its colon (a light verb,
/// "it" or "this", no place, number or defect of its own) says nothing the order after it
/// does not.
fn lead_ins(items: &mut [Item], tokens: &[Token], input: &str) {
    let is_colon = |it: &Item| {
        tokens
            .get(it.start)
            .is_some_and(|t| input.get(t.start..t.end) == Some(":"))
    };
    for c in 0..items.len() {
        if !is_colon(&items[c]) {
            continue;
        }
        let start = items[..c]
            .iter()
            .rposition(|it| matches!(it.sense, Sense::Stop | Sense::QuestionMark))
            .map_or(0, |k| k + 1);
        let clause = &items[start..c];
        let light = clause.iter().all(|it| match it.sense {
            Sense::Verb { weak, .. } => weak,
            s => !super::explain::carries_value(s),
        });
        let has_verb = clause
            .iter()
            .any(|it| matches!(it.sense, Sense::Verb { .. }));
        let work_follows = items[c + 1..]
            .iter()
            .take_while(|it| !matches!(it.sense, Sense::Stop | Sense::QuestionMark))
            .any(|it| matches!(it.sense, Sense::Verb { weak: false, .. }));
        if light && has_verb && work_follows && start < c {
            for it in &mut items[start..c] {
                it.sense = Sense::Filler;
            }
        }
    }
}

/// "Pre-harvest check, per SOP: ...", "Today: ...": a title before the command's first
/// colon, when it names no place, number or defect (then it is the work: "North face:
/// holes").
fn title(items: &mut [Item], tokens: &[Token], input: &str) {
    // "Subject: weekly net check": an email's subject line names the job; the body asks.
    let subject = tokens
        .first()
        .and_then(Token::word)
        .is_some_and(|w| matches!(w, "subject" | "re" | "fw" | "fwd" | "title" | "emne"))
        && tokens
            .get(1)
            .is_some_and(|t| input.get(t.start..t.end) == Some(":"));
    if subject {
        let line_end = input.find('\n').unwrap_or(input.len());
        let body_has_work = input.len() > line_end + 1;
        if body_has_work {
            for it in items.iter_mut() {
                if tokens.get(it.start).is_some_and(|t| t.end <= line_end) {
                    it.sense = Sense::Filler;
                }
            }
            return;
        }
    }
    let Some(colon) = tokens
        .iter()
        .take(12)
        .position(|t| input.get(t.start..t.end) == Some(":"))
    else {
        return;
    };
    let head = items.iter().take_while(|it| it.end <= colon);
    // Words read only as misspellings count as unknown; and the title of a check may name
    // work the vehicle does not do ("Pre-harvest check:") without asking for it.
    let check = head.clone().any(|it| {
        matches!(
            it.sense,
            Sense::Verb {
                act: Act::Inspect,
                ..
            }
        )
    });
    // "Insurer wants a snapshot from each face: ..." asks for pictures, "Next waypoint: ..."
    // for a place to go (not "Photos for the claim: go to ..., take a picture", where the
    // steps say it).
    let pictures = |it: &Item| matches!(it.sense, Sense::Image | Sense::Take | Sense::PointWord);
    // ("Take two photos: one at north 4 ..., one at north -4 ...": the steps are the pictures.)
    let steps_take_pictures = items
        .iter()
        .skip_while(|it| it.end <= colon)
        .any(|it| pictures(it) || it.sense == Sense::Again);
    let asks_picture = head.clone().any(pictures) && !steps_take_pictures;
    let plain = !asks_picture
        && head.clone().enumerate().all(|(k, it)| {
            // ("Points for the survey:": the work's word after the first is a noun.)
            let named_work = k > 0
                && matches!(
                    it.sense,
                    Sense::Verb {
                        act: Act::Inspect | Act::Detect,
                        ..
                    }
                );
            it.fuzzy
                || named_work
                // "Reposition: south face" moves; "Pre-harvest check:" names the job.
            || matches!(
                it.sense,
                Sense::Unknown
                    | Sense::Verb {
                        weak: true,
                        act: Act::Inspect | Act::Detect,
                    }
            )
                || (check && it.sense == Sense::Unsupported)
                || !super::explain::carries_value(it.sense)
        });
    let n = head.count();
    if plain && items.len() > n + 1 {
        for it in &mut items[..n] {
            it.sense = Sense::Filler;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::lexicon::Lexicon;
    use super::super::{normalise, numbers};
    use super::*;

    fn senses(input: &str) -> Vec<Sense> {
        let tokens = numbers::merge(normalise::tokenise(input));
        let mut items = Lexicon::new().scan(&tokens);
        apply(&mut items, &tokens, input);
        items.iter().map(|it| it.sense).collect()
    }

    #[test]
    fn headings_are_filler_and_the_work_is_not() {
        let s = senses("Pre-harvest check, per SOP: inspect the net");
        assert!(
            s.iter()
                .take(5)
                .all(|s| *s == Sense::Filler || *s == Sense::Comma),
            "{s:?}"
        );
        let s = senses("Work order WO-2291. Step 1: inspect the east face");
        assert!(!s.iter().any(|s| matches!(s, Sense::Number(_))), "{s:?}");
        // The ticket's title names the job, not a step of it.
        let s = senses("Work order WO-8887 (cage-1 net inspection). 1) hold for 9 minutes.");
        assert!(
            !s.iter().any(|s| matches!(
                s,
                Sense::Verb {
                    act: Act::Inspect,
                    ..
                }
            )),
            "{s:?}"
        );
        // A title names no place: "North face:" is the work.
        let s = senses("North face: holes");
        assert!(s.iter().any(|s| matches!(s, Sense::Face(_))), "{s:?}");
        // A number with an owner stays a number.
        for owned in [
            "cage 2, inspect it",
            "inspect the north face, standoff 1.5, report",
        ] {
            let s = senses(owned);
            assert!(
                s.iter().any(|s| matches!(s, Sense::Number(_))),
                "{owned}: {s:?}"
            );
        }
        let s = senses("1. inspect the east face. 2. hold for 10 s");
        assert!(!s.iter().any(|s| matches!(s, Sense::Number(_))), "{s:?}");
    }
}
