//! Points said in numbers: compass coordinates in any order and spelling ("north 5, east 0,
//! depth 2", "N5 E-3 D2", "2 north 5 east 3 m"), legends before or after the numbers ("(x,
//! y, z) = (...)", "4, -4, 3 (north, east, depth)") and bare triples after a place word.

use aquachat_runtime::plan::Face;

use super::super::frame::{Frame, Slot};
use super::super::lexicon::Sense;
use super::super::normalise::Token;
use super::Reader;

/// How many compass words stand right before a bare number or a length ("north 5", "E 10").
pub(super) fn compass_pairs(r: &Reader) -> usize {
    (0..r.items.len())
        .filter(|&i| {
            matches!(r.sense(i), Some(Sense::Face(f)) if f != Face::All)
                && r.next(i)
                    .is_some_and(|j| j == i + 1 && r.number(j).is_some() && !r.comma_between(i, j))
        })
        .count()
}

/// A compass direction at item `i`: a face word, or the letters of compass shorthand
/// ("N11 E8": the tokeniser splits "n" from "11").
pub(super) fn compass_at(r: &Reader, i: usize) -> Option<Face> {
    if let Some(Sense::Face(f)) = r.sense(i) {
        return (f != Face::All).then_some(f);
    }
    let it = r.items.get(i)?;
    if it.end != it.start + 1 {
        return None;
    }
    match r.tokens.get(it.start).and_then(Token::word)? {
        "n" => Some(Face::North),
        "s" => Some(Face::South),
        "e" => Some(Face::East),
        "w" => Some(Face::West),
        _ => None,
    }
}

/// "north 5, east 0, depth 2", "6 m south, 15 m west, 6 m down", "N11 E8 at 1.5 m": a point
/// in compass coordinates, in any order, north and east positive. Read when both horizontal
/// axes are given, or one with the word "point"; the depth is the number with a depth cue.
pub(super) fn compass_point(r: &mut Reader, f: &mut Frame) {
    if legend_point(r, f) || legend_before(r, f) {
        return;
    }
    let n = r.items.len();
    // One style holds through a point: "14 m east 9 m north 2 m down" puts each number
    // before its direction, "east 14 north 9" after. The first direction decides.
    let numbers_first = (0..n)
        .find(|&i| compass_at(r, i).is_some())
        .is_some_and(|i| {
            // "5 meter to south": the number before the "to".
            let i = if i > 0 && r.sense(i - 1) == Some(Sense::To) {
                i - 1
            } else {
                i
            };
            // Not "depth 1.5 west 12": that number is the depth's.
            i.checked_sub(1).is_some_and(|j| {
                r.number(j).is_some()
                    && !r.comma_between(j, i)
                    && !j.checked_sub(1).is_some_and(|k| {
                        matches!(
                            r.sense(k),
                            Some(Sense::Depth | Sense::Down | Sense::Axis(_))
                        )
                    })
            })
        });
    // (axis, signed value, item of the compass word, item of the number)
    let mut pairs: Vec<(usize, f64, usize, usize)> = Vec::new();
    for i in 0..n {
        let Some(face) = compass_at(r, i) else {
            continue;
        };
        let (axis, sign) = match face {
            Face::North => (0, 1.0),
            Face::South => (0, -1.0),
            Face::East => (1, 1.0),
            Face::West => (1, -1.0),
            Face::All => continue,
        };
        let after =
            Some(i + 1).filter(|&j| j < n && r.number(j).is_some() && !r.comma_between(i, j));
        // "6 metres south", "5 meter to south": the number before, when it is a length or a
        // bare number that no compass word before it has taken.
        let to_between = i
            .checked_sub(1)
            .is_some_and(|j| r.sense(j) == Some(Sense::To))
            && numbers_first;
        let before = i
            .checked_sub(1 + usize::from(to_between))
            .filter(|&j| r.number(j).is_some() && !r.comma_between(j, i))
            .filter(|&j| !pairs.iter().any(|p| p.3 == j))
            // Not "west 3 north": there the 3 is west's ("3 m west, 7 m north" is fine).
            .filter(|&j| {
                numbers_first
                    || j == 0
                    || compass_at(r, j - 1).is_none()
                    || r.comma_between(j - 1, j)
            });
        let Some(j) = (if numbers_first {
            before.or(after)
        } else {
            after.or(before)
        }) else {
            continue;
        };
        if pairs.iter().any(|p| p.0 == axis) {
            continue;
        }
        if let Some((v, _)) = r.number(j) {
            pairs.push((axis, sign * v, i, j));
        }
    }
    // "3 m east of the pen centre": one offset from the centre is a whole point.
    let named = r
        .items
        .iter()
        .any(|x| matches!(x.sense, Sense::PointWord | Sense::InsideNet | Sense::Base));
    if pairs.len() < 2 && !(named && pairs.len() == 1) {
        return;
    }
    for &(axis, value, i, j) in &pairs {
        r.used[i] = true;
        r.used[j] = true;
        let (a, b) = (r.items[i.min(j)].start, r.items[i.max(j)].end);
        f.quantities.point[axis] = Some(Slot {
            value,
            span: (a, b),
        });
    }
    // The depth: "depth 2", "2 m deep", "6 m down", "at 1.5 m".
    for i in 0..n {
        if r.used[i] || f.quantities.point[2].is_some() {
            continue;
        }
        // "D2" in compass shorthand ("N5 E-3 D2") is a depth too.
        let d = r
            .prev(i)
            .and_then(|k| r.items.get(k))
            .and_then(|it| r.tokens.get(it.start))
            .and_then(Token::word)
            == Some("d");
        let cue_before = d
            || matches!(
                r.prev_sense(i),
                Some(Sense::Depth | Sense::Down | Sense::At | Sense::Deep)
            );
        let cue_after = matches!(
            r.next_sense(i),
            Some(Sense::Depth | Sense::Deep | Sense::Down)
        );
        if let (true, Some((v, _))) = (cue_before || cue_after, r.number(i)) {
            r.used[i] = true;
            let mut end = r.items[i].end;
            if let Some(k) = r.next(i).filter(|_| cue_after) {
                r.used[k] = true;
                end = r.items[k].end;
            }
            let cue = r.prev(i).filter(|_| cue_before);
            if let Some(k) = cue {
                r.used[k] = true;
            }
            let start = cue.map_or(r.items[i].start, |k| r.items[k].start);
            f.quantities.point[2] = Some(Slot {
                value: v,
                span: (start, end),
            });
        }
    }
}

/// Three bare numbers in a row: coordinates.
/// "Coordinates (x, y, z) = (-20, 5, 3)": the three axes, then their numbers.
pub(super) fn legend_before(r: &mut Reader, f: &mut Frame) -> bool {
    let axis = |s: Option<Sense>| match s {
        Some(Sense::Axis(k)) => Some(usize::from(k)),
        Some(Sense::Face(Face::North)) => Some(0),
        Some(Sense::Face(Face::East)) => Some(1),
        Some(Sense::Depth | Sense::Down | Sense::Deep) => Some(2),
        _ => None,
    };
    for i in 0..r.items.len() {
        let mut at = vec![i];
        while at.len() < 3 {
            match at.last().and_then(|&k| r.next(k)) {
                Some(k) => at.push(k),
                None => return false,
            }
        }
        let Some(axes) = at
            .iter()
            .map(|&k| axis(r.sense(k)))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let Some(first_number) = r.next(at[2]).filter(|&k| starts_triple(r, k)) else {
            continue;
        };
        let mut seen = [false; 3];
        for &k in &axes {
            seen[k] = true;
        }
        if !seen.iter().all(|&s| s) {
            continue;
        }
        let mut j = Some(first_number);
        for (m, &k) in axes.iter().enumerate() {
            let Some(n) = j else { return false };
            let Some((v, _)) = r.number(n) else {
                return false;
            };
            f.quantities.point[k] = Some(Slot {
                value: v,
                span: (r.items[at[m]].start, r.items[n].end),
            });
            r.used[n] = true;
            r.used[at[m]] = true;
            j = r.next(n);
        }
        return true;
    }
    false
}

/// "position 4, -4, 3 (north, east, depth)": three numbers, then the axis each one is.
pub(super) fn legend_point(r: &mut Reader, f: &mut Frame) -> bool {
    let axis = |s: Option<Sense>| match s {
        Some(Sense::Face(Face::North)) => Some((0, 1.0)),
        Some(Sense::Face(Face::South)) => Some((0, -1.0)),
        Some(Sense::Face(Face::East)) => Some((1, 1.0)),
        Some(Sense::Face(Face::West)) => Some((1, -1.0)),
        Some(Sense::Depth | Sense::Down | Sense::Deep) => Some((2, 1.0)),
        Some(Sense::Axis(k)) => Some((usize::from(k), 1.0)),
        _ => None,
    };
    for i in 0..r.items.len() {
        if !starts_triple(r, i) {
            continue;
        }
        let mut at = vec![i];
        while at.len() < 6 {
            match at.last().and_then(|&k| r.next(k)) {
                Some(k) => at.push(k),
                None => return false,
            }
        }
        let axes: Vec<_> = at[3..].iter().map(|&k| axis(r.sense(k))).collect();
        let Some(axes) = axes.into_iter().collect::<Option<Vec<_>>>() else {
            continue;
        };
        // (The legend after the numbers; `legend_before` reads "(x, y, z) = (-20, 5, 3)".)
        let mut seen = [false; 3];
        for &(k, _) in &axes {
            seen[k] = true;
        }
        if !seen.iter().all(|&s| s) {
            continue;
        }
        // Each value's words run to its axis in the legend, so the explanation quotes both.
        for (m, (&(k, sign), &j)) in axes.iter().zip(&at[..3]).enumerate() {
            let Some((v, _)) = r.number(j) else {
                return false;
            };
            f.quantities.point[k] = Some(Slot {
                value: sign * v,
                span: (r.items[j].start, r.items[at[3 + m]].end),
            });
        }
        for &k in &at {
            r.used[k] = true;
        }
        return true;
    }
    false
}

pub(super) fn starts_triple(r: &Reader, i: usize) -> bool {
    let mut j = Some(i);
    for _ in 0..3 {
        match j {
            Some(at) if matches!(r.sense(at), Some(Sense::Number(_))) => j = r.next(at),
            _ => return false,
        }
    }
    true
}
