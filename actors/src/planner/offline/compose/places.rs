//! Where the vehicle goes: regions named by a clause, moves to them (or to a cage, the base,
//! a point, a depth), and the steps that need a place: pictures and holds.

use aquachat_runtime::plan::{Action, Band, Face, Part, Region, Target};
use aquachat_runtime::site::Pen;

use super::super::explain::Step;
use super::super::frame::{CageRef, Frame, Slot, Span};
use super::super::grounding::{self, trim};
use super::super::lexicon::Act;
use super::super::regions;
use super::Composer;

/// A region to work on and the words behind each of its keys.
pub(super) struct Pick {
    pub region: Region,
    pub words: [String; 4],
    /// How a depth became a band, when it did.
    pub note: Option<String>,
}

impl<'a> Composer<'a> {
    /// The pens a frame's regions belong to: all of them ("all cages"), the one in context, or
    /// none (the runtime picks the nearest).
    pub(super) fn region_cages(&self, f: &Frame) -> Vec<(Option<String>, String)> {
        if let Some(Slot {
            value: CageRef::All,
            span,
        }) = &f.scope.cage
        {
            let w = self.words(*span);
            return self
                .site
                .pen_ids()
                .into_iter()
                .map(|id| (Some(id.to_string()), w.clone()))
                .collect();
        }
        match &self.cage {
            Some((id, w)) => vec![(Some(id.clone()), w.clone())],
            None => vec![(None, String::new())],
        }
    }

    /// The regions a frame names; empty when it names none. `single` keeps one region for a
    /// compass corner (a place to go) instead of both faces that meet there.
    pub(super) fn picks(&mut self, f: &Frame, single: bool) -> Result<Vec<Pick>, String> {
        let cages = self.region_cages(f);
        let all_pens = matches!(
            f.scope.cage,
            Some(Slot {
                value: CageRef::All,
                ..
            })
        );
        if !f.has_region()
            && !all_pens
            && f.quantities.depth.is_none()
            && f.quantities.depth_range.is_none()
        {
            return Ok(Vec::new());
        }
        if cages.iter().all(|c| c.0.is_none()) && self.site.world.pens.len() > 1 {
            // Which pen is left to the runtime (the nearest): a guess worth flagging.
            self.guesses.push(0.9);
        }
        let (depth_bands, note) = match (
            &f.quantities.depth,
            &f.quantities.depth_range,
            f.regions.bands.is_empty(),
        ) {
            (Some(d), _, true) => {
                let (band, words, note) = self.depth_band(d.value.value, self.words(d.span))?;
                (vec![(band, words)], Some(note))
            }
            (None, Some(r), true) => {
                let (lo, hi) = r.value;
                let (bands, note) = self.range_bands(lo, hi)?;
                let words = self.words(r.span);
                (
                    bands.into_iter().map(|b| (b, words.clone())).collect(),
                    Some(note),
                )
            }
            _ => (Vec::new(), None),
        };
        // "the bottom band of the west face at 4.5 m depth": a depth that agrees with the
        // band named says the same (one that does not is left over: unsure).
        if let (Some(d), [band]) = (&f.quantities.depth, f.regions.bands.as_slice())
            && let Ok(pen) = self.pen_at_depth(d.value.value)
            && grounding::band_for_depth(self.site, pen, d.value.value)
                .is_ok_and(|(b, _)| b == band.value)
        {
            self.words(d.span);
        }
        let choices = regions::choices(f, &self.q, single, &depth_bands, 24);
        let mut out: Vec<Pick> = Vec::new();
        for (cage, cage_words) in &cages {
            for c in &choices {
                let region = Region {
                    cage: cage.clone(),
                    face: c.face,
                    band: c.band,
                    part: c.part,
                };
                let [face, band, part] = c.words.clone();
                out.push(Pick {
                    region,
                    words: [face, band, part, cage_words.clone()],
                    note: note.clone(),
                });
            }
        }
        Ok(out)
    }

    /// The pen in context, once `depth` is known to be within the site's limits.
    fn pen_at_depth(&mut self, depth: f64) -> Result<&'a Pen, String> {
        grounding::check_depth(self.site, depth).map_err(|e| format!("I can't go there: {e}."))?;
        let id = self
            .cage_id()
            .ok_or("I can't work at a depth: this site has no net pen")?;
        let site = self.site;
        site.pen(&id)
            .ok_or_else(|| "the pen in context is not in this world".to_string())
    }

    /// The band of the pen in context that holds `depth`: band, words, note.
    pub(super) fn depth_band(
        &mut self,
        depth: f64,
        words: String,
    ) -> Result<(Band, String, String), String> {
        let pen = self.pen_at_depth(depth)?;
        let (band, note) = grounding::band_for_depth(self.site, pen, depth)
            .map_err(|e| format!("I can't go there: {e}."))?;
        self.guesses.push(0.95);
        Ok((band, words, note))
    }

    /// The bands of the pen in context that a depth range ("between 2 and 4 m") covers.
    fn range_bands(&mut self, lo: f64, hi: f64) -> Result<(Vec<Band>, String), String> {
        let pen = self.pen_at_depth(lo.max(hi))?;
        grounding::bands_for_range(pen, lo, hi).map_err(|e| format!("I can't go there: {e}."))
    }

    /// Where work without a named region happens: the region just moved to, else the whole
    /// net of the pen in context.
    /// "move to the east face, hold 10 s, then inspect it": the region the vehicle went to
    /// last, while nothing since has moved it.
    pub(super) fn last_place(&self) -> Option<&Region> {
        self.steps
            .iter()
            .rev()
            .find(|s| {
                !matches!(
                    s.action,
                    Action::Hold { .. } | Action::Capture | Action::Detect { .. }
                )
            })
            .and_then(|s| match &s.action {
                Action::MoveTo {
                    target: Target::Region { region },
                } => Some(region),
                _ => None,
            })
    }

    /// The face of the last region the plan moved to or inspected ("that face", "of it").
    pub(super) fn last_face(&self) -> Option<Face> {
        self.last_region().map(|r| r.face)
    }

    /// The last region the plan moved to or inspected.
    fn last_region(&self) -> Option<&Region> {
        self.steps.iter().rev().find_map(|s| match &s.action {
            Action::MoveTo {
                target: Target::Region { region },
            }
            | Action::Inspect { region, .. } => Some(region),
            _ => None,
        })
    }

    /// "the face opposite it", "the band below it": the frame with the face or band that lies
    /// so from the last region moved to or inspected; `None` when it names no relation, or
    /// none can be found (then the words stay unused, and the planner unsure).
    pub(super) fn relate(&self, f: &Frame) -> Option<Frame> {
        use super::super::lexicon::Rel;
        let rel = f.regions.relation.clone()?;
        let last = self.last_region()?.clone();
        let mut g = f.clone();
        g.regions.relation = None;
        let span = rel.span;
        match rel.value {
            Rel::Opposite => {
                let face = match last.face {
                    Face::North => Face::South,
                    Face::South => Face::North,
                    Face::East => Face::West,
                    Face::West => Face::East,
                    Face::All => return None,
                };
                if !g.regions.faces.is_empty() {
                    return None;
                }
                g.regions.faces.push(Slot { value: face, span });
                keep_from_last(&mut g.regions.bands, last.band, Band::All, span);
            }
            Rel::Above | Rel::Below => {
                let band = match (rel.value, last.band) {
                    (Rel::Above, Band::Middle) => Band::Top,
                    (Rel::Above, Band::Bottom) => Band::Middle,
                    (Rel::Below, Band::Top) => Band::Middle,
                    (Rel::Below, Band::Middle) => Band::Bottom,
                    _ => return None,
                };
                if !g.regions.bands.is_empty() {
                    return None;
                }
                g.regions.bands.push(Slot { value: band, span });
                keep_from_last(&mut g.regions.faces, last.face, Face::All, span);
                keep_from_last(&mut g.regions.parts, last.part, Part::All, span);
            }
        }
        self.q.words(span);
        Some(g)
    }

    /// True when the plan inspects something and no inspection covers a face, band or part
    /// that `f` excludes.
    pub(super) fn left_out_already(&self, f: &Frame) -> bool {
        let regions: Vec<&Region> = self
            .steps
            .iter()
            .filter_map(|s| match &s.action {
                Action::Inspect { region, .. } => Some(region),
                _ => None,
            })
            .collect();
        let r = &f.regions;
        !regions.is_empty()
            && regions.iter().all(|g| {
                r.except_faces
                    .iter()
                    .all(|x| g.face != x.value && g.face != Face::All)
                    && r.except_bands
                        .iter()
                        .all(|x| g.band != x.value && g.band != Band::All)
                    && r.except_parts
                        .iter()
                        .all(|x| g.part != x.value && g.part != Part::All)
            })
    }

    /// The faces the plan inspects one by one so far.
    pub(super) fn inspected_faces(&self) -> Vec<Face> {
        let mut faces = Vec::new();
        for s in &self.steps {
            if let Action::Inspect { region, .. } = &s.action
                && region.face != Face::All
                && !faces.contains(&region.face)
            {
                faces.push(region.face);
            }
        }
        faces
    }

    pub(super) fn context_pick(&self) -> Pick {
        if let Some(region) = self.last_place() {
            return Pick {
                region: region.clone(),
                words: [
                    "(where it went)".into(),
                    "(where it went)".into(),
                    "(where it went)".into(),
                    String::new(),
                ],
                note: None,
            };
        }
        let (cage, words) = match &self.cage {
            Some((id, w)) => (Some(id.clone()), w.clone()),
            None => (None, String::new()),
        };
        Pick {
            region: Region {
                cage,
                ..Region::all()
            },
            words: [String::new(), String::new(), String::new(), words],
            note: None,
        }
    }

    pub(super) fn trace_region(step: &mut Step, prefix: &str, pick: &Pick) {
        let r = &pick.region;
        step.trace(
            &format!("{prefix}face"),
            r.face.as_str(),
            pick.words[0].clone(),
        );
        step.trace(
            &format!("{prefix}band"),
            r.band.as_str(),
            pick.words[1].clone(),
        );
        step.trace(
            &format!("{prefix}part"),
            r.part.as_str(),
            pick.words[2].clone(),
        );
        if let Some(c) = &r.cage {
            step.trace(&format!("{prefix}cage"), c.clone(), pick.words[3].clone());
        }
        if let Some(note) = &pick.note {
            step.trace("note", note.clone(), "");
        }
    }

    /// "go to x=-5, y=8, z=12, then to x=5, y=8, z=12, snap a photo at each": a picture
    /// after each move of the run of moves (and pictures) the plan ends with, once the
    /// frame that said it is planned (its own move may be the run's last).
    pub(super) fn pictures_at_each_move(&mut self, span: (usize, usize)) {
        let run_start = self
            .steps
            .iter()
            .rposition(|s| !matches!(s.action, Action::MoveTo { .. } | Action::Capture))
            .map_or(0, |i| i + 1);
        let moves = self.steps[run_start..]
            .iter()
            .filter(|s| matches!(s.action, Action::MoveTo { .. }))
            .count();
        if moves < 2 {
            return;
        }
        self.q.words(span);
        let mut i = run_start;
        while i < self.steps.len() {
            let pictured = matches!(
                self.steps.get(i + 1).map(|s| &s.action),
                Some(Action::Capture)
            );
            if matches!(self.steps[i].action, Action::MoveTo { .. }) && !pictured {
                self.steps.insert(i + 1, Step::new(Action::Capture));
            }
            i += 1;
        }
    }

    pub(super) fn capture(&mut self, f: &Frame) -> Result<(), String> {
        if let Some(every) = &f.quantities.every {
            // "helical, standoff 2.5 m, stills every metre": all of it shapes the inspection
            // just planned.
            if !f.has_region() && !self.prev_inspects.is_empty() {
                return self.modify_previous(f);
            }
            let last = self
                .steps
                .iter()
                .rposition(|s| matches!(s.action, Action::Inspect { .. }));
            let Some(i) = last.filter(|_| !f.has_region()) else {
                return self.inspect(f, false);
            };
            let flight = self.flight(f)?;
            let words = self.words(every.span);
            if let Some(step) = self.steps.get_mut(i)
                && let Action::Inspect {
                    capture_every_m, ..
                } = &mut step.action
            {
                *capture_every_m = flight.capture_every_m;
                step.trace("capture_every_m", trim(every.value.value), words);
            }
            return Ok(());
        }
        let picks = self.picks(f, true)?;
        let only_all = picks.len() == 1
            && picks[0].region
                == Region {
                    cage: picks[0].region.cage.clone(),
                    ..Region::all()
                };
        if only_all && f.regions.all_faces.is_some() {
            // Pictures of the whole net: an inspection images all of it.
            return self.inspect(f, false);
        }
        // "three pictures", or "photograph it three times".
        let count = match (&f.verbs.count, &f.discourse.passes) {
            (Some(c), _) => {
                self.q.words(c.span);
                c.value.clamp(1, 20)
            }
            (None, Some(p)) => {
                self.q.words(p.span);
                p.value.clamp(1, 20)
            }
            (None, None) => 1,
        };
        // "capture a still at a position 6 m north and 0 m east of the pen centre".
        if f.quantities.names_point() && picks.iter().all(|p| p.region == Region::all()) {
            let step = self.point_step(f)?;
            self.push(step);
            for _ in 0..count {
                self.push(Step::new(Action::Capture));
            }
            return Ok(());
        }
        if !picks.is_empty() || f.quantities.depth.is_some() {
            let targets = self.targets(f, &picks)?;
            for step in targets {
                self.push(step);
                for _ in 0..count {
                    self.push(Step::new(Action::Capture));
                }
            }
            return Ok(());
        }
        // "get a pic at base before you go down".
        if let Some(span) = f.scope.base {
            let mut step = Step::new(Action::MoveTo {
                target: Target::Base,
            });
            step.trace("target", "base", self.words(span));
            self.push(step);
            for _ in 0..count {
                self.push(Step::new(Action::Capture));
            }
            return Ok(());
        }
        // "Take a picture at the base, then do it again at the pen": the pen named after the
        // base is somewhere to go.
        let at_base = self
            .steps
            .iter()
            .rev()
            .find_map(|s| match &s.action {
                Action::MoveTo { target } => Some(matches!(target, Target::Base)),
                _ => None,
            })
            .unwrap_or(false);
        let pen_again = f.scope.net.filter(|_| at_base);
        let named_here = f.scope.cage.is_some() || pen_again.is_some();
        if self.stay_put && !named_here && !self.navigated {
            return Err(
                "I can't take a picture without moving: a plan starts away from the \
                        net, and a picture needs the vehicle at one; say where, e.g. 'take a \
                        picture of the north side'."
                    .into(),
            );
        }
        if named_here || !self.navigated {
            let Some(id) = self.cage_id() else {
                return Err("I can't take a picture: this site has no net pen to go to.".into());
            };
            let mut step = Step::new(Action::MoveTo {
                target: Target::Cage { id: id.clone() },
            });
            if let Some(span) = pen_again.filter(|_| f.scope.cage.is_none()) {
                step.trace("target", format!("cage {id}"), self.words(span));
            } else if named_here {
                let w = self.cage.as_ref().map(|c| c.1.clone()).unwrap_or_default();
                step.trace("target", format!("cage {id}"), w);
            } else {
                self.guesses.push(0.95);
                step.trace(
                    "action",
                    "added: a picture needs the vehicle at a net first",
                    "",
                );
                step.trace("target", format!("cage {id}"), "");
            }
            self.push(step);
        }
        for _ in 0..count {
            self.push(Step::new(Action::Capture));
        }
        Ok(())
    }

    /// The pen in context, else the nearest to the base.
    pub(super) fn cage_id(&mut self) -> Option<String> {
        if self.cage.is_none() && self.site.world.pens.len() > 1 {
            self.guesses.push(0.9);
        }
        grounding::default_pen(self.site, self.cage.as_ref().map(|c| c.0.as_str()))
    }

    /// Move steps to the regions picked, or to the band holding the frame's depth.
    pub(super) fn targets(&mut self, f: &Frame, picks: &[Pick]) -> Result<Vec<Step>, String> {
        // A vehicle that cannot go to a place goes to a depth only: a band that came from a
        // depth alone ("go down to 3 m") is that depth.
        let depth_only = self.site.vehicle.no_position().is_some()
            && f.quantities.depth.is_some()
            && !picks.is_empty()
            && picks
                .iter()
                .all(|p| p.region.face == Face::All && p.region.part == Part::All);
        if depth_only {
            return self.targets(f, &[]);
        }
        let mut out = Vec::new();
        for pick in picks {
            let mut step = Step::new(Action::MoveTo {
                target: Target::Region {
                    region: pick.region.clone(),
                },
            });
            step.trace("target", "region", "");
            Self::trace_region(&mut step, "target.region.", pick);
            out.push(step);
        }
        if out.is_empty() {
            let (depth, words, guessed) =
                match (&f.quantities.depth, f.quantities.loose.iter().find(|l| l.1)) {
                    (Some(d), _) => (d.value, self.words(d.span), d.value.guessed),
                    (None, Some((m, _))) => (m.value, self.words(m.span), true),
                    (None, None) => return Ok(out),
                };
            grounding::check_depth(self.site, depth.value)
                .map_err(|e| format!("I can't go there: {e}."))?;
            if self.site.vehicle.no_position().is_some() {
                // It cannot go beside a net: straight down or up, where it is.
                self.guesses.push(if guessed { 0.8 } else { 0.9 });
                let mut step = Step::new(Action::MoveTo {
                    target: Target::Depth { z: depth.value },
                });
                step.trace("target", "depth", "");
                step.trace("target.z", format!("{}", depth.value), words);
                out.push(step);
                return Ok(out);
            }
            let id = self
                .cage_id()
                .ok_or("I can't go to a depth: this site has no net pen to go beside")?;
            let pen = self
                .site
                .pen(&id)
                .ok_or("the pen in context is not in this world")?;
            let (band, note) = grounding::band_for_depth(self.site, pen, depth.value)
                .map_err(|e| format!("I can't go there: {e}."))?;
            self.guesses.push(if guessed { 0.8 } else { 0.9 });
            let region = Region {
                cage: self.cage.as_ref().map(|c| c.0.clone()),
                band,
                ..Region::all()
            };
            let mut step = Step::new(Action::MoveTo {
                target: Target::Region { region },
            });
            step.trace("target", "region", "");
            step.trace("target.region.band", band.as_str(), words);
            step.trace("note", note, "");
            out.push(step);
        }
        Ok(out)
    }

    /// Adds the move a frame asks for; false when it names no destination.
    pub(super) fn move_to(&mut self, f: &Frame, act: Act, alone: bool) -> Result<bool, String> {
        if f.quantities.names_point() {
            let step = self.point_step(f)?;
            self.push(step);
            return Ok(true);
        }
        if let Some(span) = f.scope.base {
            let mut step = Step::new(Action::MoveTo {
                target: Target::Base,
            });
            step.trace("target", "base", self.words(span));
            self.push(step);
            return Ok(true);
        }
        let picks = self.picks(f, true)?;
        let all_only = picks.len() == 1
            && picks[0].region.face == Face::All
            && picks[0].region.band == Band::All
            && picks[0].region.part == Part::All;
        if !(picks.is_empty() || (all_only && f.scope.cage.is_some())) {
            for step in self.targets(f, &picks)? {
                self.push(step);
            }
            return Ok(true);
        }
        if f.quantities.depth.is_some() || f.quantities.loose.iter().any(|l| l.1) {
            for step in self.targets(f, &[])? {
                self.push(step);
            }
            return Ok(true);
        }
        if f.scope.cage.is_some() || f.scope.net.is_some() || (all_only && f.scope.cage.is_some()) {
            let id = self.cage_id().ok_or("this site has no net pen to go to")?;
            let mut step = Step::new(Action::MoveTo {
                target: Target::Cage { id: id.clone() },
            });
            let words = match &f.scope.cage {
                Some(c) => self.words(c.span),
                None => f.scope.net.map(|s| self.words(s)).unwrap_or_default(),
            };
            step.trace("target", format!("cage {id}"), words);
            self.push(step);
            return Ok(true);
        }
        if let Some(span) = f.regions.relative.filter(|_| alone) {
            return Err(format!(
                "I can't plan relative moves like \"{}\": name a place instead (a cage, a side \
                 or part of the net, the base, or a point x, y, depth).",
                self.words(span)
            ));
        }
        if act == Act::Return {
            let mut step = Step::new(Action::MoveTo {
                target: Target::Base,
            });
            let w = f
                .verbs
                .acts
                .iter()
                .find(|a| a.value == Act::Return)
                .map(|a| self.words(a.span));
            step.trace("target", "base", w.unwrap_or_default());
            self.push(step);
            return Ok(true);
        }
        Ok(false)
    }

    pub(super) fn point_step(&mut self, f: &Frame) -> Result<Step, String> {
        let [x, y, z] = &f.quantities.point;
        let centre = f.quantities.from_pen_centre.and_then(|span| {
            let pen = self
                .cage
                .as_ref()
                .and_then(|(id, _)| self.site.pen(id))
                .or_else(|| self.site.world.pens.first())?;
            Some((pen.center(), span))
        });
        let base = &self.site.world.base;
        let centre = centre.or_else(|| {
            f.quantities.from_base.map(|span| {
                (
                    aquachat_runtime::site::Point2 {
                        x: base.x,
                        y: base.y,
                    },
                    span,
                )
            })
        });
        let from_centre = |axis: &Option<Slot<f64>>, offset: f64, span: (usize, usize)| {
            Some(match axis {
                Some(s) => Slot {
                    value: s.value + offset,
                    span: (s.span.0.min(span.0), s.span.1.max(span.1)),
                },
                None => Slot {
                    value: offset,
                    span,
                },
            })
        };
        let (x, y) = match centre {
            Some((c, span)) => (from_centre(x, c.x, span), from_centre(y, c.y, span)),
            None => (x.clone(), y.clone()),
        };
        let z = z.clone().or_else(|| {
            f.quantities.depth.as_ref().map(|d| Slot {
                value: d.value.value,
                span: d.span,
            })
        });
        // "then 0 north 6 east, same depth".
        let z = z.or_else(|| {
            let span = f.quantities.same_depth?;
            self.steps.iter().rev().find_map(|s| match s.action {
                Action::MoveTo {
                    target: Target::Point { z, .. },
                } => Some(Slot { value: z, span }),
                _ => None,
            })
        });
        let (Some(x), Some(y), Some(z)) = (x, y, z) else {
            return Err(
                "I need a full point to go to: give x, y and depth, e.g. 'go to x 10 y 0 \
                        depth 2'."
                    .into(),
            );
        };
        grounding::check_depth(self.site, z.value)
            .map_err(|e| format!("I can't go there: {e}."))?;
        let mut step = Step::new(Action::MoveTo {
            target: Target::Point {
                x: x.value,
                y: y.value,
                z: z.value,
            },
        });
        step.trace("target", "point", "");
        step.trace("target.x", trim(x.value), self.words(x.span));
        step.trace("target.y", trim(y.value), self.words(y.span));
        step.trace("target.z", trim(z.value), self.words(z.span));
        Ok(step)
    }

    pub(super) fn hold(&mut self, f: &Frame, acts: &[Act]) -> Result<(), String> {
        let moves_here = acts
            .iter()
            .any(|a| matches!(a, Act::Move | Act::Return | Act::Surface));
        // "hover at the pen": there first, unless the vehicle is at a net already.
        let at_pen = (f.scope.cage.is_some() || f.scope.net.is_some()) && !self.navigated;
        // "hold for two minutes at the base", "park at the dock and wait".
        let place = f.has_region()
            || f.scope.base.is_some()
            || f.quantities.depth.is_some()
            || f.quantities.names_point()
            || at_pen;
        if place && !moves_here {
            self.move_to(f, Act::Move, false)?;
        }
        let (seconds, words) = match (
            &f.quantities.duration,
            f.quantities.loose.iter().find(|l| l.0.value.guessed),
        ) {
            (Some(d), _) => (d.value.value, self.words(d.span)),
            (None, Some((m, _))) => {
                // "wait 30": seconds is the only sensible unit for a pause.
                self.guesses.push(0.9);
                (m.value.value, self.words(m.span))
            }
            (None, None) => (self.config.default_hold_s, String::new()),
        };
        grounding::check_hold(self.site, seconds)
            .map_err(|e| format!("I can't hold like that: {e}."))?;
        let mut step = Step::new(Action::Hold {
            duration_s: seconds,
        });
        step.trace("duration_s", trim(seconds), words);
        // "take two pictures, and hold for 20 seconds between them": the pause goes between
        // the pictures just planned.
        let between = self
            .q
            .text(f.span)
            .to_lowercase()
            .split(|c: char| !c.is_alphanumeric())
            .any(|w| w == "between");
        let pictures = self
            .steps
            .iter()
            .rev()
            .take_while(|s| matches!(s.action, Action::Capture))
            .count();
        if between && pictures >= 2 {
            let first = self.steps.len() - pictures;
            for k in (1..pictures).rev() {
                self.steps.insert(first + k, step.clone());
            }
            return Ok(());
        }
        self.push(step);
        Ok(())
    }
}

/// "the band below it": the last region's face (or part) stays, unless the frame names its
/// own or the last one was all of them.
fn keep_from_last<T: Copy + PartialEq>(slots: &mut Vec<Slot<T>>, last: T, all: T, span: Span) {
    if slots.is_empty() && last != all {
        slots.push(Slot { value: last, span });
    }
}
