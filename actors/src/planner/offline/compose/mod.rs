//! Turns frames into plan steps, clause by clause, keeping track of what the vehicle will have
//! done so far: steps a precondition needs are added (a picture needs the vehicle at a net,
//! defect detection needs imagery), and nothing is inspected twice unless asked.

use aquachat_runtime::Site;
use aquachat_runtime::plan::{Action, Band};

mod bounds;
mod checks;
mod inspect;
mod places;
mod twice;

use super::OfflineConfig;
use super::clauses::Lead;
use super::explain::{Quoter, Step};
use super::frame::Frame;
use super::grounding;
use super::lexicon::Act;
use bounds::DepthBounds;

/// Builds the steps of a plan from its frames, in order.
pub(super) struct Composer<'a> {
    site: &'a Site,
    config: &'a OfflineConfig,
    q: Quoter<'a>,
    pub steps: Vec<Step>,
    /// Factors below 1 for each guess made.
    pub guesses: Vec<f64>,
    navigated: bool,
    imagery: bool,
    /// The pen the operator named last, and the words naming it.
    cage: Option<(String, String)>,
    prev_act: Option<Act>,
    /// Steps of the inspections the previous clause made (for "..., using a spiral").
    prev_inspects: Vec<usize>,
    frame_inspects: Vec<usize>,
    /// "At 3 m, scan the net": how-to words waiting for the inspection that follows.
    pending: Option<Frame>,
    /// A clause asked for nothing but negated actions ("don't inspect").
    pub negated_only: bool,
    /// "Stay above 3 m": bounds on the depth of every step of the command.
    bounds: DepthBounds,
    /// The last clause that asked for work, for "do the same on the west side"; kept only
    /// when some clause refers back, so other commands copy no frames.
    pub(super) prev_frame: Option<Frame>,
    /// The last such clause that named a part of the net, for "then the right part" after
    /// "go to the west face, top band, left part and take a photo".
    prev_place: Option<Frame>,
    /// The clauses of the last step ("inspect the east face, take a picture"), joined by
    /// commas or "and", for "and then do the same on the west".
    pub(super) prev_step: Vec<Frame>,
    refers_back: bool,
    /// Clauses not composed yet.
    remaining: usize,
    /// A report was asked for before anything to report: it is added after the work.
    report_after: bool,
    /// "Don't move": no move is added for a picture.
    stay_put: bool,
    /// The refusal of a clause that asked for nothing the vehicle does: the command's, if no
    /// other clause asks for work.
    pub out_of_scope: Option<String>,
}

const OUT_OF_SCOPE: &str = "I only plan net-pen work for the vehicle: inspect, move, take \
                            pictures, look for defects, report, hold and surface";

/// The order of a clause's actions: get there (the surface is a place too: "hover at the
/// surface"), work, then go home ("inspect please return to the base").
fn priority(a: Act) -> u8 {
    match a {
        Act::Move | Act::Surface => 0,
        Act::Hold => 1,
        Act::Inspect => 2,
        Act::Capture => 3,
        Act::Detect => 4,
        Act::Report => 5,
        Act::Return => 6,
    }
}

impl<'a> Composer<'a> {
    pub fn new(site: &'a Site, config: &'a OfflineConfig, q: Quoter<'a>) -> Self {
        Self {
            site,
            config,
            q,
            steps: Vec::new(),
            guesses: Vec::new(),
            // A vehicle that cannot go to a place is where its pilot put it.
            navigated: site.vehicle.no_position().is_some(),
            imagery: false,
            cage: None,
            prev_act: None,
            prev_inspects: Vec::new(),
            frame_inspects: Vec::new(),
            pending: None,
            negated_only: false,
            bounds: DepthBounds::default(),
            prev_frame: None,
            prev_place: None,
            prev_step: Vec::new(),
            refers_back: false,
            remaining: 0,
            report_after: false,
            stay_put: false,
            out_of_scope: None,
        }
    }

    fn push(&mut self, step: Step) -> usize {
        // "Sonra eve don - come home": the same move said twice in a row is flown once.
        if matches!(step.action, Action::MoveTo { .. })
            && let Some(last) = self.steps.last()
            && last.action == step.action
        {
            return self.steps.len() - 1;
        }
        match step.action {
            Action::MoveTo { .. } => self.navigated = true,
            Action::Inspect { .. } => {
                self.navigated = true;
                self.imagery = true;
                self.frame_inspects.push(self.steps.len());
            }
            Action::Capture => self.imagery = true,
            Action::Surface => self.navigated = false,
            _ => {}
        }
        self.steps.push(step);
        self.steps.len() - 1
    }

    fn words(&self, span: (usize, usize)) -> String {
        self.q.words(span)
    }

    /// The depth limits the command set, for the plan.
    pub fn limits(&self) -> aquachat_runtime::plan::OperatorLimits {
        self.bounds.limits()
    }

    /// Reads what holds for the whole command before any clause is composed: depth bounds,
    /// and "don't move" (so a picture is taken where the vehicle is).
    pub fn prepare(&mut self, frames: &[Frame]) {
        self.remaining = frames.len();
        self.refers_back = frames.iter().any(|f| {
            f.discourse.same
                || f.discourse.again
                || f.discourse.said_then
                || (f.verbs.acts.is_empty() && !f.regions.bands.is_empty())
        });
        for f in frames {
            self.note_bounds(f);
            if f.verbs.negated.iter().any(|a| a.value == Act::Move) {
                self.stay_put = true;
            }
        }
    }

    /// Adds the steps of one clause.
    pub fn frame(&mut self, f: &Frame) -> Result<(), String> {
        self.remaining = self.remaining.saturating_sub(1);
        if let Some(p) = self.pending.take() {
            if checks::inspects(f) {
                // "stay 3 ft off and do the west face": the "stay" kept the distance.
                for a in p.verbs.acts.iter().filter(|a| a.value == Act::Hold) {
                    self.q.words(a.span);
                }
                return self.frame(&with_flight_of(f, &p));
            }
            self.frame_now(&p)?;
        }
        if checks::modifier_only(f, !self.prev_inspects.is_empty()) {
            self.pending = Some(f.clone());
            return Ok(());
        }
        self.frame_now(f)
    }

    fn frame_now(&mut self, f: &Frame) -> Result<(), String> {
        let related;
        let f = match self.relate(f) {
            Some(g) => {
                related = g;
                &related
            }
            None => f,
        };
        self.frame_inspects.clear();
        let before = self.steps.len();
        let result = self.frame_inner(f, true);
        // "..., then inspect it again at high detail", "then the same face for fouling": work
        // said in sequence, or again, is meant twice (see `merge_said_twice`).
        let d = &f.discourse;
        let repeat = d.said_then || d.again || d.same || d.same_pass.is_some() || d.passes() > 1;
        let indirect =
            !f.verbs.acts.iter().any(|a| a.value == Act::Inspect) || d.question || d.statement;
        for s in self.steps.iter_mut().skip(before) {
            s.repeat |= repeat;
            s.indirect |= indirect;
        }
        if !self.frame_inspects.is_empty() {
            self.prev_inspects = std::mem::take(&mut self.frame_inspects);
        }
        result
    }

    /// `may_repeat`: false for a clause already merged with the one before, which must not
    /// merge again.
    fn frame_inner(&mut self, f: &Frame, may_repeat: bool) -> Result<(), String> {
        // "Grab that rope with the gripper": work for a tool the vehicle lacks, refused as such
        // (not passed over as off topic).
        if let Some(span) = f.verbs.unsupported {
            return Err(format!(
                "{OUT_OF_SCOPE}; it carries a camera and no other sensors or tools, so \
                 \"{}\" (\"{}\") is beyond it.",
                super::clip(&self.words(f.span)),
                self.words(span)
            ));
        }
        if let Some(span) = f.regions.no_such_face {
            return Err(format!(
                "The net has no \"{}\": its faces are north, east, south and west (say the \
                 north-east corner, or the north and east faces).",
                self.words(span)
            ));
        }
        let in_scope = checks::in_scope(f);
        if checks::opening_right(f, self.q.tokens) {
            return Ok(());
        }
        let thanks = checks::thanks(f, &self.q.text(f.span));
        if (checks::preamble(f) || thanks) && !in_scope {
            return Ok(());
        }
        // Off topic, it is passed over when others ask for work (its words are left over
        // unless they name nothing at all); alone, or chained on with "then", it is refused.
        if checks::off_topic(f) {
            let refusal = format!(
                "{OUT_OF_SCOPE}, and \"{}\" is not one of those.",
                super::clip(&self.q.text(f.span))
            );
            if f.discourse.said_then {
                return Err(refusal);
            }
            self.out_of_scope.get_or_insert(refusal);
            return Ok(());
        }
        // "How deep is the net? Also, inspect its bottom band": the question is passed over
        // when work is asked for too; alone, it is refused.
        // "How deep does the net go?": a weak verb inside a question of fact asks nothing.
        let no_order = f.verbs.acts.is_empty() || (f.verbs.weak_only && f.discourse.question);
        if f.verbs.fact.is_some() && no_order && (self.remaining > 0 || !self.steps.is_empty()) {
            self.out_of_scope.get_or_insert(format!(
                "\"{}\" asks a question; I plan what the vehicle does.",
                super::clip(&self.q.text(f.span))
            ));
            return Ok(());
        }
        if f.verbs.fact.is_some() && f.verbs.acts.is_empty() {
            return Err(format!(
                "\"{}\" asks a question; I plan what the vehicle does. Ask for a task, e.g. \
                 'inspect the bottom of the net'.",
                super::clip(&self.words(f.span))
            ));
        }
        if let Some(span) = f.scope.inside {
            return Err(format!(
                "I can't take the vehicle to \"{}\": that is inside the net, and the vehicle \
                 stays outside it, at least {} m off.",
                self.words(span),
                self.site.limits.min_standoff_m
            ));
        }
        // "take a photo at 4 north, -4 east, 3 m - the feed pipe bracket is loose": what is at
        // the point the vehicle goes to, not work on it.
        // ("go to north three, east minus four ... and take a photo of the mooring line there":
        // a picture where the last move went.)
        let at_last_point = !f.has_region()
            && matches!(
                self.steps.last().map(|s| &s.action),
                Some(Action::MoveTo {
                    target: aquachat_runtime::plan::Target::Point { .. }
                })
            );
        let at_a_point = (f.quantities.names_point() || at_last_point)
            && f.verbs.unsupported.is_none()
            && f.verbs
                .acts
                .iter()
                .all(|a| matches!(a.value, Act::Move | Act::Capture | Act::Hold));
        if let (Some(span), None, true) = (f.scope.unmodelled, f.scope.net, at_a_point) {
            self.words(span);
        } else if let (Some(span), None) = (f.scope.unmodelled, f.scope.net) {
            return Err(format!(
                "I can't work on the {}: this site's model has only the nets of its pens; name \
                 a part of a net instead, e.g. 'inspect the bottom of the east side'.",
                self.words(span)
            ));
        }
        if let Some(c) = &f.scope.cage {
            let ids = grounding::resolve_cage(self.site, &c.value)
                .map_err(|e| format!("I can't find that cage: {e}."))?;
            if let Some(first) = ids.first() {
                self.cage = Some((first.clone(), self.words(c.span)));
            }
        }
        let only_moves = f.verbs.acts.iter().all(|a| a.value == Act::Move);
        // ("a bit closer to the net": the net says which way, not where.)
        let no_place = f.regions.faces.is_empty()
            && f.regions.bands.is_empty()
            && f.regions.corners2.is_empty()
            && f.scope.cage.is_none()
            && f.scope.base.is_none()
            && f.quantities.point.iter().all(Option::is_none);
        // "inspect the face you're facing": where that is depends on the vehicle too.
        let relative_only = only_moves || f.verbs.acts.iter().all(|a| a.value == Act::Inspect);
        if let (Some(span), true, true) = (f.regions.relative, relative_only, no_place) {
            return Err(format!(
                "I can't plan relative moves like \"{}\": name a place instead (a cage, a side \
                 or part of the net, the base, or a point x, y, depth).",
                self.words(span)
            ));
        }
        // "do the same on the west side", "then at 1.5 m in high detail": the clause before,
        // with what this one changes.
        let after_inspection = !self.prev_inspects.is_empty();
        let repeats = f.discourse.same
            || checks::shape_only(f, self.prev_act)
            || checks::place_only(f, self.prev_act)
            || checks::then_settings(f, after_inspection);
        if may_repeat
            && repeats
            && let Some(prev) = &self.prev_frame
        {
            let place = self.prev_place.as_ref().unwrap_or(prev);
            // "inspect the east face, take a picture, and then do the same on the west":
            // the whole step again, there.
            // (A move and a picture there is one piece of work: the picture goes there.)
            let works = |g: &&Frame| {
                g.verbs.image.is_some()
                    || g.verbs
                        .acts
                        .iter()
                        .any(|a| !matches!(a.value, Act::Move | Act::Return))
            };
            let whole_step = f.discourse.same
                && f.has_region()
                && self.prev_step.iter().filter(works).count() > 1;
            let merged: Vec<Frame> = if whole_step {
                self.prev_step
                    .iter()
                    .map(|g| same_as(g, place, f))
                    .collect()
            } else {
                vec![same_as(prev, place, f)]
            };
            for m in &merged {
                self.frame_inner(m, false)?;
            }
            // "1) East face, zigzag, 2 m, check for fouling. 2) Same for the west face.": the
            // settings of the inspection it repeats, where the clauses said them apart.
            if f.discourse.same {
                self.same_settings(None);
            }
            return Ok(());
        }
        let mut acts = self.acts(f);
        let all_round_already = !self.prev_inspects.is_empty()
            && self.prev_inspects.iter().all(|&i| {
                matches!(&self.steps[i].action, Action::Inspect { region, .. }
                    if region.face == aquachat_runtime::plan::Face::All)
            });
        if checks::restates_all_round(f) && all_round_already {
            if let Some(span) = f.regions.all_faces {
                self.q.words(span);
            }
            return Ok(());
        }
        if checks::bare_check(f, &acts) && !self.prev_inspects.is_empty() {
            return Ok(());
        }
        if checks::only_how(f, &acts) && !self.prev_inspects.is_empty() {
            return self.modify_previous(f);
        }
        if let (Some(span), true, false) =
            (f.discourse.same_settings, acts.is_empty(), f.has_region())
        {
            self.same_settings(Some(span));
            return Ok(());
        }
        if acts.is_empty() {
            // "Hold 10 s and take a picture; repeat that twice more": the whole step again.
            let holds_or_pictures = self.prev_step.len() > 1
                && self.prev_step.iter().any(|g| {
                    g.verbs.image.is_some()
                        || g.verbs
                            .acts
                            .iter()
                            .any(|a| matches!(a.value, Act::Hold | Act::Capture))
                });
            if f.discourse.again && !f.has_region() && !f.has_inspect_slots() && holds_or_pictures {
                if let Some(p) = &f.discourse.passes {
                    self.q.words(p.span);
                }
                let step = self.prev_step.clone();
                for _ in 0..f.discourse.passes().max(1) {
                    for g in &step {
                        self.frame_inner(g, false)?;
                    }
                }
                return Ok(());
            }
            // "Take a photo. And another.": the picture again (not "do it again but at 0.75 m
            // standoff": settings are the inspection's).
            if f.discourse.again
                && !f.has_region()
                && !f.has_inspect_slots()
                && self.prev_act == Some(Act::Capture)
            {
                return self.capture(f);
            }
            // "..., then do it again", "do it again at 1 m".
            if f.discourse.again && !f.has_region() && !self.prev_inspects.is_empty() {
                return self.repeat_previous(f);
            }
            if !f.has_region() && f.has_inspect_slots() && !self.prev_inspects.is_empty() {
                self.modify_previous(f)?;
                // "..., helix at 1.5 m each".
                self.settings_for_all(f)?;
                // "whole net, auto, 2m, holes": and what to look for.
                if !f.manner.defects.is_empty() {
                    self.detect(f, true)?;
                }
                return Ok(());
            }
            return Ok(());
        }
        acts.sort_by_key(|a| priority(*a));
        if self.refers_back {
            if f.discourse.lead != Some(Lead::Soft) {
                self.prev_step.clear();
            }
            self.prev_step.push(f.clone());
            self.prev_frame = Some(f.clone());
            if f.has_region() {
                self.prev_place = Some(f.clone());
            }
        }
        for act in &acts {
            match act {
                Act::Move | Act::Return => {
                    if !self.move_to(f, *act, acts.len() == 1)? && acts.len() == 1 {
                        // "north face, bottom third, zigzag, go": a bare "go" says to carry out
                        // the work ("could you nip down and grab a photo of ..." the same).
                        // Not "move over here": this planner does not know where that is.
                        let bare_go = f.verbs.weak_only
                            && f.discourse.unknown.is_empty()
                            && f.discourse.here.is_none()
                            && (!self.steps.is_empty() || self.remaining > 0);
                        if bare_go {
                            return Ok(());
                        }
                        return Err(NO_DESTINATION.into());
                    }
                }
                Act::Surface => {
                    // "Surface at base": there first, unless the plan is there already (not "up
                    // and home": up, then home).
                    if let Some(span) = f
                        .scope
                        .base
                        .filter(|_| f.scope.at_base && !acts.contains(&Act::Return))
                    {
                        let words = self.words(span);
                        let at_base = matches!(
                            self.steps.last().map(|s| &s.action),
                            Some(Action::MoveTo {
                                target: aquachat_runtime::plan::Target::Base
                            })
                        );
                        if !at_base {
                            let mut step = Step::new(Action::MoveTo {
                                target: aquachat_runtime::plan::Target::Base,
                            });
                            step.trace("target", "base", words);
                            self.push(step);
                        }
                    }
                    self.push(Step::new(Action::Surface));
                }
                Act::Hold => self.hold(f, &acts)?,
                Act::Inspect => self.inspect(f, false)?,
                Act::Capture => self.capture(f)?,
                Act::Detect => {
                    // "inspect the north face and look for holes at 1 m standoff": how to fly
                    // said with what to look for is the inspection's.
                    if !acts.contains(&Act::Inspect)
                        && !f.has_region()
                        && f.has_inspect_slots()
                        && !self.prev_inspects.is_empty()
                    {
                        self.modify_previous(f)?;
                    }
                    self.detect(f, acts.contains(&Act::Inspect))?
                }
                Act::Report => self.report(f)?,
            }
        }
        if let Some(span) = f.discourse.same_settings {
            self.same_settings(Some(span));
        }
        if let Some(span) = f.discourse.at_each
            && acts.contains(&Act::Capture)
        {
            self.pictures_at_each_move(span);
        }
        // "the left part, then the center part, then the right part, all in the bottom band":
        // the band of every one of them.
        if f.discourse.to_all.is_some()
            && f.regions.all_faces.is_none()
            && let [band] = f.regions.bands.as_slice()
        {
            self.band_for_all(band.value, band.span);
        }
        self.settings_for_all(f)?;
        // "Zigzag the east face, photos every metre. Then repeat that on the west face": a
        // picture every so many metres is an inspection's spacing; what is repeated is the
        // inspection.
        let spacing_only = acts == [Act::Capture] && f.quantities.every.is_some();
        self.prev_act = if spacing_only {
            Some(Act::Inspect)
        } else {
            acts.iter()
                .copied()
                .find(|a| *a != Act::Detect)
                .or(acts.first().copied())
        };
        Ok(())
    }

    /// The acts of a frame after resolving light verbs, implied verbs and combinations.
    fn acts(&mut self, f: &Frame) -> Vec<Act> {
        let mut acts: Vec<Act> = f.verbs.acts.iter().map(|a| a.value).collect();
        // "Just send me a photo of the west face": the picture is taken to be sent.
        let sends_picture = acts.contains(&Act::Report) && !f.verbs.image_named_before;
        // ("inspect the north and east faces, each with photos every metre": the pictures
        // are the inspections', taken as they fly.)
        let wants_picture = f.verbs.image.is_some()
            && (f.verbs.take
                || sends_picture
                || (f.quantities.every.is_some() && !acts.contains(&Act::Inspect))
                || (acts.is_empty() && !f.verbs.image_named_before));
        if wants_picture && !acts.contains(&Act::Capture) {
            acts.push(Act::Capture);
        }

        // "inspect the net but don't inspect the north face": the inspection stands, less
        // what it leaves out.
        let excludes = !f.regions.except_faces.is_empty()
            || !f.regions.except_bands.is_empty()
            || !f.regions.except_parts.is_empty();
        acts.retain(|a| {
            !f.verbs.negated.iter().any(|n| n.value == *a) || (*a == Act::Inspect && excludes)
        });
        // "don't take pictures of the north face" asks for nothing; "the north face, no
        // photos" still asks for the north face, named before the negation.
        let region_first = {
            let region_start = f.regions.start();
            let negation_start = f.verbs.negated.iter().map(|s| s.span.0).min();
            region_start.zip(negation_start).is_some_and(|(r, n)| r < n)
        };
        if acts.is_empty() && !f.verbs.negated.is_empty() && !region_first {
            self.negated_only = true;
            return acts;
        }
        if acts.is_empty() {
            acts = self.implied_acts(f);
        }
        let has = |acts: &[Act], a: Act| acts.contains(&a);
        // "hold 2 m from the net", "staying above 3 m" while inspecting: a distance or a depth
        // to keep, not a pause.
        let keeps = f.quantities.standoff.is_some()
            || f.quantities.max_depth.is_some()
            || f.quantities.min_depth.is_some();
        if has(&acts, Act::Hold) && keeps && f.quantities.duration.is_none() {
            for a in f.verbs.acts.iter().filter(|a| a.value == Act::Hold) {
                self.q.words(a.span);
            }
            acts.retain(|a| *a != Act::Hold);
            if acts.is_empty() && !self.prev_inspects.is_empty() {
                return acts;
            }
        }
        if has(&acts, Act::Surface) {
            if f.quantities.depth.is_some() {
                // "rise to 2 m" is a move to a depth.
                acts.retain(|a| *a != Act::Surface);
                acts.push(Act::Move);
            } else {
                acts.retain(|a| !matches!(a, Act::Move | Act::Return));
            }
        }
        // "go up", "go up to the top": the surface, unless a part of the net is named.
        let only_top = f.regions.bands.iter().all(|b| b.value == Band::Top)
            && f.regions.faces.is_empty()
            && f.regions.parts.is_empty()
            && f.scope.net.is_none()
            && !f.regions.region_noun;
        if f.quantities.up
            && has(&acts, Act::Move)
            && only_top
            && f.quantities.depth.is_none()
            && f.scope.cage.is_none()
        {
            acts.retain(|a| *a != Act::Move);
            acts.insert(0, Act::Surface);
        }
        // "go and inspect the east side": the inspection takes the vehicle there.
        let own_target =
            f.scope.cage.is_some() || f.scope.base.is_some() || f.quantities.names_point();
        // "fly a spiral", "swim a lawnmower pattern over the east side": the pattern is the
        // work, unless it only says how to get to the base or a point.
        let elsewhere = f.scope.base.is_some() || f.quantities.names_point();
        // "fly round the pen": circling the net is inspecting it.
        let circles =
            f.regions.all_faces.is_some() && f.scope.net.is_some() && f.regions.faces.is_empty();
        // "send the ROV round the north face for any tears": going there to look is looking.
        let looks_for = f.verbs.weak_only && !f.manner.defects.is_empty() && f.has_region();
        if has(&acts, Act::Move)
            && (f.manner.pattern.is_some() || circles || looks_for)
            && !elsewhere
        {
            acts.retain(|a| *a != Act::Move);
            if !has(&acts, Act::Inspect) {
                acts.push(Act::Inspect);
            }
        }
        let works = has(&acts, Act::Inspect) || has(&acts, Act::Capture) || has(&acts, Act::Detect);
        if works && !own_target {
            acts.retain(|a| *a != Act::Move);
        }
        // "then the north face for fouling with a photo every metre": pictures along a path
        // are an inspection, and what it looks for is looked for.
        let surveys =
            has(&acts, Act::Inspect) || (has(&acts, Act::Capture) && f.quantities.every.is_some());
        if surveys && !f.manner.defects.is_empty() && !has(&acts, Act::Detect) {
            acts.push(Act::Detect);
        }
        if self.looks_in_imagery(f) {
            acts.retain(|a| *a != Act::Inspect);
        }
        // "what did you find?": asks for the results, orders no work.
        let asks_results = f.discourse.asks
            && f.discourse.asks_what
            && f.verbs.weak_only
            && !f.has_region()
            && f.scope.net.is_none()
            && f.scope.cage.is_none()
            && f.manner.defects.is_empty()
            && !acts.is_empty()
            && acts.iter().all(|a| matches!(a, Act::Inspect | Act::Detect));
        if asks_results {
            acts = vec![Act::Report];
        }
        if f.discourse.asks && !has(&acts, Act::Report) && !f.manner.defects.is_empty() {
            acts.push(Act::Report);
        }
        acts
    }

    /// "inspect the east face, looking for kelp", "..., then check for holes": a light look
    /// for defects that names no place, after an inspection, looks in that inspection's
    /// imagery; it flies no new one.
    fn looks_in_imagery(&self, f: &Frame) -> bool {
        // "(b) vegetation check on the same pass".
        if let Some(span) = f.discourse.same_pass
            && self.has_inspection()
            && !f.manner.defects.is_empty()
            && !f.has_region()
        {
            self.q.words(span);
            return true;
        }
        self.has_inspection()
            && f.verbs.weak_only
            && !f.manner.defects.is_empty()
            && !f.has_region()
            && !f.has_inspect_slots()
            && f.scope.cage.is_none()
            && f.scope.net.is_none()
            && !f.discourse.again
    }

    /// Verbs a verbless clause implies: "then the south side" repeats the last verb; slots of
    /// an inspection mean an inspection; "home" means go there.
    fn implied_acts(&mut self, f: &Frame) -> Vec<Act> {
        // "..., left part then right part. Skip the centre.": what the work before already
        // leaves out, said again.
        let only_exclusions = f.regions.faces.is_empty()
            && f.regions.bands.is_empty()
            && f.regions.parts.is_empty()
            && f.regions.all_faces.is_none()
            && f.regions.corners2.is_empty();
        if only_exclusions && f.has_region() && self.left_out_already(f) {
            let r = &f.regions;
            for s in r.except_faces.iter().map(|s| s.span) {
                self.q.words(s);
            }
            for s in r.except_bands.iter().map(|s| s.span) {
                self.q.words(s);
            }
            for s in r.except_parts.iter().map(|s| s.span) {
                self.q.words(s);
            }
            return Vec::new();
        }
        // "take a picture at north 3 ... Then another at north -3, east 3": another picture,
        // there.
        if f.discourse.again
            && self.prev_act == Some(Act::Capture)
            && (f.quantities.names_point()
                || f.has_region()
                || f.scope.base.is_some()
                || f.scope.net.is_some())
        {
            return vec![Act::Capture];
        }
        let continues = matches!(f.discourse.lead, Some(Lead::Then | Lead::Soft));
        let reusable = matches!(
            self.prev_act,
            Some(Act::Inspect | Act::Move | Act::Capture | Act::Detect)
        );
        // "then the south side" repeats the verb; "next, a lawnmower pattern on the north face"
        // is an inspection whatever came before.
        let inspect_words = f.has_inspect_slots() && self.prev_act == Some(Act::Move);
        if continues && reusable && !inspect_words && (f.has_region() || f.scope.cage.is_some()) {
            self.guesses.push(0.95);
            return self.prev_act.into_iter().collect();
        }
        if !f.discourse.unknown.is_empty() && !f.scope.domain {
            return Vec::new();
        }
        if !f.has_region() && f.has_inspect_slots() && !self.prev_inspects.is_empty() {
            return Vec::new();
        }
        // "..., high detail, all defect types": what to look for in the inspection just
        // asked for.
        if !f.manner.defects.is_empty()
            && !f.has_region()
            && !f.has_inspect_slots()
            && self.has_inspection()
        {
            return vec![Act::Detect];
        }
        // "photo, wait 10 s, photo": the noun is the order.
        if f.verbs.image.is_some() && !f.has_region() && !f.has_inspect_slots() {
            return vec![Act::Capture];
        }
        // "hold two minutes then up", "Up and home": up is to the surface.
        if f.quantities.up
            && !f.has_region()
            && !f.quantities.names_point()
            && f.quantities.depth.is_none()
            && f.quantities.loose.is_empty()
        {
            return vec![Act::Surface];
        }
        // "don't bother with the east face, just do the west face": an exclusion alone is
        // no work of its own when the work comes after it.
        let only_exclusions = f.regions.faces.is_empty()
            && f.regions.bands.is_empty()
            && f.regions.parts.is_empty()
            && f.regions.all_faces.is_none()
            && f.regions.corners2.is_empty();
        if only_exclusions && f.has_region() && self.remaining > 0 {
            return Vec::new();
        }

        // "Next waypoint: west face, bottom band, centre": a place to go.
        if f.quantities.place_word.is_some()
            && f.has_region()
            && !f.has_inspect_slots()
            && f.manner.defects.is_empty()
        {
            self.guesses.push(0.9);
            return vec![Act::Move];
        }
        if f.has_region() || f.has_inspect_slots() || !f.manner.defects.is_empty() {
            // "spiral around the cage", "sweep the east side": the pattern is the verb.
            if f.manner.pattern.is_none() {
                self.guesses.push(0.9);
            }
            return vec![Act::Inspect];
        }
        if f.scope.base.is_some() {
            self.guesses.push(0.9);
            return vec![Act::Return];
        }
        if f.scope.cage.is_some() || f.quantities.names_point() {
            self.guesses.push(0.85);
            return vec![Act::Move];
        }
        // "1) pen 2) top band east face": a step that names only the pen goes there.
        if checks::pen_only(f) {
            self.guesses.push(0.9);
            return vec![Act::Move];
        }
        Vec::new()
    }

    /// Steps added after the last clause.
    pub fn finish(&mut self) -> Result<(), String> {
        if let Some(p) = self.pending.take() {
            self.frame_now(&p)?;
        }
        self.apply_bounds()?;
        self.drop_title_inspection();
        self.merge_said_twice();
        self.passes_spelt_out();
        if self.report_after
            && self.imagery
            && !matches!(self.steps.last().map(|s| &s.action), Some(Action::Report))
        {
            self.push(Step::new(Action::Report));
        }
        if self.unplaced_before_placed() {
            self.guesses.push(UNPLACED_INSPECTION);
        }
        let last_detect = self
            .steps
            .iter()
            .rposition(|s| matches!(s.action, Action::Detect { .. }));
        let last_report = self
            .steps
            .iter()
            .rposition(|s| matches!(s.action, Action::Report));
        if self.config.add_report_for_detect
            && let Some(d) = last_detect
            && last_report.is_none_or(|r| r < d)
        {
            let mut step = Step::new(Action::Report);
            step.trace(
                "action",
                "added: configured to report after defect detection",
                "",
            );
            self.steps.insert(d + 1, step);
        }
        Ok(())
    }
}

/// The confidence factor of an inspection that no word placed, beside one the operator placed:
/// more likely a misreading than work of its own. After it ("inspect the east face ...,
/// looking for kelp"), it is the first inspection misread; before it ("WO-44821 Net integrity
/// check. 1. Inspect the west face ..."), a title read as work.
pub(super) const UNPLACED_INSPECTION: f64 = 0.5;

impl Composer<'_> {
    /// The steps so far hold an inspection.
    pub(super) fn has_inspection(&self) -> bool {
        self.steps
            .iter()
            .any(|s| matches!(s.action, Action::Inspect { .. }))
    }

    fn unplaced_before_placed(&self) -> bool {
        let inspections: Vec<&Step> = self
            .steps
            .iter()
            .filter(|s| matches!(s.action, Action::Inspect { .. }))
            .collect();
        inspections
            .iter()
            .position(|s| !placed(s))
            .is_some_and(|first| inspections[first + 1..].iter().any(|s| placed(s)))
    }
}

/// True when some word of the command placed the step's region (no region slot of it is a
/// default).
pub(super) fn placed(s: &Step) -> bool {
    s.traces
        .iter()
        .any(|(slot, _, words)| slot.starts_with("region.") && !words.is_empty())
}

const NO_DESTINATION: &str = "Where should the vehicle go? Name a cage, a side or part of the \
                              net, the base, or a point (x, y, depth).";

/// `f` with every slot it lacks taken from `prev`: the region, the verbs, the defects and the
/// way to fly. It no longer refers back, so it is read as a clause of its own.
/// `f` as the clause `prev` again: its work, and the regions of `place` (the last clause
/// that named one) where `f` names none of its own.
fn same_as(prev: &Frame, place: &Frame, f: &Frame) -> Frame {
    let mut out = with_flight_of(f, prev);
    out.discourse.same = false;
    out.discourse.said_then = false;
    out.discourse.lead = Some(Lead::Soft);
    let src = if prev.has_region() { prev } else { place };
    // The band, or the depth that said it ("at 4 m deep ... same for the north face").
    if f.regions.bands.is_empty() && f.regions.except_bands.is_empty() {
        out.quantities.depth = out
            .quantities
            .depth
            .clone()
            .or_else(|| src.quantities.depth.clone());
    }
    if !f.has_region() {
        out.regions = src.regions.clone();
        out.discourse.ands = src.discourse.ands.clone();
        // "Orbit the pen at 3 m, then at 1 m": all of the pen again (with no place of its own
        // the clause would only change the inspection before).
        if !src.has_region() && src.scope.net.is_some() && src.manner.pattern.is_some() {
            out.regions.all_faces = src.scope.net;
        }
    } else {
        if f.regions.faces.is_empty()
            && f.regions.corners2.is_empty()
            && f.regions.all_faces.is_none()
        {
            // Only a band or a part: on the same side.
            out.regions.faces = src.regions.faces.clone();
            out.regions.corners2 = src.regions.corners2.clone();
            out.regions.all_faces = src.regions.all_faces;
            out.regions.except_faces = src.regions.except_faces.clone();
            if f.regions.parts.is_empty() && f.regions.except_parts.is_empty() {
                out.regions.parts = src.regions.parts.clone();
            }
        }
        // "the bottom of the west side, then the same on the east": the same band.
        if f.regions.bands.is_empty() && f.regions.except_bands.is_empty() {
            out.regions.bands = src.regions.bands.clone();
            out.regions.except_bands = src.regions.except_bands.clone();
        }
        // "west face, centre part, ... Then same for the east face": the same part too.
        if f.discourse.same
            && f.regions.parts.is_empty()
            && f.regions.except_parts.is_empty()
            && !f.regions.faces.is_empty()
        {
            out.regions.parts = src.regions.parts.clone();
        }
    }
    if f.verbs.acts.is_empty() {
        out.verbs.acts = prev.verbs.acts.clone();
        out.verbs.image = out.verbs.image.or(prev.verbs.image);
        out.verbs.take = out.verbs.take || prev.verbs.take;
    }
    // "then go to the bottom band of the same face and take a picture": work of its own takes
    // the place only, not what the clause before looked for.
    let own_work = !f.verbs.acts.is_empty() && !f.verbs.looks();
    if f.manner.defects.is_empty() && !own_work {
        out.manner.defects = prev.manner.defects.clone();
    }
    out.scope.domain = true;
    out
}

/// `f` with the how-to slots it lacks taken from `modifiers`.
fn with_flight_of(f: &Frame, modifiers: &Frame) -> Frame {
    let mut out = f.clone();
    // A pattern only ruled out ("not a lawnmower") yields to one that was named.
    let ruled_out_only = out.manner.not_pattern.is_some() && modifiers.manner.pattern.is_some();
    if out.manner.pattern.is_none() || ruled_out_only {
        out.manner.pattern = modifiers.manner.pattern.clone();
        out.manner.not_pattern = modifiers.manner.not_pattern;
    }
    if out.manner.detail.is_none() {
        out.manner.detail = modifiers.manner.detail.clone();
    }
    // "do it again at 1 m": a bare length is this clause's standoff.
    let own_length = out.quantities.loose.iter().any(|(_, after_to)| !after_to);
    if out.quantities.standoff.is_none()
        && out.quantities.closest.is_none()
        && out.quantities.close.is_none()
        && !own_length
    {
        out.quantities.standoff = modifiers.quantities.standoff.clone();
        out.quantities.closest = modifiers.quantities.closest;
        out.quantities.close = modifiers.quantities.close;
        if out.quantities.loose.is_empty() {
            out.quantities.loose = modifiers.quantities.loose.clone();
        }
    }
    if out.quantities.every.is_none() {
        out.quantities.every = modifiers.quantities.every.clone();
    }
    out
}
