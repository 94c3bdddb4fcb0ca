//! Inspections and what follows them: how to fly one, when an earlier one already covers a
//! region, defect detection (which needs imagery first) and reports.

use aquachat_runtime::plan::{Action, Band, DefectKind, Detail, Face, Part, Pattern, Region};

use super::super::explain::Step;
use super::super::frame::{First, Frame, Slot};
use super::super::grounding::{self, trim};
use super::Composer;
use super::places::Pick;

/// How an inspection is to be flown.
#[derive(Clone, PartialEq)]
pub(super) struct Flight {
    pub pattern: Pattern,
    pub standoff_m: f64,
    pub detail: Detail,
    pub capture_every_m: Option<f64>,
}

fn contains(outer: &Region, inner: &Region) -> bool {
    outer.cage == inner.cage
        && (outer.face == Face::All || outer.face == inner.face)
        && (outer.band == Band::All || outer.band == inner.band)
        && (outer.part == Part::All || outer.part == inner.part)
}

impl Composer<'_> {
    /// Applies "using a spiral", "at 3 m", "carefully" to the inspections just planned, and
    /// to the clause that planned them, which "do the same on the south" repeats.
    pub(super) fn modify_previous(&mut self, f: &Frame) -> Result<(), String> {
        let flight = self.flight(f)?;
        for prev in self.prev_frame.iter_mut().chain(self.prev_step.last_mut()) {
            let (m, q) = (&f.manner, &f.quantities);
            if m.pattern.is_some() {
                prev.manner.pattern = m.pattern.clone();
            }
            if m.detail.is_some() {
                prev.manner.detail = m.detail.clone();
            }
            if q.standoff.is_some() {
                prev.quantities.standoff = q.standoff.clone();
            }
            if q.every.is_some() {
                prev.quantities.every = q.every.clone();
            }
        }
        let set_standoff = f.quantities.standoff.is_some()
            || f.quantities.closest.is_some()
            || f.quantities.close.is_some()
            || !f.quantities.loose.is_empty();
        let standoff_words = self.standoff_words(f);
        let q = self.q;
        for &i in &self.prev_inspects {
            let Some(step) = self.steps.get_mut(i) else {
                continue;
            };
            let Action::Inspect {
                pattern,
                standoff_m,
                detail,
                capture_every_m,
                ..
            } = &mut step.action
            else {
                continue;
            };
            // "use a spiral, not a lawnmower": a ruled-out pattern changes only an inspection
            // that had it.
            let ruled_out_only = f
                .manner
                .not_pattern
                .is_some_and(|np| *pattern != np && *pattern != Pattern::Auto);
            if f.manner.pattern.is_some() && !ruled_out_only {
                *pattern = flight.pattern;
            }
            if set_standoff {
                *standoff_m = flight.standoff_m;
            }
            if let Some(d) = &f.manner.detail {
                *detail = d.value;
            }
            if f.quantities.every.is_some() {
                *capture_every_m = flight.capture_every_m;
            }
            // "..., no closer than 2.5 m": at least that far off.
            if let Some(min) = &f.quantities.no_closer
                && !set_standoff
            {
                *standoff_m = standoff_m.max(min.value.value);
            }
            if let Some(p) = &f.manner.pattern {
                step.trace("pattern", p.value.as_str(), q.words(p.span));
            }
            if set_standoff {
                step.trace(
                    "standoff_m",
                    trim(flight.standoff_m),
                    standoff_words.clone(),
                );
            }
            if let Some(d) = &f.manner.detail {
                step.trace("detail", d.value.as_str(), q.words(d.span));
            }
            if let Some(e) = &f.quantities.every {
                step.trace("capture_every_m", trim(e.value.value), q.words(e.span));
            }
        }
        Ok(())
    }

    /// "..., then do it again", "do it again at 1 m": the inspections of the clause before,
    /// each with the looking that followed it, flown once more with what this clause changes.
    pub(super) fn repeat_previous(&mut self, f: &Frame) -> Result<(), String> {
        let mut again = Vec::new();
        for &i in &self.prev_inspects {
            again.extend(self.steps.get(i).cloned());
            if let Some(next) = self.steps.get(i + 1)
                && matches!(next.action, Action::Detect { .. })
            {
                again.push(next.clone());
            }
        }
        // "Orbit the top band. Do that three times.": three in all, the first already said;
        // "then do it again" (or "twice") is once more.
        let repeats = match &f.discourse.passes {
            Some(p) => {
                self.q.words(p.span);
                if f.discourse.more {
                    p.value.max(1)
                } else {
                    p.value.saturating_sub(1).max(1)
                }
            }
            None => 1,
        };
        for _ in 0..repeats {
            for step in &again {
                self.push(Step {
                    repeat: true,
                    ..step.clone()
                });
            }
        }
        self.prev_inspects = self.frame_inspects.clone();
        if f.has_inspect_slots() {
            self.modify_previous(f)?;
        }
        // "first at 3 m, then at 1 m, both at high detail".
        self.settings_for_all(f)
    }

    pub(super) fn standoff_words(&self, f: &Frame) -> String {
        if let Some(s) = f.quantities.closest {
            return self.words(s);
        }
        if let Some(s) = &f.quantities.standoff {
            return self.words(s.span);
        }
        f.quantities
            .loose
            .iter()
            .find(|(_, after_to)| !after_to)
            .map(|(m, _)| self.words(m.span))
            .or(f.quantities.close.map(|s| self.words(s)))
            .unwrap_or_default()
    }

    /// Pattern, standoff, detail and capture interval of an inspection, checked against the
    /// site's limits.
    pub(super) fn flight(&mut self, f: &Frame) -> Result<Flight, String> {
        let detail = f.manner.detail.as_ref().map_or(Detail::Normal, |d| d.value);
        let standoff_m = if f.quantities.closest.is_some() {
            self.site.limits.min_standoff_m
        } else if let Some(s) = &f.quantities.standoff {
            if s.value.guessed {
                self.guesses.push(0.9);
            }
            s.value.value
        } else if let Some((m, _)) = f.quantities.loose.iter().find(|(_, after_to)| !after_to) {
            // "inspect at 3 m": the paper's commands give distances this way.
            self.guesses.push(if m.value.guessed { 0.85 } else { 0.97 });
            m.value.value
        } else if f.quantities.close.is_some() {
            self.config
                .close_standoff_m
                .max(self.site.limits.min_standoff_m)
        } else if detail == Detail::High
            && let Some(close) = self.config.high_detail_standoff_m
        {
            close
        } else {
            self.config.default_standoff_m
        };
        // "no closer than 2.5 m": at least that far off, whatever was chosen.
        let standoff_m = match &f.quantities.no_closer {
            Some(min) => {
                self.q.words(min.span);
                standoff_m.max(min.value.value)
            }
            None => standoff_m,
        };
        grounding::check_standoff(self.site, standoff_m)
            .map_err(|e| format!("I can't inspect there: {e}."))?;
        let capture_every_m = match &f.quantities.every {
            Some(e) => {
                grounding::check_interval(e.value.value)
                    .map_err(|e| format!("I can't take those pictures: {e}."))?;
                if e.value.guessed {
                    self.guesses.push(0.9);
                }
                Some(e.value.value)
            }
            None => None,
        };
        Ok(Flight {
            pattern: f.manner.pattern.as_ref().map_or(Pattern::Auto, |p| p.value),
            standoff_m,
            detail,
            capture_every_m,
        })
    }

    /// True when an earlier inspection already covers `region` (for an inspection only a
    /// detection implied); an explicit request is only dropped when it repeats, exactly, the
    /// step right before it ("inspect the east face, inspect it in a zigzag" said twice):
    /// asked for again later, after other work, it is flown again.
    pub(super) fn covered(&self, region: &Region, flight: &Flight, implied: bool) -> bool {
        let earlier = if implied {
            &self.steps[..]
        } else {
            &self.steps[self.steps.len().saturating_sub(1)..]
        };
        earlier.iter().any(|s| match &s.action {
            Action::Inspect {
                region: r,
                pattern,
                standoff_m,
                detail,
                capture_every_m,
            } => {
                let same = Flight {
                    pattern: *pattern,
                    standoff_m: *standoff_m,
                    detail: *detail,
                    capture_every_m: *capture_every_m,
                } == *flight;
                contains(r, region) && (implied || (same && r == region))
            }
            _ => false,
        })
    }

    pub(super) fn inspect(&mut self, f: &Frame, implied: bool) -> Result<(), String> {
        // "go to the south face, then run a lawnmower over the bottom band of it", "inspect
        // the south face top band. Now do the bottom band of that face".
        let on_that_face;
        let f = match (self.last_face(), f.discourse.of_it) {
            (Some(face), Some(span)) if face != Face::All && f.regions.faces.is_empty() => {
                let mut g = f.clone();
                // "that whole face": the whole of that one.
                g.regions.all_faces = None;
                g.regions.faces.push(Slot { value: face, span });
                on_that_face = g;
                &on_that_face
            }
            _ => f,
        };
        // "inspect the north face, then the rest": the faces not inspected yet.
        let the_rest;
        let f = match f.regions.rest {
            Some(span) => {
                let mut g = f.clone();
                for face in self.inspected_faces() {
                    if !g.regions.except_faces.iter().any(|s| s.value == face) {
                        g.regions.except_faces.push(Slot { value: face, span });
                    }
                }
                the_rest = g;
                &the_rest
            }
            None => f,
        };
        let flight = self.flight(f)?;
        let mut picks = self.picks(f, false)?;
        // "Then repeat the check at high detail": the looking that followed it, again.
        let looked = self
            .steps
            .iter()
            .rposition(|s| matches!(s.action, Action::Inspect { .. }))
            .and_then(|i| self.steps.get(i + 1))
            .filter(|s| matches!(s.action, Action::Detect { .. }))
            .cloned();
        let repeat_looking = f.discourse.again && picks.is_empty() && f.manner.defects.is_empty();
        if picks.is_empty() {
            // "... and check it again": the region inspected last.
            let last = f.discourse.again.then(|| {
                self.steps.iter().rev().find_map(|s| match &s.action {
                    Action::Inspect { region, .. } => Some(region.clone()),
                    _ => None,
                })
            });
            let last = last.flatten();
            picks.push(match last {
                Some(region) => Pick {
                    region,
                    words: std::array::from_fn(|_| "(as before)".to_string()),
                    note: None,
                },
                None => {
                    // "inspect the east face ..., looking for kelp": a second inspection that
                    // no word placed, beside one the operator placed, is more likely a
                    // misreading of the first than work of its own: not sure enough to fly.
                    if self.has_inspection() && self.last_place().is_none() {
                        self.guesses.push(super::UNPLACED_INSPECTION);
                    }
                    // "circle the pen": the whole net, named.
                    let mut pick = self.context_pick();
                    let named = f.scope.net.or(f.scope.cage.as_ref().map(|c| c.span));
                    if let (Some(span), true) = (named, pick.words[0].is_empty()) {
                        pick.words[0] = self.q.words(span);
                    }
                    pick
                }
            });
        }
        // "top first", "north first": that region's inspection leads; the rest keep their order.
        if let Some(first) = &f.regions.first {
            let leads = |p: &Pick| match first.value {
                First::Face(face) => p.region.face == face,
                First::Band(band) => p.region.band == band,
            };
            if picks.iter().any(leads) {
                self.q.words(first.span);
                picks.sort_by_key(|p| !leads(p));
            }
        }
        let passes = f.discourse.passes();
        if let Some(p) = f.discourse.passes.as_ref().filter(|p| p.value > 1) {
            self.q.words(p.span);
        }
        for pick in picks {
            if !f.discourse.again && self.covered(&pick.region, &flight, implied) {
                continue;
            }
            for _ in 0..passes {
                let mut step = Step::new(Action::Inspect {
                    region: pick.region.clone(),
                    pattern: flight.pattern,
                    standoff_m: flight.standoff_m,
                    detail: flight.detail,
                    capture_every_m: flight.capture_every_m,
                });
                if implied {
                    step.trace("action", "added: defect detection needs imagery", "");
                }
                Self::trace_region(&mut step, "region.", &pick);
                self.trace_flight(&mut step, f, &flight);
                step.passes = passes;
                self.push(step);
                if let (true, Some(detect)) = (repeat_looking, &looked) {
                    self.push(detect.clone());
                }
            }
        }
        Ok(())
    }

    pub(super) fn trace_flight(&self, step: &mut Step, f: &Frame, flight: &Flight) {
        let w = |s: Option<(usize, usize)>| s.map(|s| self.words(s)).unwrap_or_default();
        step.trace(
            "pattern",
            flight.pattern.as_str(),
            w(f.manner.pattern.as_ref().map(|p| p.span)),
        );
        step.trace(
            "standoff_m",
            trim(flight.standoff_m),
            self.standoff_words(f),
        );
        step.trace(
            "detail",
            flight.detail.as_str(),
            w(f.manner.detail.as_ref().map(|d| d.span)),
        );
        let every = flight.capture_every_m.map_or("null".to_string(), trim);
        step.trace(
            "capture_every_m",
            every,
            w(f.quantities.every.as_ref().map(|e| e.span)),
        );
    }

    pub(super) fn defect_kinds(&self, f: &Frame) -> (Vec<DefectKind>, String) {
        let spans: Vec<_> = f.manner.defects.iter().map(|d| d.span).collect();
        let mut kinds: Vec<DefectKind> = f.manner.defects.iter().map(|d| d.value).collect();
        if kinds.contains(&DefectKind::Any) && f.manner.except_defects.is_empty() {
            kinds = vec![DefectKind::Any];
        }
        if !f.manner.except_defects.is_empty() {
            let base = if kinds.is_empty() || kinds.contains(&DefectKind::Any) {
                vec![
                    DefectKind::Hole,
                    DefectKind::Biofouling,
                    DefectKind::Vegetation,
                ]
            } else {
                kinds
            };
            kinds = base
                .into_iter()
                .filter(|k| !f.manner.except_defects.iter().any(|e| e.value == *k))
                .collect();
        }
        if kinds.is_empty() {
            kinds.push(DefectKind::Any);
        }
        (kinds, self.q.words_of(&spans))
    }

    pub(super) fn detect(&mut self, f: &Frame, inspected_here: bool) -> Result<(), String> {
        // "look for tears ... and if you see one, photograph it": the looking is planned.
        let already = self
            .steps
            .iter()
            .any(|s| matches!(s.action, Action::Detect { .. }));
        if already && f.manner.defects.is_empty() && !inspected_here && !f.has_region() {
            return Ok(());
        }
        if !inspected_here && (f.has_region() || !self.imagery) {
            if !self.imagery && !f.has_region() {
                self.guesses.push(0.95);
            }
            self.inspect(f, true)?;
        }
        let (kinds, words) = self.defect_kinds(f);
        if let Some(Step {
            action: Action::Detect { defects },
            traces,
            ..
        }) = self.steps.last_mut()
        {
            for k in kinds {
                if !defects.contains(&k) {
                    defects.push(k);
                }
            }
            if defects.contains(&DefectKind::Any) {
                *defects = vec![DefectKind::Any];
            }
            let value = defects
                .iter()
                .map(|d| d.as_str())
                .collect::<Vec<_>>()
                .join(", ");
            if let Some(t) = traces.iter_mut().find(|t| t.0 == "defects") {
                t.1 = value;
                if !words.is_empty() {
                    t.2 = format!("{} + {words}", t.2);
                }
            }
            self.detect_after_each();
            return Ok(());
        }
        let mut step = Step::new(Action::Detect {
            defects: kinds.clone(),
        });
        let value = kinds
            .iter()
            .map(|d| d.as_str())
            .collect::<Vec<_>>()
            .join(", ");
        step.trace("defects", value, words);
        self.push(step);
        self.detect_after_each();
        Ok(())
    }

    /// "..., all at 1.5 m", "both at high detail": the settings of every inspection so far.
    pub(super) fn settings_for_all(&mut self, f: &Frame) -> Result<(), String> {
        let Some(at) = f.discourse.to_all.filter(|_| f.has_inspect_slots()) else {
            return Ok(());
        };
        // "then at 1 m, both at high detail": only what follows "both" is for both.
        let mut g = f.clone();
        let (m, q) = (&mut g.manner, &mut g.quantities);
        m.pattern = m.pattern.take().filter(|s| s.span.0 >= at);
        m.detail = m.detail.take().filter(|s| s.span.0 >= at);
        q.standoff = q.standoff.take().filter(|s| s.span.0 >= at);
        q.every = q.every.take().filter(|s| s.span.0 >= at);
        q.closest = q.closest.filter(|s| s.0 >= at);
        q.close = q.close.filter(|s| s.0 >= at);
        q.loose.retain(|(s, _)| s.span.0 >= at);
        let f = &g;
        if !f.has_inspect_slots() {
            return Ok(());
        }
        let all = self
            .steps
            .iter()
            .enumerate()
            .filter(|(_, s)| matches!(s.action, Action::Inspect { .. }))
            .map(|(i, _)| i)
            .collect();
        let just = std::mem::replace(&mut self.prev_inspects, all);
        self.modify_previous(f)?;
        self.prev_inspects = just;
        Ok(())
    }

    /// "..., all in the bottom band": the band of the run of inspections of one face just
    /// planned that named none (nothing when there is no run of two or more).
    pub(super) fn band_for_all(&mut self, band: Band, span: (usize, usize)) {
        let face = self.steps.iter().rev().find_map(|s| match &s.action {
            Action::Inspect { region, .. } => Some(region.face),
            _ => None,
        });
        let Some(face) = face else {
            return;
        };
        let run: Vec<usize> = self
            .steps
            .iter()
            .enumerate()
            .rev()
            .filter(|(_, s)| !matches!(s.action, Action::Detect { .. }))
            .take_while(|(_, s)| {
                matches!(&s.action, Action::Inspect { region, .. }
                    if region.face == face && (region.band == Band::All || region.band == band))
            })
            .map(|(i, _)| i)
            .collect();
        if run.len() < 2 {
            return;
        }
        let words = self.q.words(span);
        for i in run {
            if let Some(step) = self.steps.get_mut(i)
                && let Action::Inspect { region, .. } = &mut step.action
            {
                region.band = band;
                step.trace("region.band", band.as_str(), words.clone());
            }
        }
    }

    /// "Item 7: inspect west face, same parameters": the inspections just planned fly as the
    /// one before them did, where their own words set nothing.
    pub(super) fn same_settings(&mut self, said: Option<(usize, usize)>) {
        let targets = if self.frame_inspects.is_empty() {
            self.prev_inspects.clone()
        } else {
            self.frame_inspects.clone()
        };
        let Some(&first) = targets.iter().min() else {
            return;
        };
        let Some(source) = self.steps[..first]
            .iter()
            .rev()
            .find(|s| matches!(s.action, Action::Inspect { .. }))
            .cloned()
        else {
            return;
        };
        let Action::Inspect {
            pattern,
            standoff_m,
            detail,
            capture_every_m,
            ..
        } = source.action
        else {
            return;
        };
        let words = said.map(|span| self.q.words(span)).unwrap_or_default();
        for i in targets {
            let Some(step) = self.steps.get_mut(i) else {
                continue;
            };
            let said = |slot: &str| step.traces.iter().any(|t| t.0 == slot && !t.2.is_empty());
            let (p, s, d, c) = (
                said("pattern"),
                said("standoff_m"),
                said("detail"),
                said("capture_every_m"),
            );
            if let Action::Inspect {
                pattern: tp,
                standoff_m: ts,
                detail: td,
                capture_every_m: tc,
                ..
            } = &mut step.action
            {
                if !p {
                    *tp = pattern;
                }
                if !s {
                    *ts = standoff_m;
                }
                if !d {
                    *td = detail;
                }
                if !c {
                    *tc = capture_every_m;
                }
            }
            step.trace("settings", "as the inspection before", words.clone());
        }
    }

    /// "Check the whole net except the top band for tears", "check the west face bottom band
    /// and then the middle band for holes": several inspections since the last looking, then
    /// what to look for; each is followed by the looking, so that every pass is judged on its
    /// own imagery.
    fn detect_after_each(&mut self) {
        let Some(last) = self.steps.last().cloned() else {
            return;
        };
        if !matches!(last.action, Action::Detect { .. }) {
            return;
        }
        let end = self.steps.len() - 1;
        let since = self.steps[..end]
            .iter()
            .rposition(|s| matches!(s.action, Action::Detect { .. }))
            .map_or(0, |k| k + 1);
        let inspections: Vec<usize> = (since..end)
            .filter(|&k| matches!(self.steps[k].action, Action::Inspect { .. }))
            .collect();
        for &k in inspections.iter().rev().skip(1) {
            self.steps.insert(k + 1, last.clone());
            for i in self
                .frame_inspects
                .iter_mut()
                .chain(self.prev_inspects.iter_mut())
            {
                if *i > k {
                    *i += 1;
                }
            }
        }
    }

    pub(super) fn report(&mut self, f: &Frame) -> Result<(), String> {
        let detected = self
            .steps
            .iter()
            .any(|s| matches!(s.action, Action::Detect { .. }));
        if !f.manner.defects.is_empty() && !detected {
            self.detect(f, false)?;
        }
        // "Send me a report on the east face; inspect it first", "Report on the whole pen:
        // inspect for any defects ...": the report is asked for before the work it reports;
        // it comes after that work.
        if !self.imagery && self.remaining > 0 {
            self.report_after = true;
            return Ok(());
        }
        if !self.imagery {
            return Err(
                "There is nothing to report yet: ask me to inspect the net or take a \
                        picture first."
                    .into(),
            );
        }
        if !matches!(self.steps.last().map(|s| &s.action), Some(Action::Report)) {
            self.push(Step::new(Action::Report));
        }
        Ok(())
    }
}
