//! Numbers written in words and quantities with units. "two and a half metres", "half a
//! minute", "a metre", "3 ft", "every metre" all become one token holding a value in SI units,
//! so later passes never deal with spelling or units.

use super::normalise::{TokKind, Token};

pub(super) fn cardinal(w: &str) -> Option<f64> {
    Some(match w {
        "zero" | "nil" | "nought" | "naught" => 0.0,
        "one" | "ett" | "uno" => 1.0,
        "two" | "twa" | "dos" => 2.0,
        // "tree", "fife", "niner": radio's spoken digits.
        // Scots: "ane", "thrie", "fower", "sax", "echt".
        "three" | "tree" | "tres" | "thrie" => 3.0,
        "four" | "cuatro" | "fower" => 4.0,
        "five" | "fife" | "cinco" => 5.0,
        "six" | "seis" | "sax" => 6.0,
        "seven" | "siete" => 7.0,
        "eight" | "ocho" | "echt" => 8.0,
        "nine" | "niner" | "nueve" => 9.0,
        "ten" | "diez" => 10.0,
        "eleven" => 11.0,
        "twelve" | "dozen" => 12.0,
        "thirteen" => 13.0,
        "fourteen" => 14.0,
        "fifteen" => 15.0,
        "sixteen" => 16.0,
        "seventeen" => 17.0,
        "eighteen" => 18.0,
        "nineteen" => 19.0,
        "twenty" => 20.0,
        "thirty" => 30.0,
        "forty" | "fourty" => 40.0,
        "fifty" => 50.0,
        "sixty" => 60.0,
        "seventy" => 70.0,
        "eighty" => 80.0,
        "ninety" => 90.0,
        _ => return None,
    })
}

/// A unit: what kind of quantity it makes and its size in SI units.
#[derive(Clone, Copy)]
pub(super) enum Unit {
    Length(f64),
    Time(f64),
}

pub(super) fn unit(w: &str) -> Option<Unit> {
    use Unit::*;
    Some(match w {
        "m" | "meter" | "meters" | "metre" | "metres" | "mtr" | "mtrs" | "mt" | "mts"
        | "metros" | "metro" => Length(1.0),
        "cm" | "centimeter" | "centimeters" | "centimetre" | "centimetres" | "cms" => Length(0.01),
        "mm" | "millimeter" | "millimeters" | "millimetre" | "millimetres" => Length(0.001),
        "km" | "kilometer" | "kilometers" | "kilometre" | "kilometres" => Length(1000.0),
        "ft" | "foot" | "feet" | "pies" => Length(0.3048),
        "inch" | "inches" => Length(0.0254),
        "yd" | "yds" | "yard" | "yards" => Length(0.9144),
        "s" | "sec" | "secs" | "second" | "seconds" | "segundos" | "sekunder" | "secods"
        | "seconsd" | "secounds" | "seonds" | "secnods" | "secodns" => Time(1.0),
        "min" | "mins" | "minute" | "minutes" | "minutos" | "minutt" | "minutter" | "minuts"
        | "mintues" | "minuets" | "minuites" | "mintes" => Time(60.0),
        "h" | "hr" | "hrs" | "hour" | "hours" => Time(3600.0),
        _ => return misspelt_unit(w),
    })
}

/// "40 secinds", "2 minuets", "3 metrs": a unit's long name mistyped (one letter in six or
/// seven, two in longer ones).
fn misspelt_unit(w: &str) -> Option<Unit> {
    const LONG: &[(&str, Unit)] = &[
        ("seconds", Unit::Time(1.0)),
        ("minutes", Unit::Time(60.0)),
        ("metres", Unit::Length(1.0)),
        ("meters", Unit::Length(1.0)),
    ];
    let n = w.chars().count();
    if n < 6 {
        return None;
    }
    let budget = if n >= 8 { 2 } else { 1 };
    LONG.iter()
        .filter(|(name, _)| name.starts_with(w.chars().next().unwrap_or(' ')))
        .find(|(name, _)| super::lexicon::edit_distance(w, name) <= budget)
        .map(|(_, unit)| *unit)
}

fn word_at(tokens: &[Token], i: usize) -> Option<&str> {
    tokens.get(i).and_then(Token::word)
}

/// `in` is a unit only where a preposition could not be: at the end, or before words that
/// only follow a distance.
fn inch_here(tokens: &[Token], i: usize) -> bool {
    match tokens.get(i + 1).map(|t| &t.kind) {
        None | Some(TokKind::Comma | TokKind::Stop | TokKind::Question) => true,
        Some(TokKind::Word(w)) => matches!(
            w.as_str(),
            "away" | "from" | "off" | "distance" | "standoff" | "apart" | "intervals" | "and"
        ),
        _ => false,
    }
}

/// True at the end of the input or before punctuation or a joining word.
fn ends_phrase(tokens: &[Token], i: usize) -> bool {
    match tokens.get(i).map(|t| &t.kind) {
        None | Some(TokKind::Comma | TokKind::Stop | TokKind::Question) => true,
        Some(TokKind::Word(w)) => matches!(w.as_str(), "and" | "or" | "then" | "before" | "after"),
        _ => false,
    }
}

fn unit_at(tokens: &[Token], i: usize) -> Option<Unit> {
    let w = word_at(tokens, i)?;
    // "W3 S10": a letter glued to the number after it is compass shorthand, not seconds
    // (but "1m20" is 1.20 m: an "m" glued to numbers on both sides).
    let glued = tokens
        .get(i + 1)
        .is_some_and(|n| n.start == tokens[i].end && matches!(n.kind, TokKind::Num(_)));
    let metres_then_cm = w == "m"
        && i.checked_sub(1)
            .and_then(|k| tokens.get(k))
            .is_some_and(|p| p.end == tokens[i].start && matches!(p.kind, TokKind::Num(_)));
    if glued && w.len() == 1 && !metres_then_cm {
        return None;
    }
    if w == "in" {
        return inch_here(tokens, i).then_some(Unit::Length(0.0254));
    }
    unit(w)
}

/// Reads number words from `i`: "twenty five", "one hundred and ten", "two point five",
/// "three and a half". Returns the value and the index after the last word used.
fn read_number_words(tokens: &[Token], i: usize) -> Option<(f64, usize)> {
    let mut total = 0.0;
    let mut current = 0.0;
    let mut j = i;
    let mut any = false;
    // The last word was a lone digit ("three" in "three zero").
    let mut digit = false;
    while let Some(w) = word_at(tokens, j) {
        if let Some(v) = cardinal(w) {
            // Radio digits, said one at a time: "three zero" is 30, "one five" 15, "two zero
            // zero" 200; "twenty five" is still 25. Words that make no number together are
            // two numbers: "four thirty", "two ten".
            let tens_then_unit = current >= 20.0 && current % 10.0 == 0.0 && v < 10.0;
            let hundreds_then_rest = current >= 100.0 && current % 100.0 == 0.0;
            current = if digit && v < 10.0 {
                current * 10.0 + v
            } else if current == 0.0 || tens_then_unit || hundreds_then_rest {
                current + v
            } else {
                break;
            };
            digit = v < 10.0 && (digit || current == v);
        } else if w == "hundred" && any {
            digit = false;
            current = if current == 0.0 {
                100.0
            } else {
                current * 100.0
            };
        } else if w == "thousand" && any {
            digit = false;
            total += if current == 0.0 {
                1000.0
            } else {
                current * 1000.0
            };
            current = 0.0;
        } else if w == "and"
            && (total + current) >= 100.0
            && word_at(tokens, j + 1).and_then(cardinal).is_some()
        {
            // "one hundred and ten"; "one and three quarters" is a fraction.
            digit = false;
        } else {
            break;
        }
        any = true;
        j += 1;
    }
    if !any {
        return None;
    }
    // "at one depth", "one more time", "one side": "one" as a word, not a count. So is the
    // "one" that stands for a thing named before: "the next one", "nice one", "the south
    // one", "one every metre" (a picture).
    let lone_one = j == i + 1 && word_at(tokens, i) == Some("one");
    let before = |k: usize| i.checked_sub(k).and_then(|b| word_at(tokens, b));
    let pronoun = matches!(
        before(1),
        Some("next" | "nice" | "this" | "that" | "which" | "other" | "good")
    ) || (before(2) == Some("the")
        && matches!(
            before(1),
            Some(
                "north"
                    | "east"
                    | "south"
                    | "west"
                    | "top"
                    | "middle"
                    | "bottom"
                    | "left"
                    | "right"
                    | "centre"
                    | "center"
                    | "last"
                    | "first"
                    | "same"
                    | "lawnmower"
                    | "spiral"
                    | "zigzag"
                    | "helix"
                    | "orbit"
                    | "other"
            )
        ))
        || matches!(word_at(tokens, j), Some("every" | "per"));
    // (Not "make that one point five", "scratch that one meter": a number after all.)
    let quantity = unit_at(tokens, j).is_some()
        || matches!(word_at(tokens, j), Some("point" | "decimal" | "and"));
    if lone_one && pronoun && !quantity {
        return None;
    }
    if lone_one
        && matches!(
            word_at(tokens, j),
            Some(
                "depth"
                    | "level"
                    | "more"
                    | "time"
                    | "side"
                    | "face"
                    | "band"
                    | "wall"
                    | "report"
                    // "one pass over the whole thing": once, as every step is.
                    | "pass"
                    | "lap"
                    | "loop"
                    | "circuit"
                    | "inspection"
                    | "survey"
                    | "check"
                    | "sweep"
                    | "of"
                    | "by"
                    | "at"
                    | "another"
                    | "after"
                    | "last"
            )
        )
    {
        return None;
    }
    let mut value = total + current;
    if matches!(word_at(tokens, j), Some("point" | "decimal")) {
        let mut scale = 0.1;
        let mut k = j + 1;
        while let Some(d) = word_at(tokens, k).and_then(cardinal).filter(|d| *d < 10.0) {
            value += d * scale;
            scale /= 10.0;
            k += 1;
        }
        if k > j + 1 {
            j = k;
        }
    }
    Some((value, j))
}

/// "and a half", "and a quarter", "and one half" after a number: the fraction and the index
/// after it.
fn read_and_fraction(tokens: &[Token], i: usize) -> Option<(f64, usize)> {
    if !matches!(word_at(tokens, i), Some("and" | "y")) {
        return None;
    }
    let article = matches!(word_at(tokens, i + 1), Some("a" | "an" | "one"));
    let at = if article { i + 2 } else { i + 1 };
    match word_at(tokens, at) {
        Some("half" | "hauf" | "medio" | "media") => Some((0.5, at + 1)),
        Some("quarter") => Some((0.25, at + 1)),
        Some("three") if matches!(word_at(tokens, at + 1), Some("quarters" | "quarter")) => {
            Some((0.75, at + 2))
        }
        _ => None,
    }
}

/// A number starting at `i`, in digits or words: value and the index after it.
fn read_number(tokens: &[Token], i: usize) -> Option<(f64, usize)> {
    let tok = tokens.get(i)?;
    let (mut value, mut j) = match &tok.kind {
        TokKind::Num(v) => (*v, i + 1),
        TokKind::Word(w) => match w.as_str() {
            // "half a metre", "half an hour", "half metre"
            "half" | "hauf" | "medio" | "media" => {
                let skip = matches!(word_at(tokens, i + 1), Some("a" | "an"));
                let after = if skip { i + 2 } else { i + 1 };
                unit_at(tokens, after)?;
                (0.5, after)
            }
            // "a metre", "an hour", "a half metre", "a couple of metres", "un metro"
            // "when you get a sec", "if you have a minute": time the operator asks of the
            // pilot, not a hold.
            "a" if i
                .checked_sub(1)
                .and_then(|k| word_at(tokens, k))
                .is_some_and(|w| matches!(w, "get" | "got" | "have" | "spare" | "gotta"))
                && matches!(
                    word_at(tokens, i + 1),
                    Some("sec" | "second" | "minute" | "moment" | "mo" | "tick")
                ) =>
            {
                return None;
            }
            "a" | "an" | "un" | "una" => match word_at(tokens, i + 1) {
                Some("half" | "hauf") if unit_at(tokens, i + 2).is_some() => (0.5, i + 2),
                // "a full hour", "a whole minute"
                Some("full" | "whole") if unit_at(tokens, i + 2).is_some() => (1.0, i + 2),
                // "a quarter of a minute": the quarter is read below; "a quarter of the net"
                // is no number.
                Some("quarter")
                    if word_at(tokens, i + 2) == Some("of")
                        && (unit_at(tokens, i + 3).is_some()
                            || (matches!(word_at(tokens, i + 3), Some("a" | "an"))
                                && unit_at(tokens, i + 4).is_some())) =>
                {
                    (1.0, i + 1)
                }
                Some("couple") if word_at(tokens, i + 2) == Some("of") => (2.0, i + 3),
                // "a second picture" is an ordinal; "wait a second" a duration.
                Some("second") if !ends_phrase(tokens, i + 2) => return None,
                _ if unit_at(tokens, i + 1).is_some() => (1.0, i + 1),
                _ => return None,
            },
            "couple" if word_at(tokens, i + 1) == Some("of") => (2.0, i + 2),
            // "minus five", "negative 3": a coordinate south or west of the centre. One sign
            // only: "minus minus 5" is no number (and no deep recursion on odd input).
            "minus" | "negative"
                if !matches!(word_at(tokens, i + 1), Some("minus" | "negative")) =>
            {
                let (v, j) = read_number(tokens, i + 1)?;
                (-v, j)
            }
            _ => read_number_words(tokens, i)?,
        },
        _ => return None,
    };
    if let Some((frac, k)) = read_and_fraction(tokens, j) {
        value += frac;
        j = k;
    }
    // "three quarters of an hour", "a quarter of a minute"
    if matches!(word_at(tokens, j), Some("quarter" | "quarters"))
        && word_at(tokens, j + 1) == Some("of")
    {
        let article = usize::from(matches!(word_at(tokens, j + 2), Some("a" | "an")));
        if unit_at(tokens, j + 2 + article).is_some() {
            value *= 0.25;
            j += 2 + article;
        }
    }
    Some((value, j))
}

/// Words that speech-to-text writes for a number before a unit: "at for meters" is four
/// metres, "too meters" two. Only before a length, where the preposition makes no sense.
fn homophone(tokens: &[Token], i: usize) -> Option<(f64, usize)> {
    let word = word_at(tokens, i)?;
    let v = match word {
        "for" | "fore" => 4.0,
        "to" | "too" => 2.0,
        "tree" => 3.0,
        "won" => 1.0,
        _ => return None,
    };
    let before = i.checked_sub(1).and_then(|k| word_at(tokens, k));
    // "to and a half meters": two and a half.
    if let Some((frac, k)) = read_and_fraction(tokens, i + 1)
        && matches!(unit_at(tokens, k), Some(Unit::Length(_)))
    {
        return Some((v + frac, k));
    }
    let v = match unit_at(tokens, i + 1) {
        Some(Unit::Length(_)) => Some(v),
        // "hold too minutes", "hold for for minutes": "for minutes" alone is no number.
        Some(Unit::Time(_)) => {
            let four = matches!(before, Some("for" | "hold" | "wait" | "hover" | "stay"));
            (v != 4.0 || four).then_some(v)
        }
        // "... east five depth to": speech-to-text's "depth two", at the end of a phrase.
        None => (before == Some("depth")
            && matches!(word, "to" | "too")
            && tokens.get(i + 1).is_none_or(|t| t.word().is_none()))
        .then_some(v),
    };
    v.map(|v| (v, i + 1))
}

/// Whether `w` is a unit word (for the tokeniser's decimal comma).
pub(super) fn is_unit(w: &str) -> bool {
    unit(w).is_some()
}

/// Replaces number words by numbers and number + unit by quantities.
pub(super) fn merge(tokens: Vec<Token>) -> Vec<Token> {
    let tokens = super::slips::respell(tokens);
    let mut out: Vec<Token> = Vec::with_capacity(tokens.len());
    let mut i = 0;
    while i < tokens.len() {
        let start = tokens[i].start;
        // "every metre", "each metre": a unit with no number means one of it.
        let every_before = matches!(
            out.last().and_then(Token::word),
            Some("every" | "each" | "per")
        );
        // (Not "capture_every_m=0.25": the unit of the number after it.)
        let number_next = matches!(tokens.get(i + 1).map(|t| &t.kind), Some(TokKind::Num(_)));
        if every_before
            && !number_next
            && let Some(u) = unit_at(&tokens, i)
        {
            // "every metre and a half".
            let (value, end) =
                read_and_fraction(&tokens, i + 1).map_or((1.0, i + 1), |(f, e)| (1.0 + f, e));
            out.push(quantity(u, value, start, tokens[end - 1].end));
            i = end;
            continue;
        }
        // "mid band, metre off": a metre.
        let one_unit_off = matches!(
            word_at(&tokens, i),
            Some("metre" | "meter" | "foot" | "yard")
        ) && matches!(
            word_at(&tokens, i + 1),
            Some("off" | "away" | "standoff" | "out")
        ) && !matches!(out.last().map(|t| &t.kind), Some(TokKind::Num(_)));
        if one_unit_off && let Some(u) = unit_at(&tokens, i) {
            out.push(quantity(u, 1.0, start, tokens[i].end));
            i += 1;
            continue;
        }
        let read = read_number(&tokens, i).or_else(|| homophone(&tokens, i));
        let Some((value, j)) = read else {
            out.push(tokens[i].clone());
            i += 1;
            continue;
        };
        let end_of_number = tokens[j - 1].end;
        // "three (3) minutes", "sixty (60) seconds": a contract's number said twice.
        let mut j = j;
        if matches!(tokens.get(j).map(|t| &t.kind), Some(TokKind::Comma))
            && matches!(tokens.get(j + 1).map(|t| &t.kind), Some(TokKind::Num(v)) if *v == value)
            && matches!(tokens.get(j + 2).map(|t| &t.kind), Some(TokKind::Comma))
            && tokens.get(i).is_some_and(|t| t.word().is_some())
        {
            j += 3;
        }
        match unit_at(&tokens, j) {
            Some(u) => {
                let mut value = value;
                let mut k = j + 1;
                // "a metre and a half"
                if let Some((frac, after)) = read_and_fraction(&tokens, k) {
                    value += frac;
                    k = after;
                }
                let mut q = quantity(u, value, start, tokens[k - 1].end);
                // "1m20", "2m50": metres and centimetres written together.
                if let (TokKind::Length(first), Some(cm)) = (&q.kind, tokens.get(k))
                    && word_at(&tokens, j) == Some("m")
                    && tokens[j].end == cm.start
                    && let TokKind::Num(c) = cm.kind
                    && (0.0..100.0).contains(&c)
                    && c.fract() == 0.0
                {
                    q.kind = TokKind::Length(first + c / 100.0);
                    q.end = cm.end;
                    k += 1;
                }
                // "6 ft 6 in", "five foot three", "1 foot 8 inches": feet and inches.
                if let (TokKind::Length(first), Unit::Length(scale)) = (&q.kind, u)
                    && (scale - 0.3048).abs() < 1e-9
                {
                    let and = usize::from(word_at(&tokens, k) == Some("and"));
                    if let Some((inches, j2)) = read_number(&tokens, k + and)
                        && (0.0..12.0).contains(&inches)
                        && matches!(unit_at(&tokens, j2), Some(Unit::Length(s)) if (s - 0.0254).abs() < 1e-9)
                    {
                        let metres = first + inches * 0.0254;
                        q.kind = TokKind::Length((metres * 1e4).round() / 1e4);
                        q.end = tokens[j2].end;
                        k = j2 + 1;
                    }
                }
                // "one minute and thirty seconds", "1 min 30 s", "a minute thirty"
                if let TokKind::Duration(first) = q.kind {
                    let and = usize::from(word_at(&tokens, k) == Some("and"));
                    if let Some((v2, j2)) = read_number(&tokens, k + and) {
                        if let Some(Unit::Time(scale)) = unit_at(&tokens, j2) {
                            q.kind = TokKind::Duration(first + v2 * scale);
                            q.end = tokens[j2].end;
                            k = j2 + 1;
                        } else if matches!(u, Unit::Time(s) if s == 60.0)
                            && v2 < 60.0
                            && ends_phrase(&tokens, j2)
                        {
                            q.kind = TokKind::Duration(first + v2);
                            q.end = tokens[j2 - 1].end;
                            k = j2;
                        }
                    }
                }
                out.push(q);
                i = k;
            }
            None => {
                out.push(Token {
                    kind: TokKind::Num(value),
                    start,
                    end: end_of_number,
                });
                i = j;
            }
        }
    }
    out
}

fn quantity(u: Unit, value: f64, start: usize, end: usize) -> Token {
    let kind = match u {
        // Feet and inches to a tenth of a millimetre: "10 ft" is 3.048 m, not
        // 3.0480000000000005.
        Unit::Length(scale) if scale != 1.0 => TokKind::Length((value * scale * 1e4).round() / 1e4),
        Unit::Length(scale) => TokKind::Length(value * scale),
        Unit::Time(scale) => TokKind::Duration(value * scale),
    };
    Token { kind, start, end }
}

#[cfg(test)]
mod tests {
    use super::super::normalise::tokenise;
    use super::*;

    #[test]
    fn a_long_unit_name_mistyped_is_still_its_unit() {
        let size = |w: &str| match unit(w) {
            Some(Unit::Time(s) | Unit::Length(s)) => Some(s),
            None => None,
        };
        assert_eq!(size("secinds"), Some(1.0));
        assert_eq!(size("minuets"), Some(60.0));
        assert_eq!(size("meyres"), Some(1.0));
        assert_eq!(size("mesh"), None);
        assert_eq!(size("medium"), None);
    }

    fn first_value(s: &str) -> Option<TokKind> {
        merge(tokenise(s)).into_iter().map(|t| t.kind).find(|k| {
            matches!(
                k,
                TokKind::Num(_) | TokKind::Length(_) | TokKind::Duration(_)
            )
        })
    }

    fn close(a: Option<TokKind>, b: TokKind) -> bool {
        match (a, b) {
            (Some(TokKind::Length(x)), TokKind::Length(y))
            | (Some(TokKind::Duration(x)), TokKind::Duration(y))
            | (Some(TokKind::Num(x)), TokKind::Num(y)) => (x - y).abs() < 1e-9,
            _ => false,
        }
    }

    #[test]
    fn lengths_in_words_and_units() {
        let cases = [
            ("three metres", 3.0),
            ("two and a half meters", 2.5),
            ("half a metre", 0.5),
            ("a metre and a half", 1.5),
            ("a meter", 1.0),
            ("2m", 2.0),
            ("1.5 m", 1.5),
            ("50 cm", 0.5),
            ("10 ft", 3.048),
            ("15 feet", 4.572),
            ("twenty five metres", 25.0),
            ("two zero zero metres", 200.0),
            ("one hundred five metres", 105.0),
            ("one hundred and ten m", 110.0),
            ("two point five meters", 2.5),
            ("12 inches", 0.3048),
            ("3 in away", 0.0762),
            ("every meter", 1.0),
            ("a couple of metres", 2.0),
            ("at for meters", 4.0),
            ("too metres", 2.0),
            // Feet and inches are one length (the inches were read alone).
            ("6 ft 6 in standoff", 1.9812),
            ("5 ft 3 in", 1.6002),
            ("1 foot 8 inches", 0.508),
            ("two feet and six inches", 0.762),
            ("1m20 off", 1.2),
        ];
        for (s, want) in cases {
            assert!(
                close(first_value(s), TokKind::Length(want)),
                "{s}: {:?}",
                first_value(s)
            );
        }
    }

    #[test]
    fn durations_sum_their_parts() {
        let cases = [
            ("thirty seconds", 30.0),
            ("three zero seconds", 30.0),
            ("one five minutes", 900.0),
            ("half a minute", 30.0),
            ("a minute and a half", 90.0),
            ("1 min 30 s", 90.0),
            ("two minutes and ten seconds", 130.0),
            ("a full hour", 3600.0),
            ("a quarter of a minute", 15.0),
            ("three quarters of an hour", 2700.0),
        ];
        for (s, want) in cases {
            assert!(
                close(first_value(s), TokKind::Duration(want)),
                "{s}: {:?}",
                first_value(s)
            );
        }
    }

    #[test]
    fn bare_numbers_and_prepositions_stay_apart() {
        assert!(close(first_value("cage two"), TokKind::Num(2.0)));
        let kinds: Vec<_> = merge(tokenise("5 in the net"))
            .into_iter()
            .map(|t| t.kind)
            .collect();
        assert_eq!(kinds[0], TokKind::Num(5.0));
        assert_eq!(kinds[1], TokKind::Word("in".into()));
        assert!(close(first_value("x minus five"), TokKind::Num(-5.0)));
        assert!(close(
            first_value("wait for 5 seconds"),
            TokKind::Duration(5.0)
        ));
        let kinds: Vec<_> = merge(tokenise("go to the net, four holes"))
            .into_iter()
            .map(|t| t.kind)
            .collect();
        assert!(
            kinds.iter().all(|k| !matches!(k, TokKind::Num(_))),
            "{kinds:?}"
        );
        assert!(kinds.contains(&TokKind::Word("for".into())));
    }
}
