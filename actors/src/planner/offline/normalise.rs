//! Turns raw operator text into tokens: lower-case words, numbers and clause punctuation, each
//! remembering where it came from so the explanation can quote the operator's own words.
//!
//! Spelling variants (metre/meter, centre/center) are left to the lexicon lookup, which knows
//! which variant it holds; this pass only decides where words and numbers begin and end.

/// What a token is.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum TokKind {
    /// A lower-case word, apostrophes removed (`what's` becomes `whats`).
    Word(String),
    /// A number written in digits (`2`, `1.5`, `-3`), or one made of number words later.
    Num(f64),
    /// A digit ordinal: `2nd`, `3rd`.
    Ordinal(u32),
    /// A length with its unit, in metres (made by `numbers::merge`).
    Length(f64),
    /// A duration with its unit, in seconds (made by `numbers::merge`).
    Duration(f64),
    /// `,` `:` and similar: a soft clause boundary.
    Comma,
    /// `.` `;` `!`: the end of a sentence.
    Stop,
    /// `?`: the end of a question.
    Question,
}

/// A token and the byte range of the input it came from.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Token {
    pub kind: TokKind,
    pub start: usize,
    pub end: usize,
}

impl Token {
    /// The word, if this token is one.
    pub fn word(&self) -> Option<&str> {
        match &self.kind {
            TokKind::Word(w) => Some(w),
            _ => None,
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Run {
    None,
    Word,
    Digits,
}

/// Splits `input` into tokens. Letters and digits that touch are split (`2m`, `cage2`), except
/// digit ordinals (`2nd`); a `-` right before a digit is a minus sign only when it does not
/// join two words (`cage-1` is `cage 1`, `x -3` is `x`, `-3`).
pub(super) fn tokenise(input: &str) -> Vec<Token> {
    let mut tokens = Vec::with_capacity(input.len() / 4 + 1);
    let mut buf = String::new();
    let mut run = Run::None;
    let mut run_start = 0;
    let mut chars = input.char_indices().peekable();
    let mut prev: Option<char> = None;
    while let Some((i, c)) = chars.next() {
        let next = chars.peek().map(|&(_, n)| n);
        // "standoff_m", "capture_every_m": the plan's own field names are one word each.
        let joins_word = c == '_' && run == Run::Word && next.is_some_and(char::is_alphabetic);
        let kind = if c.is_alphabetic() || joins_word {
            Run::Word
        } else if c.is_ascii_digit() {
            Run::Digits
        } else {
            Run::None
        };
        // Decimal point inside a number, and a minus sign that starts one.
        let decimal_point = (c == '.' || (c == ',' && decimal_comma(input, i)))
            && run == Run::Digits
            && next.is_some_and(|n| n.is_ascii_digit())
            && !buf.contains('.');
        // "E-3", "N-5": compass shorthand takes a sign after its letter.
        let compass_minus = c == '-'
            && run == Run::Word
            && matches!(buf.as_str(), "n" | "e" | "s" | "w" | "d" | "x" | "y" | "z")
            && !input[..run_start]
                .chars()
                .next_back()
                .is_some_and(char::is_alphanumeric);
        let minus = (c == '-' || c == '\u{2212}')
            && (run == Run::None || compass_minus)
            && next.is_some_and(|n| n.is_ascii_digit())
            && !(run == Run::None && prev.is_some_and(|p| p.is_alphanumeric()));
        // "3½ m", "10½ minutes", "¾ of a metre": the fraction joins the number.
        if let Some(frac) = vulgar_fraction(c) {
            if run == Run::Digits {
                let whole: f64 = buf.parse().unwrap_or(0.0);
                buf = (whole + frac.copysign(whole)).to_string();
            } else {
                flush(&mut tokens, &mut buf, run, run_start, i);
                run = Run::Digits;
                run_start = i;
                buf = frac.to_string();
            }
            prev = Some('0');
            continue;
        }
        // "6' off the net", "5' 3\"": the marks for feet and inches after a number (not the
        // closing quote of a quoted number: '2', "standoff_m=2").
        let quoted = input[..run_start].ends_with(['\'', '"', '=', ':']);
        let foot_mark =
            matches!(c, '\'' | '\u{2019}' | '\u{2032}') && run == Run::Digits && !quoted;
        let after_feet = tokens.last().is_some_and(|t| {
            t.kind == TokKind::Word("ft".into())
                && input[t.start..t.end].chars().all(|m| !m.is_alphabetic())
        });
        let inch_mark =
            matches!(c, '"' | '\u{201d}' | '\u{2033}') && run == Run::Digits && after_feet;
        if foot_mark || inch_mark {
            flush(&mut tokens, &mut buf, run, run_start, i);
            run = Run::None;
            tokens.push(Token {
                kind: TokKind::Word(if foot_mark { "ft" } else { "in" }.into()),
                start: i,
                end: i + c.len_utf8(),
            });
            prev = Some(c);
            continue;
        }
        let apostrophe = matches!(c, '\'' | '\u{2019}') && run == Run::Word;
        if apostrophe {
            prev = Some(c);
            continue;
        }
        if decimal_point {
            buf.push('.');
            prev = Some(c);
            continue;
        }
        if kind != run || kind == Run::None {
            // A digit run followed by st/nd/rd/th is an ordinal; keep it together.
            if run == Run::Digits && kind == Run::Word && ordinal_suffix_follows(input, i) {
                let digits: u32 = buf.parse().unwrap_or(0);
                let suffix_end = i + 2;
                tokens.push(Token {
                    kind: TokKind::Ordinal(digits),
                    start: run_start,
                    end: suffix_end,
                });
                buf.clear();
                run = Run::None;
                // Skip the two suffix letters.
                chars.next();
                prev = Some('t');
                continue;
            }
            flush(&mut tokens, &mut buf, run, run_start, i);
            run = kind;
            run_start = i;
        }
        match kind {
            Run::Word => buf.extend(c.to_lowercase()),
            Run::Digits => buf.push(c),
            Run::None => {
                if minus {
                    // Start a digit run that carries the sign.
                    buf.push('-');
                    run = Run::Digits;
                    run_start = i;
                } else if let Some(p) = punctuation(c) {
                    tokens.push(Token {
                        kind: p,
                        start: i,
                        end: i + c.len_utf8(),
                    });
                } else if c == '/'
                    && let Some((value, len)) = slash_fraction(&tokens, input, i)
                    && let Some(last) = tokens.last_mut()
                {
                    // "every 1/2 m": a fraction before a unit (not a date).
                    last.kind = TokKind::Num(value);
                    last.end = i + 1 + len;
                    for _ in 0..len {
                        chars.next();
                    }
                    prev = Some('0');
                    continue;
                } else if c == '/'
                    && let Some(last) = tokens.last_mut()
                    && last.end == i
                    && last.kind == TokKind::Word("w".into())
                {
                    // "w/ orbit": shorthand for "with".
                    last.kind = TokKind::Word("with".into());
                } else if c == '/' && prev.is_some_and(char::is_whitespace) {
                    // "STEP 1: launch / STEP 2: hold", "south face / top band": a slash
                    // between spaces parts items as a comma does ("1 m/s" keeps its unit).
                    tokens.push(Token {
                        kind: TokKind::Comma,
                        start: i,
                        end: i + 1,
                    });
                } else if c == '-'
                    && prev.is_some_and(|p| p == ' ' || p == '\t')
                    && next.is_none_or(char::is_whitespace)
                {
                    // "then report - I'm tracking rubbing marks", "the west face - no,
                    // actually the north face": a dash set off by spaces parts clauses as the
                    // en dash does (not a bullet opening a line: that line is its own step).
                    tokens.push(Token {
                        kind: TokKind::Comma,
                        start: i,
                        end: i + 1,
                    });
                } else if c == '='
                    && prev.is_some_and(char::is_whitespace)
                    && next.is_some_and(char::is_whitespace)
                {
                    // "standoff = 2.5 m; capture interval = 0.75 m": a key and its value, as
                    // a colon parts them ("x=-5" stays one coordinate).
                    tokens.push(Token {
                        kind: TokKind::Comma,
                        start: i,
                        end: i + 1,
                    });
                } else if c == '+' && next.is_some_and(|n| n.is_ascii_digit()) {
                    // "E+3", "+5 m": a plus sign before a number is its sign, no "and".
                } else if c == '&' || c == '+' {
                    tokens.push(Token {
                        kind: TokKind::Word("and".into()),
                        start: i,
                        end: i + 1,
                    });
                }
            }
        }
        prev = Some(c);
    }
    flush(&mut tokens, &mut buf, run, run_start, input.len());
    tokens
}

/// "1/2 m", "3/4 metre": the value of the fraction whose slash is at `i`, when the number
/// before it touches the slash and a unit follows the denominator, and the denominator's
/// length in bytes.
fn slash_fraction(tokens: &[Token], input: &str, i: usize) -> Option<(f64, usize)> {
    let last = tokens.last()?;
    let TokKind::Num(n) = last.kind else {
        return None;
    };
    if last.end != i {
        return None;
    }
    let rest = input.get(i + 1..)?;
    let len = rest.bytes().take_while(u8::is_ascii_digit).count();
    let d: f64 = rest.get(..len)?.parse().ok()?;
    let unit: String = rest[len..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_alphabetic())
        .collect();
    (d >= 2.0 && super::numbers::is_unit(&unit.to_lowercase())).then(|| (n / d, len))
}

/// A comma at `i` is a decimal comma ("1,5 m", as much of Europe writes it) when one or two
/// digits and then a unit follow: "cages 1,2" and "1,500" stay as they are.
fn decimal_comma(input: &str, i: usize) -> bool {
    let rest = input.get(i + 1..).unwrap_or("");
    let digits = rest.chars().take_while(char::is_ascii_digit).count();
    if !(1..=2).contains(&digits) {
        return false;
    }
    let word: String = rest[digits..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_alphabetic())
        .flat_map(char::to_lowercase)
        .collect();
    super::numbers::is_unit(&word)
}

fn ordinal_suffix_follows(input: &str, i: usize) -> bool {
    let rest = input.get(i..).unwrap_or("");
    let mut it = rest.chars();
    let (Some(a), Some(b)) = (it.next(), it.next()) else {
        return false;
    };
    let suffix = [a.to_ascii_lowercase(), b.to_ascii_lowercase()];
    let known = matches!(suffix, ['s', 't'] | ['n', 'd'] | ['r', 'd'] | ['t', 'h']);
    known && !it.next().is_some_and(|c| c.is_alphanumeric())
}

fn vulgar_fraction(c: char) -> Option<f64> {
    Some(match c {
        '\u{bd}' => 0.5,
        '\u{bc}' => 0.25,
        '\u{be}' => 0.75,
        '\u{2153}' => 1.0 / 3.0,
        '\u{2154}' => 2.0 / 3.0,
        _ => return None,
    })
}

fn punctuation(c: char) -> Option<TokKind> {
    match c {
        // A parenthesis sets its words apart as a comma does: "(cage-1 net inspection)",
        // "1) hold".
        // "AREA: west face | STANDOFF: 1 m": a bar parts fields as a comma does.
        ',' | ':' | '(' | ')' | '[' | ']' | '|' | '\u{2013}' | '\u{2014}' => Some(TokKind::Comma),
        // Checklist boxes and bullets begin an item of their own, as a new line does.
        '.' | ';' | '!' | '\n' | '\u{2610}' | '\u{2611}' | '\u{2612}' | '\u{25a1}' | '\u{25a0}'
        | '\u{2022}' | '\u{25aa}' | '\u{25cf}' | '\u{2713}' | '\u{2714}' => Some(TokKind::Stop),
        '?' => Some(TokKind::Question),
        _ => None,
    }
}

fn flush(tokens: &mut Vec<Token>, buf: &mut String, run: Run, start: usize, end: usize) {
    if buf.is_empty() {
        return;
    }
    let kind = match run {
        Run::Digits => match buf.parse::<f64>() {
            Ok(v) if v.is_finite() => Some(TokKind::Num(v)),
            _ => None,
        },
        Run::Word => Some(TokKind::Word(std::mem::take(buf))),
        Run::None => None,
    };
    if let Some(kind) = kind {
        tokens.push(Token { kind, start, end });
    }
    buf.clear();
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(s: &str) -> Vec<TokKind> {
        tokenise(s).into_iter().map(|t| t.kind).collect()
    }

    fn w(s: &str) -> TokKind {
        TokKind::Word(s.into())
    }

    #[test]
    fn numbers_and_units_are_split() {
        assert_eq!(kinds("1.5m"), vec![TokKind::Num(1.5), w("m")]);
        assert_eq!(kinds("2-meter"), vec![TokKind::Num(2.0), w("meter")]);
        assert_eq!(kinds("cage-2"), vec![w("cage"), TokKind::Num(2.0)]);
        assert_eq!(kinds("cage2"), vec![w("cage"), TokKind::Num(2.0)]);
        assert_eq!(kinds("1,5 m"), vec![TokKind::Num(1.5), w("m")]);
        assert_eq!(kinds("2,25metres"), vec![TokKind::Num(2.25), w("metres")]);
        assert_eq!(
            kinds("cages 1,2"),
            vec![
                w("cages"),
                TokKind::Num(1.0),
                TokKind::Comma,
                TokKind::Num(2.0)
            ]
        );
        assert_eq!(
            kinds("1,500 m"),
            vec![
                TokKind::Num(1.0),
                TokKind::Comma,
                TokKind::Num(500.0),
                w("m")
            ]
        );
    }

    #[test]
    fn signs_ordinals_and_punctuation() {
        assert_eq!(
            kinds("x -3, y=4."),
            vec![
                w("x"),
                TokKind::Num(-3.0),
                TokKind::Comma,
                w("y"),
                TokKind::Num(4.0),
                TokKind::Stop
            ]
        );
        assert_eq!(
            kinds("the 2nd pen"),
            vec![w("the"), TokKind::Ordinal(2), w("pen")]
        );
        assert_eq!(
            kinds("What's up?"),
            vec![w("whats"), w("up"), TokKind::Question]
        );
    }

    #[test]
    fn byte_ranges_quote_the_input() {
        let s = "Gå  NORTH";
        let t = tokenise(s);
        assert_eq!(&s[t[1].start..t[1].end], "NORTH");
        assert_eq!(t[0].word(), Some("gå"));
    }

    #[test]
    fn odd_input_gives_no_panic() {
        for s in [
            "",
            "-",
            "1.",
            ".5",
            "9999999999999999999999999999",
            "1st2nd",
            "\u{0301}a",
        ] {
            let _ = tokenise(s);
        }
    }
}
