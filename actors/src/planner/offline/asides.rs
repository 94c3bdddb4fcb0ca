//! What is said around the work, not as part of it: why ("because it covers better", "so I
//! can check the camera"), what for ("For the insurance assessment, ..."), who is spoken to
//! or speaks ("Morning Dev,", "this is Dr. Olsen"), the sign-off ("Cheers, Jen"), and remarks
//! on a value ("(minimum)", "detail" beside its level, "still" the adverb). Each pass marks
//! those words as filler, so that no slot reads them and no word of them is left over.

use aquachat_runtime::plan::DefectKind;

use super::lexicon::{Act, Item, Sense};
use super::normalise::Token;

/// "using a zigzag pattern because it covers better", "because the camera has a fairly
/// wide field of view", "hold 2 min for the diver to clear the area": the reason for the
/// work, to the next comma, when it names no work and no place of its own.
pub(super) fn reasons(items: &mut [Item], tokens: &[Token]) {
    let mut i = 0;
    while i < items.len() {
        let word = |k: usize| tokens.get(k).and_then(Token::word);
        // "while the divers clear the water", "until they're clear", "while our divers
        // work": someone else's doing.
        let others = |k: usize| {
            matches!(
                word(k),
                Some(
                    "the"
                        | "they"
                        | "theyre"
                        | "divers"
                        | "we"
                        | "crew"
                        | "boat"
                        | "our"
                        | "my"
                        | "i"
                        | "someone"
                )
            )
        };
        // "for the diver to ...", "for our crew to ...": someone else's doing, as a purpose.
        let for_someone = word(items[i].start) == Some("for")
            && matches!(word(items[i].end), Some("the" | "our" | "a" | "my"))
            && items
                .get(i + 2)
                .is_some_and(|it| it.sense == Sense::Context)
            && word(items.get(i + 2).map_or(0, |it| it.end)) == Some("to");
        // "so I can check the camera", "so we know where it is": what it is for.
        let so_that = word(items[i].start) == Some("so")
            && matches!(
                word(items[i].start + 1),
                Some("i" | "we" | "they" | "that" | "the")
            );
        // ("before we call the vet": someone else's doing, after the work.)
        // "hold 5 min then surface, I'll pick it up at the boat": what the speaker will do
        // after the work (not "I'll need you to ...": work for the vehicle).
        let after_comma = i > 0 && items[i - 1].sense == Sense::Comma;
        let speaker_will = after_comma
            && (matches!(word(items[i].start), Some("ill" | "theyll"))
                || (matches!(word(items[i].start), Some("i" | "we" | "they"))
                    && word(items[i].start + 1) == Some("will")));
        // "..., we already know it's dirty", "..., I know it's late": what the speaker knows,
        // said as the reason for the work as asked.
        let knows = after_comma
            && matches!(word(items[i].start), Some("i" | "we"))
            && (word(items[i].start + 1) == Some("know")
                || (word(items[i].start + 1) == Some("already")
                    && word(items[i].start + 2) == Some("know")));
        let because = matches!(word(items[i].start), Some("because" | "since"))
            || speaker_will
            || knows
            || so_that
            || (matches!(word(items[i].start), Some("while" | "until" | "before"))
                && others(items[i].end))
            || for_someone;
        if !because {
            i += 1;
            continue;
        }
        let end = items[i + 1..]
            .iter()
            .position(|it| matches!(it.sense, Sense::Comma | Sense::Stop | Sense::QuestionMark))
            .map_or(items.len(), |k| i + 1 + k);
        // (A verb in it is the reason's: "because it covers better"; and so is a defect the
        // command asks to look for anyway: "check for fouling and weed, because heavy growth
        // reduces water exchange".)
        let looked_for = |d: Sense| {
            items[..i]
                .iter()
                .chain(&items[end..])
                .any(|it| it.sense == d)
        };
        // ("while the boat passes": the boat is no place to go.)
        let said_around = |s: Sense| match s {
            Sense::Unknown | Sense::Verb { .. } | Sense::Base => true,
            Sense::Unsupported => speaker_will,
            Sense::Defect(_) => looked_for(s),
            _ => false,
        };
        let names_work = items[i + 1..end]
            .iter()
            .any(|it| !said_around(it.sense) && super::explain::carries_value(it.sense));
        let to_you = speaker_will
            && (items[i].start..items.get(end.saturating_sub(1)).map_or(0, |it| it.end))
                .any(|t| matches!(tokens.get(t).and_then(Token::word), Some("you" | "u")));
        if !names_work && !to_you {
            for it in &mut items[i..end] {
                it.sense = Sense::Filler;
            }
        }
        i = end;
    }
}

/// "Morning Dev,", "Hi Marcus", "Kyle - before you start ...", "Dag said ...", "Dr Olsen
/// again", "... bring it home. /Jogvan": a person spoken to or of, by name. A word the
/// lexicon does not know, written with a capital, greeted, signed, addressed at the start
/// or saying something.
pub(super) fn names(items: &mut [Item], tokens: &[Token], input: &str) {
    const BEFORE: &[&str] = &[
        "hi",
        "hello",
        "hey",
        "morning",
        "evening",
        "afternoon",
        "dear",
        "cheers",
        "thanks",
        "ta",
        "regards",
        "dr",
        "mr",
        "mrs",
        "ms",
        "from",
        "best",
        "night",
        "yo",
        "oi",
    ];
    const AFTER: &[&str] = &[
        "said", "says", "wants", "asked", "asks", "told", "reckons", "thinks", "again", "here",
    ];
    let text = |t: &Token| input.get(t.start..t.end).unwrap_or("");
    let capital = |t: &Token| text(t).chars().next().is_some_and(char::is_uppercase);
    let word_at = |k: usize| tokens.get(k).and_then(Token::word);
    let last_token = tokens.len().saturating_sub(1);
    for it in items.iter_mut() {
        let Some(tok) = tokens.get(it.start) else {
            continue;
        };
        if it.sense != Sense::Unknown || it.end != it.start + 1 || !capital(tok) {
            continue;
        }
        let before = it.start.checked_sub(1);
        let greeted = before
            .and_then(word_at)
            .is_some_and(|w| BEFORE.contains(&w));
        let speaks = word_at(it.end).is_some_and(|w| AFTER.contains(&w));
        // "Kyle - before ...", "Kyle, go ...": spoken to at the very start.
        let addressed = it.start == 0
            && input
                .get(tok.end..)
                .is_some_and(|rest| rest.trim_start().starts_with([',', '-', ':']));
        // "... home. /Jogvan", "..., Jen": the last word, set off from the rest.
        let signed = it.start == last_token
            && input
                .get(..tok.start)
                .is_some_and(|head| head.trim_end().ends_with(['/', ',', '-']));
        if greeted || speaks || addressed || signed {
            it.sense = Sense::Filler;
        }
    }
}

/// "Hello, this is Dr. Olsen, fish health.", "this is the site manager": who speaks, to the
/// end of the sentence, when it names no place, number or work ("this is the north face" is
/// no speaker).
pub(super) fn speaker(items: &mut [Item], tokens: &[Token]) {
    let word = |k: usize| {
        items
            .get(k)
            .and_then(|it| tokens.get(it.start))
            .and_then(Token::word)
    };
    // ... or what the document is: "This statement covers net integrity verification."
    let about = |k: usize| {
        matches!(
            word(k),
            Some("covers" | "describes" | "concerns" | "sets" | "defines")
        )
    };
    let Some(this) = (0..items.len()).find(|&k| {
        word(k) == Some("this")
            && (word(k + 1) == Some("is") || about(k + 2))
            && (k == 0
                || matches!(
                    items[k - 1].sense,
                    Sense::Comma | Sense::Stop | Sense::Filler
                ))
    }) else {
        return;
    };
    // (The stop of "Dr." ends no sentence.)
    let title = |k: usize| matches!(word(k), Some("dr" | "mr" | "mrs" | "ms" | "st" | "capt"));
    let end = (this + 2..items.len())
        .find(|&k| items[k].sense == Sense::Stop && !title(k - 1))
        .unwrap_or(items.len());
    // ("covers" is the description's verb, not work.)
    let names_nothing = (this + 2..end).all(|k| {
        let it = &items[k];
        (k == this + 2 && about(k))
            || matches!(
                it.sense,
                Sense::Unknown | Sense::Defect(DefectKind::Any) | Sense::Comma | Sense::Stop
            )
            || !super::explain::carries_value(it.sense)
    });
    if names_nothing && end < items.len() {
        for it in &mut items[this..end] {
            it.sense = Sense::Filler;
        }
    }
}

/// "For the insurance assessment, please capture ...", "For the health audit, I'd like a
/// photo ...": what the work is for, opening a sentence and set off by a comma. It names the
/// job the steps after it do, not a job of its own.
pub(super) fn purpose(items: &mut [Item], tokens: &[Token]) {
    let words: Vec<Option<&str>> = items
        .iter()
        .map(|it| tokens.get(it.start).and_then(Token::word))
        .collect();
    let word = |k: usize| words.get(k).copied().flatten();
    let mut k = 0;
    while k < items.len() {
        let opens = k == 0 || items[k - 1].sense == Sense::Stop;
        // ("for the insurance" is one phrase of the lexicon.)
        let phrase = items[k].end > items[k].start + 1;
        let for_the = word(k) == Some("for")
            && (phrase
                || matches!(
                    word(k + 1),
                    Some("the" | "a" | "an" | "our" | "this" | "my" | "their")
                ));
        if !(opens && for_the) {
            k += 1;
            continue;
        }
        let body = if phrase { k + 1 } else { k + 2 };
        let Some(comma) = (body..items.len()).find(|&j| {
            matches!(
                items[j].sense,
                Sense::Comma | Sense::Stop | Sense::QuestionMark
            )
        }) else {
            return;
        };
        let job_only = items[body..comma].iter().all(|it| {
            matches!(
                it.sense,
                Sense::Unknown
                    | Sense::Context
                    | Sense::Defect(DefectKind::Any)
                    | Sense::Verb {
                        act: Act::Inspect | Act::Detect,
                        ..
                    }
            ) || !super::explain::carries_value(it.sense)
        });
        let then_work = items[comma].sense == Sense::Comma && comma + 1 < items.len();
        if job_only && then_work && comma > body {
            for it in &mut items[k..comma] {
                it.sense = Sense::Filler;
            }
        }
        k = comma + 1;
    }
}

/// "at 0.5 m standoff (minimum)", "standoff 10 m (maximum)": a remark that the value is at
/// the site's limit, not a setting of its own.
pub(super) fn limit_remarks(items: &mut [Item], tokens: &[Token]) {
    let word = |it: &Item| tokens.get(it.start).and_then(Token::word);
    for k in 2..items.len() {
        let remark = matches!(
            word(&items[k]),
            Some("minimum" | "maximum" | "min" | "max" | "limit" | "the limit")
        ) && items[k].end == items[k].start + 1;
        let set_off = items[k - 1].sense == Sense::Comma
            && items
                .get(k + 1)
                .is_none_or(|a| matches!(a.sense, Sense::Comma | Sense::Stop));
        let after_value = matches!(
            items[k - 2].sense,
            Sense::Length(_) | Sense::Number(_) | Sense::Distance
        );
        // ("2.5 m clearance minimum": the remark after the value's cue word.)
        let after_cue = matches!(items[k - 1].sense, Sense::Distance | Sense::Length(_))
            && items
                .get(k + 1)
                .is_none_or(|a| matches!(a.sense, Sense::Comma | Sense::Stop | Sense::Conn(_)));
        if remark && ((set_off && after_value) || after_cue) {
            items[k].sense = Sense::Filler;
        }
    }
}

/// "the bottom band still needs a pass": "still" the adverb. A picture is "a still", "two
/// stills", "take a still", "stills every metre".
pub(super) fn still_adverb(items: &mut [Item], tokens: &[Token]) {
    let word = |it: &Item| tokens.get(it.start).and_then(Token::word);
    for k in 0..items.len() {
        if word(&items[k]) != Some("still") || items[k].sense != Sense::Image {
            continue;
        }
        let counted = k.checked_sub(1).is_some_and(|b| {
            matches!(
                items[b].sense,
                Sense::Article | Sense::Number(_) | Sense::Take
            ) || matches!(word(&items[b]), Some("a" | "one" | "another"))
        });
        let spaced = items
            .get(k + 1)
            .is_some_and(|a| a.sense == Sense::Every || word(a) == Some("of"));
        if !counted && !spaced {
            items[k].sense = Sense::Filler;
        }
    }
}

/// "nrml detail", "Detail: normal": "detail" beside the level it names is the noun, not a
/// careful look of its own (which would make every "normal detail" a high one).
pub(super) fn detail_noun(items: &mut [Item], tokens: &[Token]) {
    for k in 0..items.len() {
        let bare = items[k].end == items[k].start + 1
            && matches!(
                tokens.get(items[k].start).and_then(Token::word),
                Some("detail" | "det" | "dtl")
            );
        if !bare {
            continue;
        }
        let level_at = |j: usize| {
            items
                .get(j)
                .is_some_and(|it| matches!(it.sense, Sense::Detail(_)))
        };
        let comma_at = |j: usize| items.get(j).is_some_and(|it| it.sense == Sense::Comma);
        let before = k.checked_sub(1).is_some_and(level_at);
        let after = level_at(k + 1) || (comma_at(k + 1) && level_at(k + 2));
        if before || after {
            items[k].sense = Sense::Filler;
        }
    }
}

/// "Best,\nSiobhan", "Cheers, Dave", "Ta, Rob": the sign-off on the last line of a message.
pub(super) fn sign_off(items: &mut [Item], tokens: &[Token], input: &str) {
    const SIGN_OFFS: &[&str] = &[
        "best",
        "regards",
        "cheers",
        "thanks",
        "thank",
        "ta",
        "br",
        "kind",
        "yours",
        "thx",
        "rgds",
        "sincerely",
    ];
    let body = input.trim_end();
    let Some(last_break) = body.rfind('\n') else {
        return;
    };
    // The sign-off may take two lines ("Best,\nSiobhan").
    let from = body[..last_break]
        .trim_end()
        .rfind('\n')
        .filter(|&b| {
            let line = body[b + 1..last_break].trim().to_lowercase();
            line.split(|c: char| !c.is_alphanumeric())
                .next()
                .is_some_and(|w| SIGN_OFFS.contains(&w))
                && line.split_whitespace().count() <= 3
        })
        .unwrap_or(last_break);
    let tail: Vec<usize> = (0..items.len())
        .filter(|&i| tokens.get(items[i].start).is_some_and(|t| t.start > from))
        .collect();
    let first = tail
        .first()
        .and_then(|&i| tokens.get(items[i].start))
        .and_then(Token::word);
    let short = tail.len() <= 5;
    let signs = first.is_some_and(|w| SIGN_OFFS.contains(&w)) || (from != last_break);
    if short && signs {
        for i in tail {
            items[i].sense = Sense::Filler;
        }
    }
}
