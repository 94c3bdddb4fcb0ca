//! Work asked for twice where a pilot hears it once: an inspection read from a question or a
//! wish, then ordered; the job's name read as a first inspection before the work in full.
//! Both run on the finished steps, when every inspection is known.

use aquachat_runtime::plan::{Action, Band, DefectKind};

use super::super::explain::Step;
use super::{Composer, placed};

impl Composer<'_> {
    /// "Inspect the south face twice: once at 3 m, then at 1 m in high detail": the passes
    /// counted, then each said. The count is the number flown: the passes said one by one
    /// replace the identical ones the count made.
    pub(super) fn passes_spelt_out(&mut self) {
        let mut i = 0;
        while i < self.steps.len() {
            let (passes, region) = match &self.steps[i].action {
                Action::Inspect { region, .. } if self.steps[i].passes > 1 => {
                    (self.steps[i].passes as usize, region.clone())
                }
                _ => {
                    i += 1;
                    continue;
                }
            };
            // The run of inspections of that region, with only looking and reporting between.
            let mut run = vec![i];
            let mut k = i + 1;
            while let Some(s) = self.steps.get(k) {
                match &s.action {
                    Action::Inspect { region: r, .. } if *r == region => run.push(k),
                    Action::Detect { .. } | Action::Report => {}
                    _ => break,
                }
                k += 1;
            }
            let spelt = run
                .iter()
                .any(|&j| self.steps[j].action != self.steps[i].action);
            let mut extra = run.len().saturating_sub(passes);
            let mut removed = 0;
            if spelt && extra > 0 {
                // Drop repeats of an identical pass before it, last first.
                for w in run.windows(2).rev() {
                    if extra > 0 && self.steps[w[1]].action == self.steps[w[0]].action {
                        self.steps.remove(w[1]);
                        extra -= 1;
                        removed += 1;
                        // (And its looking, when the pass before looked the same way.)
                        let at = |j: usize| self.steps.get(j).map(|s| s.action.clone());
                        if let (Some(Action::Detect { .. }), Some(before)) =
                            (at(w[1]), w[1].checked_sub(1))
                            && at(w[1]) == at(before)
                        {
                            self.steps.remove(w[1]);
                            removed += 1;
                        }
                    }
                }
            }
            // (Past the run, less what was taken out of it.)
            i = k - removed;
        }
    }

    /// "Insurer needs a full photo record of the net. Inspect all faces with pictures every
    /// 1 m", "Is the net damaged anywhere? ... Check all of it and report": one inspection
    /// read from a question or a wish, then asked for by an order (nothing but looking and
    /// reporting between, the order not said in sequence, again or twice, no setting said
    /// differently), is flown once, with every setting either said.
    pub(super) fn merge_said_twice(&mut self) {
        const SLOTS: [&str; 4] = ["pattern", "standoff_m", "detail", "capture_every_m"];
        let mut i = 0;
        while i < self.steps.len() {
            let Action::Inspect { region, .. } = &self.steps[i].action else {
                i += 1;
                continue;
            };
            let region = region.clone();
            let after = |k: usize, steps: &[Step]| {
                steps[k..]
                    .iter()
                    .take_while(|s| matches!(s.action, Action::Detect { .. } | Action::Report))
                    .count()
            };
            let j = i + 1 + after(i + 1, &self.steps);
            let Some(second) = self.steps.get(j) else {
                break;
            };
            let first = &self.steps[i];
            let same = matches!(&second.action, Action::Inspect { region: r, .. } if *r == region);
            let value =
                |s: &Step, slot: &str| s.traces.iter().find(|t| t.0 == slot).map(|t| t.1.clone());
            let agree = SLOTS.iter().all(|slot| {
                !(first.said(slot) && second.said(slot))
                    || value(first, slot) == value(second, slot)
            });
            if !same || !agree || !first.indirect || first.repeat || second.repeat {
                i += 1;
                continue;
            }
            let tail = after(j + 1, &self.steps);
            let block: Vec<Step> = self.steps.drain(i..j + 1 + tail).collect();
            let (mut merged, second) = (block[0].clone(), &block[j - i]);
            if let (
                Action::Inspect {
                    pattern,
                    standoff_m,
                    detail,
                    capture_every_m,
                    ..
                },
                Action::Inspect {
                    pattern: p2,
                    standoff_m: s2,
                    detail: d2,
                    capture_every_m: c2,
                    ..
                },
            ) = (&mut merged.action, &second.action)
            {
                if second.said("pattern") {
                    *pattern = *p2;
                }
                if second.said("standoff_m") {
                    *standoff_m = *s2;
                }
                if second.said("detail") {
                    *detail = *d2;
                }
                if second.said("capture_every_m") {
                    *capture_every_m = *c2;
                }
            }
            for slot in SLOTS {
                if second.said(slot)
                    && let Some(t) = second.traces.iter().find(|t| t.0 == slot)
                {
                    merged.trace(slot, t.1.clone(), t.2.clone());
                }
            }
            let mut out = vec![merged];
            let mut defects: Vec<DefectKind> = Vec::new();
            let mut detect: Option<Step> = None;
            let mut report: Option<Step> = None;
            for s in block
                .iter()
                .filter(|s| !matches!(s.action, Action::Inspect { .. }))
            {
                match &s.action {
                    Action::Detect { defects: d } => {
                        for k in d {
                            if !defects.contains(k) {
                                defects.push(*k);
                            }
                        }
                        detect.get_or_insert_with(|| s.clone());
                    }
                    _ => {
                        report.get_or_insert_with(|| s.clone());
                    }
                }
            }
            if let Some(mut d) = detect {
                // "any" is every kind: a named kind beside it adds nothing.
                if defects.contains(&DefectKind::Any) {
                    defects = vec![DefectKind::Any];
                }
                d.action = Action::Detect { defects };
                out.push(d);
            }
            out.extend(report);
            let n = out.len();
            self.steps.splice(i..i, out);
            i += n;
        }
    }

    /// "Storm damage survey: inspect the whole net in high detail, look for any damage":
    /// the job's name read as a first inspection that no word placed, before the whole net
    /// said again in full. The named one stands; what the title looked for goes with it.
    pub(super) fn drop_title_inspection(&mut self) {
        let inspects = |s: &Step| matches!(s.action, Action::Inspect { .. });
        let Some(first) = self.steps.iter().position(inspects) else {
            return;
        };
        let opens = self.steps[..first]
            .iter()
            .all(|s| matches!(s.action, Action::MoveTo { .. }));
        let whole = |s: &Step| {
            matches!(&s.action, Action::Inspect { region, .. }
                if region.face == aquachat_runtime::plan::Face::All
                    && region.band == Band::All
                    && region.part == aquachat_runtime::plan::Part::All)
        };
        let Some(again) = self.steps[first + 1..]
            .iter()
            .position(inspects)
            .map(|k| first + 1 + k)
        else {
            return;
        };
        if !opens || placed(&self.steps[first]) || !whole(&self.steps[first]) {
            return;
        }
        if !placed(&self.steps[again]) || !whole(&self.steps[again]) {
            return;
        }
        let title_defects = match self.steps.get(first + 1).map(|s| &s.action) {
            Some(Action::Detect { defects }) => Some(defects.clone()),
            _ => None,
        };
        let drop = if title_defects.is_some() { 2 } else { 1 };
        // (Nothing but moves between the two: a report or a picture after the first is work
        // of its own.)
        let between_moves = self
            .steps
            .get(first + drop..again)
            .is_some_and(|b| b.iter().all(|s| matches!(s.action, Action::MoveTo { .. })));
        if again < first + drop || !between_moves {
            return;
        }
        self.steps.drain(first..first + drop);
        let again = again - drop;
        if let Some(defects) = title_defects {
            match self.steps.get_mut(again + 1).map(|s| &mut s.action) {
                Some(Action::Detect { defects: own }) => {
                    for d in defects {
                        if !own.contains(&d) {
                            own.push(d);
                        }
                    }
                }
                _ => self
                    .steps
                    .insert(again + 1, Step::new(Action::Detect { defects })),
            }
        }
    }
}
