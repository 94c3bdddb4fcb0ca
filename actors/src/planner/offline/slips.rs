//! Speech-to-text slips: words written for others that sound alike ("inspect the east
//! phase four holes", "take a photo and than go home", "right the report"), and the one
//! word whose sense its neighbour decides ("all faces but the north"). Each is respelt only
//! where the written word makes no sense in a command and the word it stands for does, so
//! later passes see what the operator said.

use super::normalise::{TokKind, Token};
use super::numbers::cardinal;

fn word_at(tokens: &[Token], i: usize) -> Option<&str> {
    tokens.get(i).and_then(Token::word)
}

fn is_number(tokens: &[Token], i: usize) -> bool {
    match tokens.get(i).map(|t| &t.kind) {
        Some(TokKind::Num(_)) => true,
        Some(TokKind::Word(w)) => cardinal(w).is_some(),
        _ => false,
    }
}

/// Rewrites the slips in `tokens`.
pub(super) fn respell(mut tokens: Vec<Token>) -> Vec<Token> {
    for i in 0..tokens.len() {
        let word = if two_as_to(&tokens, i) || too_before_callee(&tokens, i) {
            "to"
        } else if four_as_for(&tokens, i) {
            "for"
        } else if than_as_then(&tokens, i) {
            "then"
        } else if write_as_right(&tokens, i) {
            "right"
        } else if right_as_write(&tokens, i) {
            "write"
        } else if but_as_except(&tokens, i) {
            "except"
        } else if y_as_and(&tokens, i) {
            "and"
        } else if be_as_letter(&tokens, i) {
            "b"
        } else if word_at(&tokens, i) == Some("an") && order_verb_at(&tokens, i + 1) {
            // "back tae base an surface": Scots and fast typing's "and" (no article comes
            // before a verb).
            "and"
        } else if word_at(&tokens, i) == Some("n") && i > 0 && order_verb_at(&tokens, i + 1) {
            // "go to pen n take a pic": texting's "and" (a compass N is read before a
            // number or a face word, never before a verb).
            "and"
        } else if word_at(&tokens, i) == Some("sea") && sea_as_see(&tokens, i) {
            "see"
        } else if word_at(&tokens, i) == Some("bak") {
            "back"
        } else if word_at(&tokens, i) == Some("holds")
            && i.checked_sub(1)
                .is_some_and(|k| word_at(&tokens, k) == Some("for"))
        {
            // "check the south face for holds": what is looked for, not a pause.
            "holes"
        } else if word_at(&tokens, i) == Some("ban")
            && i.checked_sub(1).is_some_and(|k| {
                matches!(
                    word_at(&tokens, k),
                    Some("top" | "middle" | "mid" | "bottom" | "lower" | "upper")
                )
            })
        {
            // "the north phase bottom ban": the band, its last letter lost.
            "band"
        } else if let Some(word) = scots(word_at(&tokens, i)) {
            word
        } else if word_at(&tokens, i) == Some("tae") {
            // Scots "tae" is "to" (and "too"): "back tae base", "doon tae the bottom".
            "to"
        } else {
            continue;
        };
        tokens[i].kind = TokKind::Word(word.into());
    }
    tokens
}

/// Scots spellings a pilot writes as spoken ("check the west face fur holes", "efter the
/// lawnmower, dae the same, baith at 2 m", "hud it at the pen").
fn scots(word: Option<&str>) -> Option<&'static str> {
    Some(match word? {
        "fur" => "for",
        "efter" => "after",
        "baith" => "both",
        "dae" => "do",
        "hud" => "hold",
        "oot" => "out",
        "doon" => "down",
        "roond" => "round",
        _ => return None,
    })
}

/// A verb an order opens with, written where a slip stands before it ("an surface", "n take
/// a pic", "than come home").
fn order_verb_at(tokens: &[Token], i: usize) -> bool {
    matches!(
        word_at(tokens, i),
        Some(
            "take"
                | "grab"
                | "get"
                | "gie"
                | "go"
                | "come"
                | "surface"
                | "report"
                | "hold"
                | "wait"
                | "check"
                | "inspect"
                | "then"
                | "head"
                | "snap"
                | "return"
                | "bring"
        )
    )
}

/// "i want to sea the left side", "can you sea if": the verb "see" after what wants or can,
/// before what is seen.
fn sea_as_see(tokens: &[Token], i: usize) -> bool {
    let wants = i.checked_sub(1).is_some_and(|k| {
        matches!(
            word_at(tokens, k),
            Some("to" | "can" | "could" | "lets" | "u" | "you" | "me" | "us")
        )
    });
    let seen = matches!(
        word_at(tokens, i + 1),
        Some("the" | "if" | "whether" | "what" | "how" | "it" | "where")
    );
    wants && seen
}

/// "four holes": "for holes" (a count of defects means nothing to a plan); "hold four thirty
/// seconds", "hold four one minute": "for" after a verb of waiting, before a number.
fn four_as_for(tokens: &[Token], i: usize) -> bool {
    let four = word_at(tokens, i) == Some("four")
        || matches!(tokens.get(i).map(|t| &t.kind), Some(TokKind::Num(v)) if *v == 4.0);
    let waiting = i.checked_sub(1).is_some_and(|k| {
        matches!(
            word_at(tokens, k),
            Some("hold" | "wait" | "hover" | "stay" | "pause" | "sit" | "loiter")
        )
    });
    // Not "wait four eight zero seconds": radio digits, one at a time.
    let digit = |k: usize| {
        word_at(tokens, k)
            .and_then(cardinal)
            .is_some_and(|v| v < 10.0)
    };
    let radio = digit(i + 1) && (digit(i + 2) || word_at(tokens, i + 1) == Some("zero"));
    four && ((waiting && is_number(tokens, i + 1) && !radio) || defect_follows(tokens, i + 1))
}

fn defect_follows(tokens: &[Token], i: usize) -> bool {
    matches!(
        word_at(tokens, i),
        Some(
            "hole"
                | "holes"
                | "tears"
                | "tear"
                | "rips"
                | "damage"
                | "damages"
                | "fouling"
                | "biofouling"
                | "defects"
                | "gaps"
                | "weed"
                | "weeds"
                | "algae"
                | "growth"
                | "issues"
                | "problems"
                | "kelp"
                | "vegetation"
                | "seaweed"
                | "marine"
                | "any"
                | "breaches"
                | "damaged"
                | "dmg"
                | "wholes"
        )
    )
}

/// "go two the north face", "go two ten north five east": "to" after a verb of going,
/// before a place or a coordinate ("two ten" is no number: radio digits are one digit each).
fn two_as_to(tokens: &[Token], i: usize) -> bool {
    let going = i.checked_sub(1).is_some_and(|k| {
        matches!(
            word_at(tokens, k),
            Some("go" | "head" | "move" | "come" | "back" | "return" | "get" | "proceed")
        )
    });
    let place = matches!(
        word_at(tokens, i + 1),
        Some(
            "the" | "base" | "home" | "dock" | "north" | "east" | "south" | "west" | "pen" | "cage"
        )
    );
    let coordinate = is_number(tokens, i + 1)
        && !matches!(word_at(tokens, i + 2), Some(w) if super::numbers::is_unit(w));
    // "go 2 pen": typed as a digit too.
    let two = matches!(word_at(tokens, i), Some("two" | "too"))
        || (matches!(tokens.get(i).map(|t| &t.kind), Some(TokKind::Num(v)) if *v == 2.0) && place);
    two && going && (place || coordinate)
}

/// "topside too rov": a radio call's "to" before the station called.
fn too_before_callee(tokens: &[Token], i: usize) -> bool {
    word_at(tokens, i) == Some("too")
        && matches!(
            word_at(tokens, i + 1),
            Some("rov" | "vehicle" | "topside" | "control")
        )
}

/// "and than go home", "than surface", "take a picture than come home": "then" where no
/// comparison can be ("more than", "other than", "rather than" have their word before; an
/// order's verb follows no comparison).
fn than_as_then(tokens: &[Token], i: usize) -> bool {
    let compared = i.checked_sub(1).is_some_and(|k| {
        matches!(
            word_at(tokens, k),
            Some(
                "rather"
                    | "other"
                    | "more"
                    | "less"
                    | "better"
                    | "closer"
                    | "deeper"
                    | "further"
                    | "longer"
                    | "sooner"
                    | "later"
            )
        )
    });
    word_at(tokens, i) == Some("than")
        && (i.checked_sub(1).is_none_or(|k| {
            word_at(tokens, k) == Some("and") || !matches!(tokens[k].kind, TokKind::Word(_))
        }) || (!compared && order_verb_at(tokens, i + 1)))
}

/// "the write part of the south face": "right" before a word for a part of a face.
fn write_as_right(tokens: &[Token], i: usize) -> bool {
    word_at(tokens, i) == Some("write")
        && matches!(
            word_at(tokens, i + 1),
            Some(
                "part" | "side" | "section" | "hand" | "third" | "corner" | "half" | "end" | "edge"
            )
        )
}

/// "and right the report", "right up the findings": "write" before what is written.
fn right_as_write(tokens: &[Token], i: usize) -> bool {
    let written = |k: usize| {
        matches!(
            word_at(tokens, k),
            Some("report" | "findings" | "results" | "summary" | "notes" | "it" | "them")
        )
    };
    word_at(tokens, i) == Some("right")
        && (word_at(tokens, i + 1) == Some("up")
            || written(i + 1)
            || (matches!(
                word_at(tokens, i + 1),
                Some("the" | "a" | "an" | "my" | "our" | "your" | "down")
            ) && written(i + 2)))
}

/// "all faces but the north", "everything but the middle band" (however "everything" is
/// spelt): "but" after the whole net is an exception, not a new clause.
fn but_as_except(tokens: &[Token], i: usize) -> bool {
    let whole = i
        .checked_sub(1)
        .and_then(|k| word_at(tokens, k))
        .is_some_and(|w| {
            matches!(
                w,
                "all" | "faces" | "sides" | "walls" | "bands" | "net" | "around" | "round" | "pen"
            ) || (w.starts_with("ev") && w.ends_with("thing"))
        });
    let place = matches!(
        word_at(tokens, i + 1),
        Some(
            "the"
                | "north"
                | "east"
                | "south"
                | "west"
                | "top"
                | "middle"
                | "mid"
                | "bottom"
                | "upper"
                | "lower"
                | "left"
                | "right"
                | "centre"
                | "center"
        )
    );
    // "every band of the east face but the top": all of something, then what is not.
    let of_all = i
        .checked_sub(1)
        .and_then(|k| word_at(tokens, k))
        .is_some_and(|w| {
            matches!(
                w,
                "face" | "side" | "wall" | "band" | "part" | "parts" | "depths"
            )
        })
        && (i.saturating_sub(6)..i).any(|k| {
            matches!(
                word_at(tokens, k),
                Some("every" | "all" | "whole" | "entire" | "each")
            )
        });
    word_at(tokens, i) == Some("but") && (whole || of_all) && place
}

/// "go to pen be", "cage bee": speech-to-text's letter B naming a pen.
fn be_as_letter(tokens: &[Token], i: usize) -> bool {
    matches!(word_at(tokens, i), Some("be" | "bee"))
        && i.checked_sub(1)
            .is_some_and(|k| matches!(word_at(tokens, k), Some("pen" | "cage" | "net" | "merd")))
}

/// "revisa la cara east por holes, y después vuelve": Spanish "and" (the y axis takes a
/// number: "x 3 y 4").
fn y_as_and(tokens: &[Token], i: usize) -> bool {
    word_at(tokens, i) == Some("y")
        && tokens.get(i + 1).is_some_and(|t| {
            t.word().is_some_and(|w| {
                w.chars().count() > 1
                    && cardinal(w).is_none()
                    && !matches!(w, "minus" | "negative" | "is" | "equals")
            })
        })
}

#[cfg(test)]
mod tests {
    use super::super::normalise::tokenise;
    use super::*;

    fn respelt(s: &str) -> String {
        respell(tokenise(s))
            .iter()
            .map(|t| match &t.kind {
                TokKind::Word(w) => w.clone(),
                TokKind::Num(v) => v.to_string(),
                _ => ",".into(),
            })
            .collect::<Vec<_>>()
            .join(" ")
    }

    #[test]
    fn slips_are_respelt_where_the_written_word_makes_no_sense() {
        for (said, meant) in [
            ("check four holes", "check for holes"),
            ("hold four thirty seconds", "hold for thirty seconds"),
            ("hold four one minute", "hold for one minute"),
            ("go two ten north", "go to ten north"),
            ("go two the base", "go to the base"),
            (
                "take a photo and than go home",
                "take a photo and then go home",
            ),
            ("than surface", "then surface"),
            (
                "take a picture than come home",
                "take a picture then come home",
            ),
            ("i want to sea the left side", "i want to see the left side"),
            (
                "go to east face n wait 1 min",
                "go to east face and wait 1 min",
            ),
            ("hud it fur a minute", "hold it for a minute"),
            (
                "check the south face for holds",
                "check the south face for holes",
            ),
            (
                "go to the north phase bottom ban",
                "go to the north phase bottom band",
            ),
            ("the write part", "the right part"),
            ("and right the report", "and write the report"),
            ("right up the findings", "write up the findings"),
            ("all faces but north", "all faces except north"),
            (
                "evrything but the middle band",
                "evrything except the middle band",
            ),
            ("y despues vuelve", "and despues vuelve"),
        ] {
            assert_eq!(respelt(said), meant, "{said}");
        }
        for kept in [
            "hold four minutes",
            "go two metres north",
            "no more than 3 m",
            "rather than go home",
            "the sea state",
            "sea lice on the net",
            "hold for 30 s then holds",
            "the right part",
            "the right side of the report",
            "four pictures",
            "inspect the net but skip the top",
            "go to x 3 y 4 depth 2",
            "x 3 y minus 4",
        ] {
            assert_eq!(respelt(kept), kept, "{kept}");
        }
    }
}
