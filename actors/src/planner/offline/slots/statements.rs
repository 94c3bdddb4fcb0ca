//! Statements: clauses that tell how things are, or what someone did or saw, rather than
//! order work ("the kelp has been building up on the west side", "we found a tear last week",
//! "I'm seeing gill issues", "the water looks lovely today"). `references` folds a statement
//! into the order that leans on it, or hears it as context.

use super::super::frame::Frame;
use super::super::lexicon::Sense;
use super::super::normalise::Token;
use super::{Reader, quiet};

/// "the salmon were jumping near the east side", "we have seen a hole in the west side":
/// a subject, then is/are/was/been/have, no verb of an order before it, and nothing said of
/// how to inspect or how deep to stay (then it is the work: "the standoff is 2 m"). "Is
/// there ...?" opens with its verb: a question. Or "Seal spotted near the pen", "we replaced
/// a panel on the east face last week": no verb of an order, and words that tell of the farm.
pub(super) fn is_statement(r: &Reader, f: &Frame) -> bool {
    let be = (0..r.items.len()).find(|&i| r.sense(i) == Some(Sense::Be));
    let word = |i: usize| {
        r.items
            .get(i)
            .and_then(|it| r.tokens.get(it.start))
            .and_then(Token::word)
    };
    // "we're seeing damage", "a hole was found", "there's a seal circling the pen": the verb
    // after is what was happening.
    let told_of = |i: usize| {
        be.is_some_and(|b| {
            (r.next(b) == Some(i) && word(i).is_some_and(|w| w.ends_with("ed")))
                || (i > b && word(i).is_some_and(|w| w.ends_with("ing")))
        })
    };
    // "I am needing the vehicle to hold at ...": an order after the verb is still one.
    // "the water looks lovely", "the net seems heavy on the east side": how a thing looks,
    // said of it (an order to look has no -s).
    let state = |i: usize| {
        // (Not "wants the north face looked at": that asks for a look.)
        i > 0
            && matches!(
                word(i),
                Some("looks" | "seems" | "appears" | "looked" | "seemed")
            )
            && !matches!(word(i + 1), Some("at" | "over" | "into"))
    };
    let ordered = |range: std::ops::Range<usize>, weak: bool| {
        range.into_iter().any(|i| match r.sense(i) {
            Some(Sense::Verb { weak: w, .. }) => (weak || !w) && !told_of(i) && !state(i),
            Some(Sense::Take | Sense::Surface) => true,
            _ => false,
        })
    };
    let n = r.items.len();
    // "we're", "that's", "there's": the subject is in the word (written "were", "thats").
    // "You are instructed to move to ...", "you are to hold": an order, said to the pilot.
    let to_you = |b: usize| b > 0 && matches!(word(b - 1), Some("you" | "u"));
    let with_subject = |b: usize| {
        (b > 0 && !to_you(b))
            || matches!(
                word(b),
                Some(
                    "were"
                        | "weve"
                        | "theyre"
                        | "thats"
                        | "theres"
                        | "ive"
                        | "theyve"
                        | "hes"
                        | "shes"
                )
            )
    };
    // "next task is to check the north face": the task is an order.
    let is_to_do = be.is_some_and(|b| {
        r.next(b).is_some_and(|t| {
            r.sense(t) == Some(Sense::To)
                && r.next(t)
                    .is_some_and(|v| matches!(r.sense(v), Some(Sense::Verb { .. })))
        })
    });
    // "the vehicle should be recovered to the base", "is to be moved": an order in the
    // passive, no statement.
    let passive_order = be.is_some_and(|b| {
        b > 0
            && matches!(
                word(b - 1),
                Some("should" | "must" | "to" | "shall" | "will" | "needs" | "can")
            )
            && word(b + 1).is_some_and(|w| w.ends_with("ed"))
    });
    let subject_then_be = !is_to_do
        && !passive_order
        && be.is_some_and(|b| with_subject(b) && !ordered(0..b, true) && !ordered(b..n, false));
    // Not "there's a seal circling the pen": what the seal does is no pattern to fly.
    let pattern_told = f.manner.pattern.as_ref().is_some_and(|p| {
        be.is_some()
            && r.tokens
                .get(p.span.0)
                .and_then(Token::word)
                .is_some_and(|w| w.ends_with("ing"))
    });
    let how = (f.manner.pattern.is_some() && !pattern_told)
        || f.manner.detail.is_some()
        || f.quantities.standoff.is_some()
        || f.quantities.every.is_some()
        || f.quantities.closest.is_some()
        || f.quantities.close.is_some()
        || f.quantities.max_depth.is_some()
        || f.quantities.min_depth.is_some();
    // "I want a photo of the south face" asks for a picture.
    let asks_picture = f.verbs.take || f.verbs.image.is_some();
    // "Fish look happy", "the salmon seem calm": the fish, the weather, people doing
    // something, said before any order (an order has no subject).
    // ("Some of the fish near the west side look stressed": the fish, where they are, then
    // the verb.)
    let first = (0..n).find(|&i| {
        !quiet(r.items[i].sense) && !matches!(word(i), Some("some" | "most" | "many" | "of"))
    });
    let context_subject = first.is_some_and(|i| {
        let verb = (i + 1..n).find(|&j| {
            !matches!(r.sense(j), Some(Sense::Face(_) | Sense::Side)) && !quiet(r.items[j].sense)
        });
        (r.sense(i) == Some(Sense::Context) || matches!(word(i), Some("fish" | "salmon")))
            && verb.is_some_and(|j| {
                matches!(r.sense(j), Some(Sense::Verb { .. })) && !r.comma_between(i, j)
            })
    });
    // The subject opens the clause after a greeting or an apology: "Hi, sorry, we found
    // ...".
    let s0 = (0..n)
        .find(|&i| {
            r.items[i].sense != Sense::Comma
                && word(i).is_some()
                && !matches!(
                    word(i),
                    Some(
                        "hi" | "hello"
                            | "hey"
                            | "sorry"
                            | "ok"
                            | "okay"
                            | "so"
                            | "well"
                            | "um"
                            | "uh"
                            | "oh"
                            | "yeah"
                            | "morning"
                            | "look"
                            | "right"
                    )
                )
        })
        .unwrap_or(0);
    // "I noticed seals around the pen", "we found a tear last week": what someone saw.
    let saw = word(s0).is_some_and(|w| {
        matches!(
            w,
            "i" | "we" | "they" | "he" | "she" | "someone" | "somebody" | "divers"
        )
    }) && r.items.get(s0 + 1).is_some_and(|it| {
        matches!(it.sense, Sense::Verb { .. })
            && r.tokens
                .get(it.start)
                .and_then(Token::word)
                .is_some_and(|w| w.ends_with("ed") || matches!(w, "saw" | "found" | "seen"))
    });
    // "I'm seeing gill issues", "we're tracking rubbing marks": what someone is doing (not
    // "I'm going to need", "I'm looking for holes": asking).
    // (Not "I'm trying to practise: move to x=10 ...": an order follows.)
    let doing = matches!(word(s0), Some("im" | "were" | "weve" | "ive"))
        && !ordered(s0 + 2..n, true)
        && word(s0 + 1).is_some_and(|w| {
            w.ends_with("ing")
                && !matches!(
                    w,
                    "going"
                        | "needing"
                        | "wanting"
                        | "hoping"
                        | "asking"
                        | "looking"
                        | "requesting"
                        | "planning"
                        | "wondering"
                        | "thinking"
                )
        });
    let looks_so = (0..n).any(state) && !ordered(0..n, true);
    // "I'll check the pictures tonight", "we will sort out the logbook": the speaker's own
    // plans (not "I'll need you to inspect ...": an order follows).
    let future = (matches!(word(s0), Some("ill" | "theyll"))
        || (matches!(word(s0), Some("i" | "we" | "they")) && word(s0 + 1) == Some("will")))
        && !ordered(s0 + 1..n, false);
    // "east and west already inspected last night", "1. North face done": work told as done
    // (no order after it in the clause).
    let done_word = |i: usize| {
        matches!(
            word(i),
            Some("done" | "finished" | "completed" | "complete" | "covered")
        ) || (i > 0 && word(i - 1) == Some("already") && word(i).is_some_and(|w| w.ends_with("ed")))
    };
    // (Not "once you've finished it, do the same": a time; not "the day is finished": no
    // place.)
    let when = |i: usize| {
        (i.saturating_sub(3)..i).any(|k| {
            matches!(
                word(k),
                Some("once" | "when" | "after" | "until" | "if" | "before")
            )
        })
    };
    // (Nor "... finished it, do the same on ...": work follows.)
    let work_after = |i: usize| {
        (i + 1..n).any(|k| {
            matches!(
                r.sense(k),
                Some(
                    Sense::Verb { .. }
                        | Sense::Take
                        | Sense::Same
                        | Sense::Again
                        | Sense::Pattern(_)
                )
            )
        })
    };
    let done = f.has_region()
        && (0..n).any(|i| done_word(i) && !when(i) && !work_after(i))
        && !(0..n)
            .any(|i| !done_word(i) && matches!(r.sense(i), Some(Sense::Verb { weak: false, .. })))
        && f.verbs.image.is_none()
        && !f.verbs.take;
    // "what time is the feed boat coming in tomorrow?", "are the divers going down?": a
    // question of what someone else is doing (not "is the net holding up on the east
    // side?": the net, asked about).
    let others_doing = f.discourse.question
        && be.is_some_and(|b| {
            // (Not "is it called fouling?": a defect's name is no doing.)
            let verb = (b + 1..n).find(|&i| {
                word(i).is_some_and(|w| w.ends_with("ing"))
                    && matches!(
                        r.sense(i),
                        Some(Sense::Verb { .. } | Sense::Unknown | Sense::Filler)
                    )
            });
            verb.is_some_and(|v| {
                let subject = b + 1..v;
                v > b + 1
                    && told_of(v)
                    && !matches!(word(v), Some("looking" | "holding"))
                    && subject.clone().all(|k| {
                        !matches!(
                            word(k),
                            Some(
                                "you" | "u" | "ya" | "rov" | "vehicle" | "drone" | "robot" | "sub"
                            )
                        )
                    })
                    && subject.clone().any(|k| {
                        matches!(
                            r.sense(k),
                            Some(Sense::Context | Sense::Unknown | Sense::Base)
                        )
                    })
                    && subject.into_iter().all(|k| {
                        !matches!(r.sense(k), Some(Sense::Net | Sense::Pen | Sense::Face(_)))
                    })
            })
        });
    // "The feed barge skipper mentioned the net looked like it was bulging near the surface",
    // "Yesterday's footage showed green growth", "The net crew mended the tear": a subject,
    // then a verb in the past, and no order after it. (Not "the damaged area needs a look":
    // a word in -ed after an article alone qualifies a noun.)
    let past = |i: usize| {
        // (Not "seaweed": a word the lexicon reads as a value.)
        let plain = matches!(
            r.sense(i),
            Some(Sense::Unknown | Sense::Filler | Sense::Context | Sense::Verb { .. })
        );
        plain
            && word(i).is_some_and(|w| {
                // ("proceed", "need", "feed": no past.)
                (w.len() > 4 && w.ends_with("ed") && !w.ends_with("eed"))
                    || matches!(
                        w,
                        "saw"
                            | "found"
                            | "had"
                            | "heard"
                            | "said"
                            | "showed"
                            | "shown"
                            | "told"
                            | "got"
                            | "went"
                            | "came"
                            | "took"
                            | "made"
                            | "broke"
                            | "tore"
                            | "fell"
                            | "thought"
                            | "knew"
                            | "sent"
                            | "grew"
                            | "ran"
                            | "spotted"
                            | "seen"
                    )
            })
    };
    let asking = |i: usize| {
        matches!(
            word(i),
            Some(
                "please"
                    | "pls"
                    | "plz"
                    | "kindly"
                    | "can"
                    | "could"
                    | "would"
                    | "will"
                    | "you"
                    | "need"
                    | "needs"
                    | "want"
                    | "wants"
                    | "like"
                    | "require"
                    | "requires"
                    | "get"
                    | "have"
            )
        )
    };
    let past_told = (s0 + 1..n).find(|&i| past(i)).is_some_and(|v| {
        let subject = s0..v;
        // ("Last month's inspection showed ...": a word for the work, after the words that
        // say whose, is a noun; one that opens the clause is an order.)
        let opening = subject
            .clone()
            .find(|&k| !matches!(r.sense(k), Some(Sense::Article | Sense::Filler)));
        subject.clone().all(|k| {
            let noun = Some(k) != opening && matches!(r.sense(k), Some(Sense::Verb { .. }));
            !asking(k)
                && (noun
                    || !matches!(
                        r.sense(k),
                        Some(Sense::Verb { .. } | Sense::Take | Sense::Be | Sense::Unsupported)
                    ))
        }) && subject.clone().any(|k| {
            !matches!(
                r.sense(k),
                Some(Sense::Article | Sense::Filler | Sense::Comma)
            )
        })
            // ("... bulging near the surface": the surface is a place there, not an order.)
            && !(v + 1..n).any(|i| match r.sense(i) {
            Some(Sense::Verb { weak, .. }) => !weak && !told_of(i) && !state(i),
            Some(Sense::Take) => true,
            _ => false,
        })
    });
    let told = others_doing
        || !f.discourse.question
            && (subject_then_be
                || context_subject
                || saw
                || past_told
                || doing
                || looks_so
                || future
                || done)
            && !how
            && !asks_picture;
    // ("The lights on the barge flickered": a structure the site lacks, told of, no order.)
    let reported = !f.discourse.question
        && f.verbs.acts.is_empty()
        && !f.verbs.take
        && f.verbs.image.is_none()
        && (!f.discourse.context.is_empty() || f.scope.unmodelled.is_some())
        && !how;
    told || reported
}
