//! Tables pasted from a spreadsheet or a ticket: a header row of column names, then a row a
//! step, cells parted by commas, semicolons, bars or tabs.
//!
//! ```text
//! Face,Band,Standoff (m)
//! north,bottom,1.5
//! east,top,2
//! ```
//!
//! Read as words, a row is a list of values whose meaning is in the header ("1.5" is the
//! standoff only because its column says so). So each row is rewritten, token by token, as
//! the order it stands for: each value with the words of its column ("north face, bottom
//! band, standoff 1.5 m."), the header's own words (quoted from the header cell) standing in
//! for the column, and a full stop ending the row. The header row itself, markdown's
//! `|---|` rule and index columns ("#", "Task", "Step") are dropped.

use super::normalise::{TokKind, Token};

/// What a column holds, and so which words go with each of its values.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Column {
    /// A row number: dropped.
    Index,
    /// face, band, part, detail: the value, then the column's noun ("north face").
    After(&'static str),
    /// standoff, north, east, depth, every: the column's words, then the value ("standoff
    /// 1.5").
    Before(&'static [&'static str]),
    /// action, target, pattern, defects, duration: the value alone.
    Alone,
}

fn column(name: &str) -> Option<Column> {
    use Column::*;
    Some(match name {
        "#" | "no" | "nr" | "seq" | "step" | "task" | "item" | "id" | "order" | "line"
        | "point" | "name" | "label" | "waypoint" | "wp" => Index,
        "face" | "side" | "wall" => After("face"),
        "band" | "level" => After("band"),
        "part" | "section" => After("part"),
        "detail" => After("detail"),
        "standoff" | "distance" | "standoff_m" | "clearance" | "offset" => Before(&["standoff"]),
        "north" | "n" | "x" => Before(&["north"]),
        "east" | "e" | "y" => Before(&["east"]),
        "depth" | "d" | "z" | "depth_m" => Before(&["depth"]),
        "pics every" | "photos every" | "pictures every" | "capture every" | "capture_every_m"
        | "photo interval" | "capture interval" | "interval" | "spacing" => {
            Before(&["pictures", "every"])
        }
        "action" | "task type" | "do" | "what" | "target" | "where" | "pattern" | "defect"
        | "defects" | "look for" | "detect" | "duration" | "time" | "hold" | "region" | "notes" => {
            Alone
        }
        _ => return None,
    })
}

/// A header cell: its column, the unit its name gives ("Standoff (m)", "standoff (ft)",
/// "depth_m"), and where it was written.
#[derive(Debug, Clone)]
struct Header {
    column: Column,
    unit: Option<&'static str>,
    span: (usize, usize),
}

fn header_cell(cell: &str, start: usize) -> Option<Header> {
    let lower = cell.trim().to_lowercase();
    let (name, unit) = match lower.split_once('(') {
        Some((name, rest)) => (name.trim().to_string(), unit_of(rest.trim_end_matches(')'))),
        None => (lower.clone(), None),
    };
    let (name, unit) = match name.strip_suffix("_m") {
        Some(stem) if column(stem).is_some() => (stem.to_string(), unit.or(Some("m"))),
        _ => (name, unit),
    };
    let column = column(&name)?;
    let lead = cell.len() - cell.trim_start().len();
    Some(Header {
        column,
        unit,
        span: (start + lead, start + lead + cell.trim().len()),
    })
}

fn unit_of(s: &str) -> Option<&'static str> {
    match s.trim() {
        "m" | "metres" | "meters" => Some("m"),
        "ft" | "feet" => Some("ft"),
        "s" | "sec" | "seconds" => Some("s"),
        "min" | "minutes" => Some("min"),
        _ => None,
    }
}

/// A line of the input and its cells, as byte ranges.
struct Row {
    span: (usize, usize),
    cells: Vec<(usize, usize)>,
}

/// The cells of `line` (starting at byte `at`) parted by `sep`; markdown's outer bars are
/// no cells.
fn cells(line: &str, at: usize, sep: char) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, c) in line.char_indices() {
        if c == sep {
            out.push((at + start, at + i));
            start = i + c.len_utf8();
        }
    }
    out.push((at + start, at + line.len()));
    if sep == '|' {
        let blank = |&(a, b): &(usize, usize), text: &str| text[a - at..b - at].trim().is_empty();
        if out.first().is_some_and(|c| blank(c, line)) {
            out.remove(0);
        }
        if out.last().is_some_and(|c| blank(c, line)) {
            out.pop();
        }
    }
    out
}

/// A table found in the input: a header cell a column, the rows, and where the header line
/// is.
struct Table {
    headers: Vec<Header>,
    rows: Vec<Row>,
    header_span: (usize, usize),
}

/// The table in `input`, if one is.
fn find(input: &str) -> Option<Table> {
    let mut lines = Vec::new();
    let mut at = 0;
    for line in input.split('\n') {
        lines.push((at, line));
        at += line.len() + 1;
    }
    for (k, &(start, line)) in lines.iter().enumerate() {
        for sep in [',', ';', '|', '\t'] {
            let cs = cells(line, start, sep);
            if cs.len() < 2 {
                continue;
            }
            let headers: Vec<Option<Header>> = cs
                .iter()
                .map(|&(a, b)| header_cell(&input[a..b], a))
                .collect();
            // Most cells name a column, and the rows after have as many cells.
            let named = headers.iter().filter(|h| h.is_some()).count();
            if named < 2 || named * 3 < headers.len() * 2 {
                continue;
            }
            let mut rows = Vec::new();
            for &(rs, rl) in &lines[k + 1..] {
                let rule = rl
                    .trim()
                    .chars()
                    .all(|c| matches!(c, '|' | '-' | ':' | ' '));
                if rule && !rl.trim().is_empty() {
                    continue;
                }
                let rc = cells(rl, rs, sep);
                if rc.len() != cs.len() {
                    break;
                }
                rows.push(Row {
                    span: (rs, rs + rl.len()),
                    cells: rc,
                });
            }
            if rows.is_empty() {
                continue;
            }
            let headers = headers
                .into_iter()
                .map(|h| {
                    h.unwrap_or(Header {
                        column: Column::Alone,
                        unit: None,
                        span: (0, 0),
                    })
                })
                .collect();
            return Some(Table {
                headers,
                rows,
                header_span: (start, start + line.len()),
            });
        }
    }
    None
}

fn word(w: &str, span: (usize, usize)) -> Token {
    Token {
        kind: TokKind::Word(w.to_string()),
        start: span.0,
        end: span.1,
    }
}

/// The tokens with a table's rows rewritten as orders; tokens outside the table stay.
pub(super) fn expand(tokens: Vec<Token>, input: &str) -> Vec<Token> {
    let Some(Table {
        headers,
        rows,
        header_span,
    }) = find(input)
    else {
        return tokens;
    };
    let table_end = rows.last().map_or(header_span.1, |r| r.span.1);
    let within = |t: &Token, (a, b): (usize, usize)| t.start >= a && t.end <= b;
    let mut out = Vec::with_capacity(tokens.len() * 2);
    let mut rows_done = false;
    for t in &tokens {
        if t.start < header_span.0 || t.start > table_end {
            out.push(t.clone());
            continue;
        }
        if rows_done {
            continue;
        }
        rows_done = true;
        for row in &rows {
            let mut emitted = false;
            for (cell, h) in row.cells.iter().zip(&headers) {
                let cell_tokens: Vec<&Token> = tokens
                    .iter()
                    .filter(|x| within(x, *cell))
                    .filter(|x| !matches!(x.kind, TokKind::Comma | TokKind::Stop))
                    .collect();
                // ("-", an empty cell: nothing in this column.)
                let empty = cell_tokens.is_empty()
                    || input[cell.0..cell.1]
                        .trim()
                        .chars()
                        .all(|c| matches!(c, '-' | '\u{2013}' | '/'));
                if empty || h.column == Column::Index {
                    continue;
                }
                if emitted {
                    out.push(Token {
                        kind: TokKind::Comma,
                        start: cell.0,
                        end: cell.0,
                    });
                }
                if let Column::Before(words) = h.column {
                    out.extend(words.iter().map(|w| word(w, h.span)));
                }
                out.extend(cell_tokens.iter().map(|&x| x.clone()));
                let number_last =
                    matches!(cell_tokens.last().map(|x| &x.kind), Some(TokKind::Num(_)));
                if let (Some(unit), true) = (h.unit, number_last) {
                    out.push(word(unit, h.span));
                }
                if let Column::After(noun) = h.column {
                    out.push(word(noun, h.span));
                }
                emitted = true;
            }
            if emitted {
                out.push(Token {
                    kind: TokKind::Stop,
                    start: row.span.1,
                    end: row.span.1,
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::normalise::tokenise;
    use super::*;

    fn words(input: &str) -> Vec<String> {
        expand(tokenise(input), input)
            .into_iter()
            .map(|t| match t.kind {
                TokKind::Word(w) => w,
                TokKind::Num(v) => v.to_string(),
                TokKind::Stop => ".".into(),
                TokKind::Comma => ",".into(),
                _ => "?".into(),
            })
            .collect()
    }

    #[test]
    fn each_row_reads_as_the_order_its_header_names() {
        let got = words("Face,Band,Standoff (m)\nnorth,bottom,1.5\neast,top,2");
        assert_eq!(
            got.join(" "),
            "north face , bottom band , standoff 1.5 m . east face , top band , standoff 2 m ."
        );
        let got = words("| Task | Face | Defect |\n|---|---|---|\n| 1 | west | hole |");
        assert_eq!(got.join(" "), "west face , hole .");
    }

    #[test]
    fn words_that_are_no_table_stay_as_they_are() {
        let got = words("inspect the east face, then the west face");
        assert!(got.contains(&"inspect".to_string()));
        assert!(!got.contains(&".".to_string()));
    }
}
