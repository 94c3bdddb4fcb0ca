//! Depth bounds the operator set for the whole command ("inspect the net but stay above 3 m",
//! "don't go deeper than 2 m"). They become the plan's [`OperatorLimits`], which every check
//! of the plan holds it to; here they are also fitted to its places: a band that leaves them
//! is dropped from "all", one the operator named is refused, a move to a pen goes to a band
//! within them, and a point outside them is refused.

use aquachat_runtime::plan::{Action, Band, OperatorLimits, Region, Target};

use super::super::frame::Frame;
use super::super::grounding::{self, trim};
use super::Composer;

/// A depth bound and the words that set it.
#[derive(Debug, Clone)]
pub(super) struct Bound {
    pub depth_m: f64,
    pub words: String,
}

/// The shallowest and deepest the work may go.
#[derive(Debug, Clone, Default)]
pub(super) struct DepthBounds {
    pub min: Option<Bound>,
    pub max: Option<Bound>,
}

impl DepthBounds {
    /// The bounds as the plan carries them.
    pub fn limits(&self) -> OperatorLimits {
        OperatorLimits {
            min_depth_m: self.min.as_ref().map(|b| b.depth_m),
            max_depth_m: self.max.as_ref().map(|b| b.depth_m),
        }
    }

    fn is_empty(&self) -> bool {
        self.min.is_none() && self.max.is_none()
    }

    fn allows(&self, from: f64, to: f64) -> bool {
        self.limits().allows(from, to)
    }

    /// The words that set the bounds, for a trace.
    fn words(&self) -> String {
        let words: Vec<&str> = [&self.min, &self.max]
            .into_iter()
            .flatten()
            .map(|b| b.words.as_str())
            .collect();
        words.join(", ")
    }

    /// The bounds in numbers, for a refusal: "stay above 3 m".
    fn range(&self) -> String {
        self.limits().describe()
    }
}

impl Composer<'_> {
    /// Keeps the tightest bounds a clause sets.
    pub(super) fn note_bounds(&mut self, f: &Frame) {
        if let Some(m) = &f.quantities.max_depth
            && self
                .bounds
                .max
                .as_ref()
                .is_none_or(|b| m.value.value < b.depth_m)
        {
            self.bounds.max = Some(Bound {
                depth_m: m.value.value,
                words: self.words(m.span),
            });
        }
        if let Some(m) = &f.quantities.min_depth
            && self
                .bounds
                .min
                .as_ref()
                .is_none_or(|b| m.value.value > b.depth_m)
        {
            self.bounds.min = Some(Bound {
                depth_m: m.value.value,
                words: self.words(m.span),
            });
        }
    }

    /// Fits every step's place into the bounds, once all clauses are composed.
    pub(super) fn apply_bounds(&mut self) -> Result<(), String> {
        if self.bounds.is_empty() {
            return Ok(());
        }
        if let (Some(a), Some(b)) = (&self.bounds.min, &self.bounds.max)
            && a.depth_m > b.depth_m + aquachat_runtime::plan::LIMIT_SLACK_M
        {
            return Err(format!(
                "I can't stay deeper than {} m and above {} m at once.",
                trim(a.depth_m),
                trim(b.depth_m)
            ));
        }
        if let Some(b) = &self.bounds.max
            && b.depth_m <= 0.0
        {
            return Err(format!(
                "A depth limit of {} m leaves no water to work in.",
                trim(b.depth_m)
            ));
        }
        let steps = std::mem::take(&mut self.steps);
        for step in steps {
            match &step.action {
                Action::Inspect { region, .. } => {
                    let bands = self.bands_within(region, "inspect")?;
                    let pen = self.bound_pen(region);
                    for band in bands {
                        let mut s = step.clone();
                        if let Action::Inspect { region, .. } = &mut s.action {
                            region.cage = region.cage.take().or(pen.clone());
                            if region.band != band {
                                region.band = band;
                                s.trace("region.band", band.as_str(), self.bounds.words());
                            }
                        }
                        self.steps.push(s);
                    }
                }
                Action::MoveTo {
                    target: Target::Cage { id },
                } => {
                    // A pen is approached at the middle of its net, which is the middle of
                    // its middle band; when that band is outside the bounds, the approach
                    // goes to the middle of a band within them.
                    let region = Region {
                        cage: Some(id.clone()),
                        ..Region::all()
                    };
                    let band = move_band(&self.bands_within(&region, "go to")?, Band::All);
                    let mut s = step.clone();
                    if !matches!(band, Band::All | Band::Middle) {
                        s.action = Action::MoveTo {
                            target: Target::Region {
                                region: Region { band, ..region },
                            },
                        };
                        for t in &mut s.traces {
                            if t.0 == "target.id" {
                                t.0 = "target.region.scope.cage".into();
                            }
                        }
                        s.trace("target.region.band", band.as_str(), self.bounds.words());
                    }
                    self.steps.push(s);
                }
                Action::MoveTo {
                    target: Target::Region { region },
                } => {
                    let band = move_band(&self.bands_within(region, "go to")?, region.band);
                    let pen = self.bound_pen(region);
                    let mut s = step.clone();
                    if let Action::MoveTo {
                        target: Target::Region { region },
                    } = &mut s.action
                    {
                        region.cage = region.cage.take().or(pen);
                        if region.band != band {
                            region.band = band;
                            s.trace("target.region.band", band.as_str(), self.bounds.words());
                        }
                    }
                    self.steps.push(s);
                }
                Action::MoveTo {
                    target: Target::Point { z, .. },
                } if !self.bounds.allows(*z, *z) => {
                    return Err(format!(
                        "I can't go to {} m deep and {}.",
                        trim(*z),
                        self.bounds.range()
                    ));
                }
                _ => self.steps.push(step),
            }
        }
        Ok(())
    }

    /// The bands of `region` that lie within the bounds: `[All]` when all of them do.
    /// On a site of several pens, the pen the bands were chosen at: the plan must name it, or
    /// the region would be checked (and flown) at whichever pen is nearest.
    fn bound_pen(&self, region: &Region) -> Option<String> {
        if region.cage.is_some() || self.site.world.pens.len() < 2 {
            return None;
        }
        grounding::default_pen(self.site, self.cage.as_ref().map(|c| c.0.as_str()))
    }

    /// `verb` says what the step does there, for a refusal.
    fn bands_within(&self, region: &Region, verb: &str) -> Result<Vec<Band>, String> {
        let id = grounding::default_pen(
            self.site,
            region
                .cage
                .as_deref()
                .or(self.cage.as_ref().map(|c| c.0.as_str())),
        );
        let Some(pen) = id.as_deref().and_then(|id| self.site.pen(id)) else {
            return Ok(vec![region.band]);
        };
        let fits = |band: Band| {
            let (a, b) = pen.band_range(band);
            self.bounds.allows(a, b)
        };
        let named = match region.band {
            Band::All => vec![Band::Top, Band::Middle, Band::Bottom],
            band => vec![band],
        };
        let kept: Vec<Band> = named.iter().copied().filter(|b| fits(*b)).collect();
        if kept.len() == 3 {
            return Ok(vec![Band::All]);
        }
        if kept.is_empty() {
            let (a, b) = pen.band_range(region.band);
            return Err(if region.band == Band::All {
                format!(
                    "I can't {} and {verb} {}: no third of its net ({}-{} m deep) lies within \
                     that.",
                    self.bounds.range(),
                    pen.id(),
                    trim(a),
                    trim(b)
                )
            } else {
                format!(
                    "I can't {} the {} band of {} ({a:.1}-{b:.1} m deep) and {}.",
                    if verb == "inspect" { "work on" } else { verb },
                    region.band,
                    pen.id(),
                    self.bounds.range()
                )
            });
        }
        Ok(kept)
    }
}

/// One place to go among the allowed `bands`: the one nearest mid-depth.
fn move_band(bands: &[Band], named: Band) -> Band {
    if bands.contains(&Band::Middle) {
        Band::Middle
    } else {
        bands.last().copied().unwrap_or(named)
    }
}
