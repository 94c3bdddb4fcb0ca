//! Reads one clause into a frame: the verbs it holds and every slot value, each with the token
//! span that produced it. Numbers are given a role (standoff, depth, capture interval,
//! duration) from the cue words around them; nothing here knows the site.

use aquachat_runtime::plan::{Band, DefectKind, Detail, Face, Pattern};

use super::clauses::Clause;
use super::frame::{CageRef, First, Frame, Measure, Slot, slot};
use super::lexicon::{Act, Conn, Item, Sense};
use super::normalise::{TokKind, Token};

mod points;
mod statements;

use points::{compass_pairs, compass_point, starts_triple};
use statements::is_statement;

fn quiet(s: Sense) -> bool {
    matches!(
        s,
        Sense::Article | Sense::Filler | Sense::Be | Sense::Context | Sense::Conn(_)
    )
}

/// The reader of one clause: items, and the command's tokens for spelling checks.
struct Reader<'a> {
    items: &'a [Item],
    tokens: &'a [Token],
    used: Vec<bool>,
}

impl Reader<'_> {
    fn sense(&self, i: usize) -> Option<Sense> {
        self.items.get(i).map(|it| it.sense)
    }

    /// The nearest item before `i` that is not an article or filler.
    fn prev(&self, i: usize) -> Option<usize> {
        (0..i).rev().find(|&j| !quiet(self.items[j].sense))
    }

    fn next(&self, i: usize) -> Option<usize> {
        (i + 1..self.items.len()).find(|&j| !quiet(self.items[j].sense))
    }

    fn prev_sense(&self, i: usize) -> Option<Sense> {
        self.prev(i).and_then(|j| self.sense(j))
    }

    fn next_sense(&self, i: usize) -> Option<Sense> {
        self.next(i).and_then(|j| self.sense(j))
    }

    /// Whether a comma stands between items `j` and `i` (clauses hold no comma items).
    fn comma_between(&self, j: usize, i: usize) -> bool {
        let (Some(a), Some(b)) = (self.items.get(j), self.items.get(i)) else {
            return false;
        };
        self.tokens
            .get(a.end..b.start)
            .is_some_and(|t| t.iter().any(|t| t.kind == TokKind::Comma))
    }

    /// The word of the token just before item `i`'s first token, skipping articles.
    fn word_before(&self, i: usize) -> Option<&str> {
        let start = self.items.get(i)?.start;
        (0..start)
            .rev()
            .filter_map(|t| self.tokens.get(t).and_then(Token::word))
            .find(|w| !matches!(*w, "the" | "a" | "an"))
    }

    fn word_after(&self, i: usize) -> Option<&str> {
        let end = self.items.get(i)?.end;
        self.tokens.get(end).and_then(Token::word)
    }

    fn number(&self, i: usize) -> Option<(f64, bool)> {
        match self.sense(i)? {
            Sense::Length(v) => Some((v, false)),
            Sense::Number(v) => Some((v, true)),
            _ => None,
        }
    }
}

/// Reads a clause.
pub(super) fn read(clause: &Clause, tokens: &[Token], pen_ids: &[(String, Vec<Token>)]) -> Frame {
    let items = &clause.items;
    let mut r = Reader {
        items,
        tokens,
        used: vec![false; items.len()],
    };
    let span = match (items.first(), items.last()) {
        (Some(a), Some(b)) => (a.start, b.end),
        _ => (0, 0),
    };
    let mut f = Frame {
        span,
        ..Frame::default()
    };
    f.discourse.lead = Some(clause.lead);
    f.discourse.question = clause.question;
    f.discourse.said_then = clause.said_then;
    f.discourse.new_sentence = clause.new_sentence;
    f.verbs.weak_only = true;
    f.scope.cage = find_pen_id(items, tokens, pen_ids);
    compass_point(&mut r, &mut f);
    consume_numbers(&mut r, &mut f);
    let mut negate_next = false;
    let mut negated_list = false;
    let mut except = false;
    // The kind of region (face, band, part) the exception left out first: "all bands except
    // the middle on the north face" leaves out a band; the face after it is where.
    let mut excepted: Option<u8> = None;
    // "is the net ok?", "how does the east side look?": a check for any defect, once the whole
    // clause shows it asks about the net ("how is the current?" does not) and names no defect
    // of its own ("how's the fouling?").
    let mut okay = None;
    let mut surfaces = Vec::new();
    let mut whole = None;
    for (i, it) in items.iter().enumerate() {
        if it.fuzzy {
            f.discourse.fuzzy += 1;
        }
        if it.sense.is_domain() {
            f.scope.domain = true;
        }
        let negated = std::mem::take(&mut negate_next);
        // The last region word was left out by a negation ("skip the top ...").
        let negated_region = std::mem::take(&mut negated_list)
            && matches!(it.sense, Sense::Conn(Conn::And) | Sense::Article);
        if negated
            && matches!(
                it.sense,
                Sense::Face(_) | Sense::Band(_) | Sense::Part(_) | Sense::Defect(_)
            )
        {
            negated_list = true;
        }
        // "all faces except the north one, middle band only": the exception ends there (not
        // at "Exclude: north face").
        if i > 0 && r.comma_between(i - 1, i) && r.sense(i - 1) != Some(Sense::Except) {
            except = false;
        }
        let kind = match it.sense {
            Sense::Face(_) => Some(0),
            Sense::Band(_) => Some(1),
            Sense::Part(_) => Some(2),
            _ => None,
        };
        // ("except the north face and the bottom band": both left out.)
        let joined = items[..i]
            .iter()
            .rev()
            .find(|x| x.sense != Sense::Article)
            .is_some_and(|x| x.sense == Sense::Conn(Conn::And));
        if except && let Some(k) = kind {
            match excepted {
                None => excepted = Some(k),
                Some(e) if e != k && !joined => except = false,
                Some(_) => {}
            }
        }
        match it.sense {
            Sense::Negation => {
                // "cage no 2": a number sign, not a negation.
                if r.prev_sense(i) == Some(Sense::Pen) {
                    continue;
                }
                negate_next = true;
            }
            Sense::Except => {
                except = true;
                excepted = None;
            }
            // "all faces except the west one for holes": what to look for is no exception.
            Sense::For => except = false,
            // "pen B": a pen named by a letter (refused below when the site has none so
            // named, rather than flying the only pen there is).
            Sense::Pen | Sense::Net
                if f.scope.cage.is_none()
                    && r.word_after(i).is_some_and(|w| {
                        w.len() == 1
                            && w.chars().all(|c| c.is_ascii_alphabetic())
                            && !matches!(w, "a" | "i" | "u")
                    }) =>
            {
                f.scope.net.get_or_insert((it.start, it.end));
                let letter = r.word_after(i).unwrap_or_default().to_uppercase();
                f.scope.cage = Some(Slot {
                    value: CageRef::Id(letter),
                    span: (it.start, it.end + 1),
                });
            }
            // ("for see weed and kelp middle band": an "and" between defects joins no places.)
            Sense::Conn(Conn::And)
                if matches!(r.prev_sense(i), Some(Sense::Defect(_)))
                    && matches!(r.next_sense(i), Some(Sense::Defect(_))) => {}
            Sense::Conn(Conn::And) => {
                f.discourse.ands.push(it.start);
                // "skip the top and bottom bands": the negation runs on through the list.
                negate_next = negated_region;
            }
            Sense::Filler | Sense::Article if negated => {
                negate_next = true;
                negated_list = negated_region;
            }
            Sense::Verb { act, weak } => {
                if negated {
                    f.verbs.negated.push(slot(act, it));
                    // "don't take pictures": the noun after a negated light verb goes too.
                    negate_next = act == Act::Capture;
                    // "inspect the net but don't inspect the north face": what follows is
                    // left out.
                    except = except || act == Act::Inspect;
                } else {
                    push_act(&mut f, slot(act, it), weak);
                }
            }
            Sense::Take if negated => negate_next = true,
            Sense::Take => f.verbs.take = true,
            Sense::Image if negated => f.verbs.negated.push(slot(Act::Capture, it)),
            Sense::Image => {
                f.verbs.image = Some((it.start, it.end));
                // "I need the images to estimate coverage": pictures already asked for.
                f.verbs.image_named_before = it
                    .start
                    .checked_sub(1)
                    .and_then(|k| r.tokens.get(k))
                    .and_then(Token::word)
                    .is_some_and(|w| matches!(w, "the" | "those" | "these"));
            }
            Sense::Surface if negated => f.verbs.negated.push(slot(Act::Surface, it)),
            Sense::Surface => surfaces.push(i),
            // A compass word of a point ("north 5, east 0") is no face of the net.
            Sense::Face(_) if r.used[i] => {}
            Sense::Face(face) if negated || except => f.regions.except_faces.push(slot(face, it)),
            Sense::Face(face) => f.regions.faces.push(slot(face, it)),
            Sense::FaceFirst(face) => f.regions.first = Some(slot(First::Face(face), it)),
            Sense::BandFirst(band) => f.regions.first = Some(slot(First::Band(band), it)),
            // "the northeast face": the net has four faces, none of them that.
            Sense::Corner2(..)
                if r.next(i).is_some_and(|j| {
                    r.sense(j) == Some(Sense::Side)
                        && r.items
                            .get(j)
                            .and_then(|s| r.tokens.get(s.start))
                            .and_then(Token::word)
                            .is_some_and(|w| w.starts_with("face"))
                }) =>
            {
                let end = r
                    .next(i)
                    .and_then(|j| r.items.get(j))
                    .map_or(it.end, |s| s.end);
                f.regions.no_such_face = Some((it.start, end));
            }
            Sense::Corner2(a, b) => f.regions.corners2.push(slot((a, b), it)),
            // "at around 3 m" means roughly, not all the way round.
            Sense::AllFaces
                if !matches!(r.next_sense(i), Some(Sense::Length(_) | Sense::Number(_))) =>
            {
                f.regions.all_faces = Some((it.start, it.end));
            }
            Sense::Relation(rel) => f.regions.relation = Some(slot(rel, it)),
            // "Skip the rest, just come back to base": no more work, not another place.
            Sense::Rest if negated || except => {}
            Sense::Rest => {
                f.regions.all_faces = Some((it.start, it.end));
                f.regions.rest = Some((it.start, it.end));
            }
            Sense::Whole => whole = Some((it.start, it.end)),
            Sense::SameDepth => f.quantities.same_depth = Some((it.start, it.end)),
            Sense::PointWord => f.quantities.place_word = Some((it.start, it.end)),
            Sense::Band(band) if negated || except => f.regions.except_bands.push(slot(band, it)),
            Sense::Band(band) => f.regions.bands.push(slot(band, it)),
            Sense::Deep => {
                // "2 m deep" is a depth, read with its number.
                let after_number =
                    matches!(r.prev_sense(i), Some(Sense::Length(_) | Sense::Number(_)));
                if !r.used[i] && !after_number {
                    f.regions.bands.push(slot(Band::Bottom, it));
                }
            }
            Sense::Part(part) if negated || except => f.regions.except_parts.push(slot(part, it)),
            Sense::Part(part) => f.regions.parts.push(slot(part, it)),
            // "don't use a spiral": the other pattern that covers the same net.
            Sense::Pattern(p) if negated && f.manner.pattern.is_none() => {
                let other = match p {
                    Pattern::Helix => Pattern::Zigzag,
                    Pattern::Zigzag => Pattern::Auto,
                    Pattern::Orbit | Pattern::Auto => Pattern::Auto,
                };
                f.manner.pattern = Some(slot(other, it));
                f.manner.not_pattern = Some(p);
            }
            Sense::Pattern(p) if f.manner.pattern.is_none() => f.manner.pattern = Some(slot(p, it)),
            // "no need for high detail", "not a quick look": the other detail, and it stands.
            Sense::Detail(d) if negated => {
                let other = match d {
                    Detail::High => Detail::Normal,
                    Detail::Normal => Detail::High,
                };
                f.manner.detail = Some(slot(other, it));
            }
            // High wins: "a quick but thorough look" is a careful one.
            Sense::Detail(d)
                if f.manner
                    .detail
                    .as_ref()
                    .is_none_or(|old| old.value == Detail::Normal) =>
            {
                f.manner.detail = Some(slot(d, it));
            }
            Sense::Defect(kind) if negated || except => {
                f.manner.except_defects.push(slot(kind, it))
            }
            // "a fouling issue", "weed problems": the kind, said with a word for any.
            Sense::Defect(DefectKind::Any)
                if f.manner
                    .defects
                    .last()
                    .is_some_and(|d| d.value != DefectKind::Any && d.span.1 == it.start) =>
            {
                if let Some(d) = f.manner.defects.last_mut() {
                    d.span.1 = it.end;
                }
            }
            Sense::Defect(kind) if !f.manner.defects.iter().any(|d| d.value == kind) => {
                f.manner.defects.push(slot(kind, it));
            }
            Sense::Net | Sense::Pen => {
                f.scope.net.get_or_insert((it.start, it.end));
            }
            Sense::PenPlural => {
                f.scope.net.get_or_insert((it.start, it.end));
                if r.prev_sense(i) == Some(Sense::All) && f.scope.cage.is_none() {
                    f.scope.cage = Some(slot(CageRef::All, it));
                }
            }
            Sense::Ordinal(n) => {
                let before_pen = matches!(
                    r.next_sense(i),
                    Some(Sense::Pen | Sense::Net | Sense::PenPlural)
                );
                if before_pen && f.scope.cage.is_none() {
                    f.scope.cage = Some(slot(CageRef::Ordinal(n), it));
                }
                // "..., and a third at north -6": one more of what came before.
                let one_more = n >= 2
                    && !before_pen
                    && it
                        .start
                        .checked_sub(1)
                        .and_then(|k| r.tokens.get(k))
                        .and_then(Token::word)
                        == Some("a");
                if one_more {
                    f.discourse.again = true;
                }
            }
            Sense::Side | Sense::Area => f.regions.region_noun = true,
            Sense::Corner => {
                f.regions.corner = true;
                f.regions.region_noun = true;
            }
            // "5 metres north of the base": the base is where the point is measured from (not
            // "north -8 east -7 depth 0 - basically next to the base").
            Sense::Base
                if (f.quantities.point[0].is_some() || f.quantities.point[1].is_some())
                    && f.quantities.from_pen_centre.is_none()
                    && {
                        let w = |k: usize| r.tokens.get(k).and_then(Token::word);
                        let mut k = it.start.checked_sub(1);
                        if k.and_then(w)
                            .is_some_and(|x| matches!(x, "the" | "our" | "your"))
                        {
                            k = k.and_then(|k| k.checked_sub(1));
                        }
                        k.and_then(w).is_some_and(|x| matches!(x, "of" | "from"))
                    } =>
            {
                f.quantities.from_base = Some((it.start, it.end));
            }
            Sense::Base => {
                f.scope.base = Some((it.start, it.end));
                f.scope.at_base = r.prev_sense(i) == Some(Sense::At);
            }
            Sense::Up => f.quantities.up = true,
            Sense::Down => f.quantities.down = true,
            Sense::Relative => f.regions.relative = Some((it.start, it.end)),
            Sense::Closest => f.quantities.closest = Some((it.start, it.end)),
            Sense::Close => f.quantities.close = Some((it.start, it.end)),
            // "is the west side clean?": a question about the net, not a cleaning job.
            // Not "can the ROV clean the growth?": that asks for cleaning.
            Sense::Unsupported
                if f.discourse.question
                    && r.items.first().is_some_and(|x| x.sense == Sense::Be)
                    && matches!(r.tokens.get(it.start).and_then(Token::word), Some("clean")) =>
            {
                let any = f.manner.defects.iter().any(|d| d.value == DefectKind::Any);
                f.manner
                    .defects
                    .extend((!any).then(|| slot(DefectKind::Any, it)));
            }
            // "check the repair" names a thing, not a job ("the water temperature" is still
            // a measurement).
            Sense::Unsupported
                if it.end == it.start + 1
                    && matches!(
                        r.tokens.get(it.start).and_then(Token::word),
                        Some("repair" | "repairs" | "repaired" | "feed" | "clean" | "mend")
                    )
                    && matches!(
                        it.start
                            .checked_sub(1)
                            .and_then(|k| r.tokens.get(k))
                            .and_then(Token::word),
                        Some("the" | "a" | "my" | "our" | "their")
                    ) => {}
            // "a pre-repair survey", "the net crew will fix it", "the cleaning crew will do the
            // washing": someone else's work, or work to come, told; not asked of the vehicle.
            Sense::Unsupported
                if {
                    let w = |k: usize| r.tokens.get(k).and_then(Token::word);
                    let before: Vec<&str> = (it.start.saturating_sub(4)..it.start)
                        .filter_map(w)
                        .collect();
                    // (Not "will you clean the net?": that asks the vehicle.)
                    let others_will = before
                        .windows(2)
                        .any(|p| p[1] == "will" && !matches!(p[0], "you" | "u" | "it" | "rov"));
                    before.last() == Some(&"pre") || others_will
                } =>
            {
                f.discourse.context.push((it.start, it.end));
            }
            // "we replaced a panel on the east face last week": work done, told; not asked.
            Sense::Unsupported
                if it.end == it.start + 1
                    && r.tokens
                        .get(it.start)
                        .and_then(Token::word)
                        .is_some_and(|w| w.ends_with("ed")) =>
            {
                f.discourse.context.push((it.start, it.end));
            }
            Sense::Unsupported if !negated => f.verbs.unsupported = Some((it.start, it.end)),
            Sense::FactQuestion => f.verbs.fact = Some((it.start, it.end)),
            Sense::ToAll => {
                // "helix at 1.5 m each", "spiral at 2 m both times": what came before is for
                // each, when nothing of value follows.
                let trailing = r.tokens.get(it.start).and_then(Token::word) == Some("each")
                    || r.items[i + 1..]
                        .iter()
                        .all(|x| !super::explain::carries_value(x.sense));
                f.discourse.to_all = Some(if trailing { 0 } else { it.start });
            }
            Sense::SameSettings => f.discourse.same_settings = Some((it.start, it.end)),
            Sense::AtEach => f.discourse.at_each = Some((it.start, it.end)),
            Sense::Here => f.discourse.here = Some((it.start, it.end)),
            Sense::SamePass => f.discourse.same_pass = Some((it.start, it.end)),
            Sense::Again => f.discourse.again = true,
            Sense::Same => f.discourse.same = true,
            Sense::Twice => {
                f.discourse.again = true;
                f.discourse.passes = Some(slot(2, it));
                // "then do it twice more": two after the first.
                f.discourse.more = r.tokens.get(it.end).and_then(Token::word) == Some("more");
            }
            // "what is on the net?", "tell me what the net looks like", but not "inspect what
            // looks like a hole": after an order to inspect, a question word asks nothing.
            Sense::Question
                if !items[..i].iter().any(|x| {
                    matches!(
                        x.sense,
                        Sense::Verb {
                            act: Act::Inspect,
                            weak: false
                        }
                    )
                }) =>
            {
                f.discourse.question = true
            }
            Sense::Question => {}
            // The letters of compass shorthand ("N5 E-3") were read with their numbers.
            Sense::Unknown if r.used[i] => {}
            Sense::Unknown => f.discourse.unknown.push((it.start, it.end)),
            Sense::Context => f.discourse.context.push((it.start, it.end)),
            Sense::Unmodelled => f.scope.unmodelled = Some((it.start, it.end)),
            // "8 m east of the pen centre": the centre is where the point is measured from;
            // "60 feet directly below the pen centre": under it.
            Sense::InsideNet
                if f.quantities.point[0].is_some()
                    || f.quantities.point[1].is_some()
                    || r.prev_sense(i) == Some(Sense::Depth) =>
            {
                f.quantities.from_pen_centre = Some((it.start, it.end));
            }
            Sense::InsideNet => f.scope.inside = Some((it.start, it.end)),
            Sense::Okay if f.discourse.question => okay = Some(slot(DefectKind::Any, it)),
            Sense::Length(_) | Sense::Number(_) if !r.used[i] => classify_number(&r, i, &mut f),
            Sense::Duration(v) => {
                if r.prev_sense(i) == Some(Sense::Every) {
                    f.quantities.time_every = Some((it.start, it.end));
                } else if f.quantities.duration.is_none() {
                    f.quantities.duration = Some(slot(
                        Measure {
                            value: v,
                            guessed: false,
                        },
                        it,
                    ));
                }
            }
            _ => {}
        }
    }
    if let Some(any) = okay
        && f.manner.defects.is_empty()
        && (f.has_region() || f.scope.net.is_some() || f.scope.cage.is_some())
    {
        f.manner.defects.push(any);
    }
    // "a full inspection", "the whole pen": all of the net, when no side is named.
    if let Some(span) = whole
        && f.regions.faces.is_empty()
        && f.regions.corners2.is_empty()
        && f.regions.all_faces.is_none()
    {
        f.regions.all_faces = Some(span);
    }
    // A "surface" that bounds a depth range ("between the surface and 3 m") is no place.
    for i in surfaces.into_iter().filter(|&i| !r.used[i]) {
        resolve_surface(&r, i, &mut f);
    }
    let polite = items
        .first()
        .and_then(|it| tokens.get(it.start))
        .and_then(Token::word)
        .is_some_and(|w| {
            // ("mind checking?" is "would you mind checking?")
            matches!(
                w,
                "can"
                    | "could"
                    | "would"
                    | "will"
                    | "please"
                    | "may"
                    | "mind"
                    | "pls"
                    | "plz"
                    | "kindly"
            )
        });
    f.discourse.asks = f.discourse.question && !polite;
    f.discourse.asks_what = f.discourse.asks
        && items
            .first()
            .and_then(|it| tokens.get(it.start))
            .and_then(Token::word)
            .is_some_and(|w| matches!(w, "what" | "whats"));
    let word_at = |t: usize| tokens.get(t).and_then(Token::word);
    let last_word = (f.span.0..f.span.1).rev().find_map(word_at);
    f.discourse.asks_meaning = f.discourse.question
        && matches!(word_at(f.span.0), Some("what" | "how" | "whats"))
        && matches!(word_at(f.span.0 + 1), Some("does" | "do" | "is"))
        && matches!(
            last_word,
            Some("do" | "does" | "mean" | "means" | "work" | "works")
        );
    f.discourse.statement = is_statement(&r, &f);
    // ... or "that face", "that whole face": the face just named or moved to.
    let side = |w: Option<&str>| matches!(w, Some("face" | "side" | "wall"));
    let w = |k: usize| r.tokens.get(k).and_then(Token::word);
    f.discourse.of_it = (f.span.0..f.span.1).find_map(|t| {
        let len = if w(t) == Some("its") {
            1
        } else if (w(t) == Some("of") && w(t + 1) == Some("it"))
            || (w(t) == Some("that") && side(w(t + 1)))
        {
            2
        } else if w(t) == Some("that") && w(t + 1) == Some("whole") && side(w(t + 2)) {
            3
        } else {
            return None;
        };
        Some((t, t + len))
    });
    f
}

fn push_act(f: &mut Frame, act: Slot<Act>, weak: bool) {
    if !weak {
        f.verbs.weak_only = false;
    }
    if !f.verbs.acts.iter().any(|a| a.value == act.value) {
        f.verbs.acts.push(act);
    }
}

/// A pen id spelled out in full ("cage-1", "north-pen"), matched token by token.
fn find_pen_id(
    items: &[Item],
    tokens: &[Token],
    pen_ids: &[(String, Vec<Token>)],
) -> Option<Slot<CageRef>> {
    let (first, last) = (items.first()?.start, items.last()?.end);
    let clause = tokens.get(first..last)?;
    for (id, id_tokens) in pen_ids {
        let n = id_tokens.len();
        if n == 0 || n > clause.len() {
            continue;
        }
        for (k, window) in clause.windows(n).enumerate() {
            // A correction dropped it: "cage 1, no, go home".
            let dropped = items
                .iter()
                .any(|it| it.start == first + k && it.sense == Sense::Filler);
            if !dropped && window.iter().zip(id_tokens).all(|(a, b)| a.kind == b.kind) {
                return Some(Slot {
                    value: CageRef::Id(id.clone()),
                    span: (first + k, first + k + n),
                });
            }
        }
    }
    None
}

/// Numbers that belong to a neighbour rather than standing alone: "cage 2", "x 3",
/// "3 pictures", and runs after "point".
fn consume_numbers(r: &mut Reader, f: &mut Frame) {
    for i in 0..r.items.len() {
        if r.used[i] {
            continue;
        }
        let Some((value, _)) = r.number(i) else {
            continue;
        };
        let it = r.items[i];
        // "circle the pen three times": passes, not pen number three. "two consecutive helix
        // passes": a word or two may say what kind.
        let pass_word = |t: usize| {
            matches!(
                r.tokens.get(t).and_then(Token::word),
                Some(
                    "times" | "laps" | "lap" | "passes" | "pass" | "circuits" | "rounds" | "loops"
                )
            )
        };
        let described = |t: usize| {
            r.items.iter().any(|x| {
                x.start == t
                    && matches!(
                        x.sense,
                        Sense::Unknown | Sense::Pattern(_) | Sense::Detail(_) | Sense::Whole
                    )
            })
        };
        // ("two more times": after the first.)
        let more = |t: usize| r.tokens.get(t).and_then(Token::word) == Some("more");
        let pass_at = (it.end..it.end + 3)
            .take_while(|&t| pass_word(t) || described(t) || more(t))
            .find(|&t| pass_word(t));
        if let (Some(t), Some(Sense::Number(_))) = (pass_at, r.sense(i)) {
            r.used[i] = true;
            f.discourse.more = (it.end..=t + 1).any(more);
            if (1.0..=10.0).contains(&value) && value.fract() == 0.0 {
                f.discourse.passes = Some(Slot {
                    value: value as u32,
                    span: (it.start, t + 1),
                });
                f.discourse.again = value > 1.0;
            }
            continue;
        }
        if depth_range(r, i, f) {
            continue;
        }
        let prev = r.prev(i);
        let prev_sense = prev.and_then(|j| r.sense(j));
        // "cage no 2", "pen #2", "cage 2"
        // Not across a comma: "helix the whole net, one point eight off" is a distance.
        let same_phrase = prev.is_some_and(|j| !r.comma_between(j, i));
        let after_pen = same_phrase
            && (prev_sense == Some(Sense::Pen)
                || prev_sense == Some(Sense::Net)
                || (prev_sense == Some(Sense::Negation)
                    && prev.is_some_and(|j| r.prev_sense(j) == Some(Sense::Pen))));
        if after_pen && matches!(r.sense(i), Some(Sense::Number(_))) {
            r.used[i] = true;
            if !matches!(
                f.scope.cage,
                Some(Slot {
                    value: CageRef::Id(_),
                    ..
                })
            ) {
                f.scope.cage = Some(slot(CageRef::Number(value), &it));
            }
            continue;
        }
        if let Some(Sense::Axis(k)) = prev_sense {
            r.used[i] = true;
            // The span takes the axis: "x 7" is the value.
            let start = prev
                .and_then(|j| r.items.get(j))
                .map_or(it.start, |a| a.start);
            if let Some(cell) = f.quantities.point.get_mut(usize::from(k)) {
                *cell = Some(Slot {
                    value,
                    span: (start, it.end),
                });
            }
            continue;
        }
        // "the point north 4 east 4", "north 5, east 0, depth 2", "east 6 north 0": compass
        // coordinates, north and east positive, once a point is named or two of them are
        // given.
        let named_point =
            r.items.iter().any(|x| x.sense == Sense::PointWord) || compass_pairs(r) >= 2;
        if let (true, Some(Sense::Face(face))) = (named_point, prev_sense) {
            let (k, sign) = match face {
                Face::North => (0, 1.0),
                Face::South => (0, -1.0),
                Face::East => (1, 1.0),
                Face::West => (1, -1.0),
                Face::All => (usize::MAX, 0.0),
            };
            // Not over an axis `compass_point` read ("2 north 5 east 3 m": the 3 is no east).
            if let Some(cell) = f.quantities.point.get_mut(k).filter(|c| c.is_none()) {
                r.used[i] = true;
                if let Some(j) = prev {
                    r.used[j] = true;
                }
                // The span takes the compass word: "west 10" is the value, not "10" alone.
                let start = prev
                    .and_then(|j| r.items.get(j))
                    .map_or(it.start, |p| p.start);
                *cell = Some(Slot {
                    value: sign * value,
                    span: (start, it.end),
                });
                continue;
            }
        }
        // "three pictures", "one photograph", but not "standoff two, pictures every 2 m".
        let before_image = r.next(i).is_some_and(|j| {
            matches!(
                r.sense(j),
                Some(
                    Sense::Image
                        | Sense::Verb {
                            act: Act::Capture,
                            ..
                        }
                )
            ) && !r.comma_between(i, j)
        });
        if before_image && matches!(r.sense(i), Some(Sense::Number(_))) {
            r.used[i] = true;
            if (1.0..=20.0).contains(&value) && value.fract() == 0.0 {
                f.verbs.count = Some(slot(value as u32, &it));
            }
            continue;
        }
        // Not where compass words gave the point: "a point 1 m outside it, at 5 north 0 east".
        let compass_read = f.quantities.point[..2].iter().all(Option::is_some);
        if !compass_read && (prev_sense == Some(Sense::PointWord) || starts_triple(r, i)) {
            let mut k = 0;
            let mut j = Some(i);
            while let Some(at) = j {
                let Some((v, _)) = r.number(at) else { break };
                if k < 3 {
                    f.quantities.point[k] = Some(slot(v, &r.items[at]));
                }
                r.used[at] = true;
                k += 1;
                j = r.next(at);
            }
        }
    }
    // "depth 2" with x and y given is the third coordinate.
    if f.quantities.point[0].is_some()
        && f.quantities.point[1].is_some()
        && f.quantities.point[2].is_none()
    {
        for i in 0..r.items.len() {
            if r.used[i] {
                continue;
            }
            let cue = matches!(r.prev_sense(i), Some(Sense::Depth | Sense::Down))
                || matches!(r.next_sense(i), Some(Sense::Depth | Sense::Deep));
            if let (true, Some((v, _))) = (cue, r.number(i)) {
                r.used[i] = true;
                if let Some(n) = r.next(i)
                    && r.sense(n) == Some(Sense::Deep)
                {
                    r.used[n] = true;
                }
                f.quantities.point[2] = Some(slot(v, &r.items[i]));
                break;
            }
        }
    }
    // "go to E 20, N -15, 5 m", "north 5 east 5, 2 m": a length right after the two
    // coordinates, with no cue of its own, is the depth.
    if let ([Some(x), Some(y), None], true) = (&f.quantities.point, f.quantities.depth.is_none()) {
        let after = x.span.1.max(y.span.1);
        let depth = (0..r.items.len()).find(|&i| {
            !r.used[i]
                && r.items[i].start >= after
                && matches!(r.sense(i), Some(Sense::Length(_)))
                && !matches!(
                    r.prev_sense(i),
                    Some(Sense::Distance | Sense::From | Sense::Every | Sense::Interval)
                )
                && !matches!(r.next_sense(i), Some(Sense::Distance | Sense::From))
        });
        if let Some(i) = depth
            && let Some((v, _)) = r.number(i)
        {
            r.used[i] = true;
            f.quantities.point[2] = Some(slot(v, &r.items[i]));
        }
    }
    // "ten metres north of the base, at the surface": depth 0.
    let placed = f.quantities.point[0].is_some() || f.quantities.point[1].is_some();
    if placed && f.quantities.point[2].is_none() && f.quantities.depth.is_none() {
        let surface = (0..r.items.len()).find(|&i| {
            !r.used[i] && r.sense(i) == Some(Sense::Surface) && r.word_before(i) == Some("at")
        });
        if let Some(i) = surface {
            r.used[i] = true;
            f.quantities.point[2] = Some(slot(0.0, &r.items[i]));
        }
    }
}

/// "between 2 and 4 m deep", "at depths from 1 to 3 m": two numbers joined by "and" or "to"
/// after "between" or "from", with a depth word before or after. True when read.
fn depth_range(r: &mut Reader, i: usize, f: &mut Frame) -> bool {
    // "between the surface and 3.5 m": from the top down to that depth.
    let surface = r.prev(i).filter(|&j| {
        r.sense(j) == Some(Sense::Surface)
            && i > 0
            && r.sense(i - 1) == Some(Sense::Conn(Conn::And))
    });
    let between = surface
        .and_then(|j| r.prev(j))
        .filter(|&j| r.sense(j) == Some(Sense::Between));
    if let (Some(s), Some(b), Some((hi, _))) = (surface, between, r.number(i)) {
        r.used[i] = true;
        r.used[s] = true;
        f.quantities.depth_range = Some(Slot {
            value: (0.0, hi),
            span: (r.items[b].start, r.items[i].end),
        });
        return true;
    }
    let opener = r
        .prev(i)
        .filter(|&j| matches!(r.sense(j), Some(Sense::Between | Sense::From)));
    // `next` skips connectors, so the joint is read directly after the number.
    let joint =
        Some(i + 1).filter(|&j| matches!(r.sense(j), Some(Sense::To | Sense::Conn(Conn::And))));
    let (Some(opener), Some(joint)) = (opener, joint) else {
        return false;
    };
    let Some(k) = r.next(joint) else {
        return false;
    };
    let (Some((lo, _)), Some((hi, _))) = (r.number(i), r.number(k)) else {
        return false;
    };
    let after = r.next(k);
    let deep_after = after.filter(|&j| matches!(r.sense(j), Some(Sense::Depth | Sense::Deep)));
    let depth_before = r
        .prev(opener)
        .is_some_and(|j| r.sense(j) == Some(Sense::Depth));
    if deep_after.is_none() && !depth_before {
        return false;
    }
    for j in [i, k].into_iter().chain(deep_after) {
        r.used[j] = true;
    }
    let end = deep_after.unwrap_or(k);
    f.quantities.depth_range = Some(Slot {
        value: (lo, hi),
        span: (r.items[opener].start, r.items[end].end),
    });
    true
}

/// Gives a length (or a bare number) its role from the cue words beside it.
fn classify_number(r: &Reader, i: usize, f: &mut Frame) {
    let Some((value, guessed)) = r.number(i) else {
        return;
    };
    let it = r.items[i];
    let m = slot(Measure { value, guessed }, &it);
    if depth_bound(r, i, f, &m) {
        return;
    }
    let mut prev = r.prev_sense(i);
    let next = r.next_sense(i);
    if prev == Some(Sense::NoCloser) {
        f.quantities.no_closer.get_or_insert(m);
        return;
    }
    // "go up two metres" (not "up to"): a climb by that much from wherever the vehicle is.
    if prev == Some(Sense::Up)
        && matches!(it.sense, Sense::Length(_))
        && let Some(j) = r.prev(i)
    {
        f.regions.relative = Some((r.items[j].start, it.end));
        return;
    }
    let mut prev2 = r.prev(i).and_then(|j| r.prev_sense(j));
    if matches!(prev, Some(Sense::AtMost | Sense::AtLeast)) {
        // "no more than 2 m from the net": read as if the cue were not there.
        let before = r.prev(i).and_then(|j| r.prev(j));
        prev = before.and_then(|j| r.sense(j));
        prev2 = before.and_then(|j| r.prev_sense(j));
    }
    // "capture spacing 2 m", "photo interval of 1 m": the spacing word before the number.
    // "standoff 1 m, photo interval 0.5 m": the interval word after a comma is the next
    // number's.
    let interval_next = r
        .next(i)
        .is_some_and(|j| r.sense(j) == Some(Sense::Interval) && !r.comma_between(i, j));
    let every = prev == Some(Sense::Every)
        || interval_next
        || prev == Some(Sense::Interval)
        || (prev2 == Some(Sense::Interval) && prev == Some(Sense::Filler));
    // "dive to 3 m", "rise to 1 m", "go up to 1 m": a number after "to" with a vertical
    // move is a depth.
    let vertical = f.quantities.down
        || f.quantities.up
        || has_dive(r)
        || f.verbs.acts.iter().any(|a| a.value == Act::Surface);
    // "2 m standoff", "3 m off": a distance word right after the number is its (not "at a
    // depth of 4 m, standoff 2 m": that one is the next number's).
    let distance_next = r
        .next(i)
        .is_some_and(|j| r.sense(j) == Some(Sense::Distance) && !r.comma_between(i, j));
    // "3 m down" is a depth too. Not "at 4 m depth, 2 m off": the depth word was the 4's.
    let depth = (matches!(prev, Some(Sense::Depth | Sense::Down)) && !distance_next)
        || matches!(next, Some(Sense::Depth | Sense::Deep | Sense::Down))
        || (prev == Some(Sense::To) && vertical);
    let standoff = matches!(prev, Some(Sense::Distance | Sense::From | Sense::Closest))
        || distance_next
        || (prev == Some(Sense::At) && next == Some(Sense::From));
    // "inspect the net down to 3 m": from the top down to that depth, not the band at it.
    let inspects = f.verbs.acts.iter().any(|a| a.value == Act::Inspect);
    if depth
        && prev == Some(Sense::To)
        && f.quantities.down
        && inspects
        && f.quantities.depth_range.is_none()
    {
        f.quantities.depth_range = Some(Slot {
            value: (0.0, value),
            span: m.span,
        });
        return;
    }
    let target = if every {
        &mut f.quantities.every
    } else if depth {
        &mut f.quantities.depth
    } else if standoff {
        &mut f.quantities.standoff
    } else {
        // A bare number with no cue at all is probably not a measure.
        let cue = matches!(
            prev,
            Some(Sense::At | Sense::To | Sense::For | Sense::Verb { .. })
        );
        if guessed && !cue {
            f.discourse.stray_numbers.push(m.span);
            return;
        }
        f.quantities.loose.push((m, prev == Some(Sense::To)));
        return;
    };
    if target.is_none() {
        *target = Some(m);
    }
}

/// Reads the number at `i` as a depth bound when a cue says so: "shallower than 3 m", "above
/// a depth of 3 m", "at a depth of no more than 2 m", "don't go deeper than 3 m" (ceilings),
/// "deeper than 2 m" (a floor). True when it did.
fn depth_bound(r: &Reader, i: usize, f: &mut Frame, m: &Slot<Measure>) -> bool {
    let prev = r.prev(i);
    let prev2 = prev.and_then(|j| r.prev(j));
    let sense = |j: Option<usize>| j.and_then(|j| r.sense(j));
    // "don't go deeper than 3 m", "without going below 3 m": a negation just before turns a
    // floor into a ceiling.
    let negated = r.items[i.saturating_sub(4)..i]
        .iter()
        .any(|it| it.sense == Sense::Negation);
    let below = prev.is_some_and(|j| {
        r.sense(j) == Some(Sense::Depth)
            && matches!(
                r.tokens.get(r.items[j].start).and_then(Token::word),
                Some("below" | "beneath" | "under" | "underneath")
            )
    });
    let near_depth = sense(prev2) == Some(Sense::Depth)
        || matches!(r.next_sense(i), Some(Sense::Deep | Sense::Depth));
    let (ceiling, cue) = match (sense(prev2), sense(prev)) {
        (_, Some(Sense::Shallower)) => (true, prev),
        (_, Some(Sense::Deeper)) => (negated, prev),
        (_, Some(Sense::AtMost)) if near_depth => (true, prev),
        (_, Some(Sense::AtLeast)) if near_depth => (negated, prev),
        (Some(Sense::Shallower), Some(Sense::Depth)) => (true, prev2),
        (Some(Sense::Deeper), Some(Sense::Depth)) => (negated, prev2),
        _ if below && negated => (true, prev),
        _ => return false,
    };
    let Some(cue) = cue else {
        return false;
    };
    // The slot quotes the cue with the number: "no deeper than 3 m".
    let bound = Slot {
        span: (r.items[cue].start, m.span.1),
        ..m.clone()
    };
    let target = if ceiling {
        &mut f.quantities.max_depth
    } else {
        &mut f.quantities.min_depth
    };
    if target.is_none() {
        *target = Some(bound);
    }
    true
}

fn has_dive(r: &Reader) -> bool {
    r.items.iter().any(|it| it.sense == Sense::Down)
}

/// "surface" is the action (go to the surface, surface!), the top band (near the surface,
/// surface level), or the net itself (the net surface).
fn resolve_surface(r: &Reader, i: usize, f: &mut Frame) {
    let it = r.items[i];
    // The word before, unless punctuation stands between: "approach the cage; surface" is
    // no surface of the cage.
    let glued = (0..it.start)
        .rev()
        .filter_map(|t| r.tokens.get(t))
        .find(|t| !matches!(t.word(), Some("the" | "a" | "an")))
        .is_some_and(|t| t.word().is_some());
    let before = r.word_before(i).filter(|_| glued);
    let after = r.word_after(i);
    let names_net = |j: Option<usize>| {
        matches!(
            j.and_then(|j| r.sense(j)),
            Some(Sense::Net | Sense::Pen | Sense::PenPlural)
        )
    };
    // "the surface of the net", "the net surface".
    let of_net = after == Some("of") && names_net(r.next(i));
    let just_before = r.prev(i).filter(|&j| {
        r.tokens
            .get(r.items[j].end..it.start)
            .is_some_and(|between| {
                between
                    .iter()
                    .all(|t| matches!(t.word(), Some("the" | "a" | "an")))
            })
    });
    let net_surface = before.is_some() && names_net(just_before);
    if of_net || net_surface {
        f.scope.net.get_or_insert((it.start, it.end));
        return;
    }
    // "2 m below the surface" is a depth, already read.
    let depth_ref = matches!(before, Some("below" | "under" | "beneath"))
        && r.prev(i)
            .and_then(|j| r.prev(j))
            .is_some_and(|j| matches!(r.sense(j), Some(Sense::Length(_) | Sense::Number(_))));
    if depth_ref {
        return;
    }
    let near = matches!(
        before,
        Some(
            "near" | "close" | "below" | "under" | "beneath" | "just" | "by" | "along" | "nearest"
        )
    ) || matches!(
        after,
        Some(
            "level" | "layer" | "zone" | "band" | "area" | "region" | "part" | "section" | "waters"
        )
    );
    // "get it up on the surface" takes no picture.
    let other_work = f.verbs.image.is_some()
        || f.verbs
            .acts
            .iter()
            .any(|a| matches!(a.value, Act::Inspect | Act::Capture | Act::Detect));
    if near || (before == Some("at") && other_work) || (other_work && before != Some("to")) {
        f.regions.bands.push(slot(Band::Top, &it));
        f.scope.domain = true;
    } else {
        push_act(f, slot(Act::Surface, &it), false);
    }
}
