//! The inspection report a fish farmer reads: first the answer (is each net whole, holed,
//! fouled; how much of it was seen), then each defect with where it is in the words a farmer
//! uses (pen, face, band, depth, bearing) and its size, then what the vehicle did and how close
//! it came to the site's limits. Written as `report.json` (this model), `report.md` and
//! `report.html` (one self-contained file, the figures inlined, to open or mail).
//!
//! Plain code from a [`MissionSummary`] and the site; the monitor writes it at the end of a
//! mission with `run --report DIR`.

pub mod coverage;
mod html;
mod markdown;

use std::path::Path;

use aquachat_runtime::msg::{CoverageGrid, Detection, ImageFormat, MissionSummary, Picture};

use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{Pen, Site};
pub use coverage::CoverageFigures;
use serde::Serialize;

/// Below this share of a net seen, a net with nothing found is not called whole.
pub const SEEN_WHOLE: f64 = 0.9;

/// What a net is found to be.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// Holes in it.
    HolesFound,
    /// No hole, but fouling or vegetation.
    Fouled,
    /// Nothing found, and most of it seen.
    Whole,
    /// Nothing found where it was seen, but much of it was not.
    PartlySeen,
    /// Nothing found, and how much of it was seen is not known (perception did not say).
    SeenUnknown,
    /// Not looked at.
    NotInspected,
}

impl Condition {
    /// In a farmer's words.
    pub fn words(self) -> &'static str {
        match self {
            Condition::HolesFound => "HOLES FOUND",
            Condition::Fouled => "fouled",
            Condition::Whole => "whole",
            Condition::PartlySeen => "nothing found where seen, but not all of it was seen",
            Condition::SeenUnknown => "nothing found; how much of it was seen is not known",
            Condition::NotInspected => "not inspected",
        }
    }
}

/// One pen's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PenCondition {
    /// The pen.
    pub pen: String,
    /// Its condition.
    pub condition: Condition,
    /// Holes found.
    pub holes: usize,
    /// Fouled patches and vegetation found.
    pub fouling: usize,
    /// Share of its net imaged, 0..1, when perception said.
    pub seen: Option<f64>,
}

/// One defect, where a farmer would look for it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Finding {
    /// What.
    pub kind: DefectKind,
    /// The pen.
    pub pen: String,
    /// The face (north, east, south, west) of a round pen; `panel` for a panel.
    pub face: String,
    /// The band (top, middle, bottom third of the net).
    pub band: String,
    /// Depth, m.
    pub depth_m: f64,
    /// Bearing from the pen's centre, degrees (0 north, clockwise); `None` on a panel.
    pub bearing_deg: Option<f64>,
    /// Size, m, when measured.
    pub size_m: Option<f64>,
    /// How sure perception was, 0..1.
    pub confidence: f64,
    /// When it was found, mission seconds.
    pub found_at_s: f64,
    /// Its picture beside the report (`pictures/01-hole.png`), when perception gave one.
    pub picture: Option<String>,
    /// The picture's bytes, written to `picture`.
    #[serde(skip)]
    pub picture_data: Option<Vec<u8>>,
}

/// One action of the mission.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Step {
    /// Its number, from 1.
    pub number: usize,
    /// The action.
    pub action: String,
    /// How it ended.
    pub state: String,
    /// Mission seconds, start and end.
    pub started_s: Option<f64>,
    /// Mission seconds.
    pub finished_s: Option<f64>,
    /// What the task manager said.
    pub note: Option<String>,
}

/// A replan of the mission.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplanStep {
    /// Mission seconds.
    pub at_s: f64,
    /// The new plan.
    pub plan_id: u64,
    /// Why.
    pub reason: String,
}

/// The report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InspectionReport {
    /// The operator's command.
    pub command: Option<String>,
    /// How the mission ended: completed, aborted, failed, rejected.
    pub status: String,
    /// Why, if it did not complete.
    pub reason: Option<String>,
    /// Mission time, s.
    pub mission_time_s: f64,
    /// Each pen's answer.
    pub pens: Vec<PenCondition>,
    /// The defects.
    pub findings: Vec<Finding>,
    /// What the vehicle did.
    pub steps: Vec<Step>,
    /// The plan changed on the way: when (mission seconds) and why.
    pub replans: Vec<ReplanStep>,
    /// Pictures taken.
    pub pictures: u64,
    /// Deepest point, m.
    pub deepest_m: f64,
    /// Closest approach to a net, m.
    pub closest_to_net_m: Option<f64>,
    /// A limit of the site was crossed.
    pub limit_crossed: bool,
    /// The site's deepest allowed depth, m.
    pub max_depth_m: f64,
    /// The site's least distance to a net, m.
    pub min_standoff_m: f64,
    /// How much of the net was seen.
    pub coverage: CoverageFigures,
    /// Each pen's unrolled net: (pen, grid), as perception last reported it.
    #[serde(skip)]
    pub grids: Vec<(Pen, CoverageGrid)>,
    /// The pictures taken on request, beside the report (`pictures/capture-01.png` ...).
    pub picture_files: Vec<String>,
    /// Their images, written to `picture_files`.
    #[serde(skip)]
    pub picture_data: Vec<Picture>,
}

fn wire(value: &impl Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

impl InspectionReport {
    /// The report of `summary` in `site`.
    pub fn new(summary: &MissionSummary, site: &Site) -> Self {
        let start = summary.stamp_s - summary.sim_time_s;
        let findings: Vec<Finding> = (summary.detections.iter().enumerate())
            .map(|(i, d)| finding(i, d, site, start))
            .collect();
        let inspected: Vec<String> = summary
            .plan
            .iter()
            .flat_map(|p| p.actions.iter())
            .filter_map(|a| match a {
                // A region without a pen is the only pen's (or the nearest: not known here).
                aquachat_runtime::plan::Action::Inspect { region, .. } => {
                    region.cage.clone().or_else(|| {
                        (site.world.pens.len() == 1).then(|| site.world.pens[0].id().to_string())
                    })
                }
                _ => None,
            })
            .collect();
        let pens = site
            .world
            .pens
            .iter()
            .map(|pen| {
                let id = pen.id().to_string();
                let holes = findings
                    .iter()
                    .filter(|f| f.pen == id && f.kind == DefectKind::Hole)
                    .count();
                let fouling = findings
                    .iter()
                    .filter(|f| f.pen == id && f.kind != DefectKind::Hole)
                    .count();
                let seen = summary
                    .coverage
                    .iter()
                    .find(|c| c.pen == id)
                    .map(|c| c.fraction);
                let looked = inspected.contains(&id) || seen.is_some_and(|s| s > 0.0);
                let condition = if holes > 0 {
                    Condition::HolesFound
                } else if fouling > 0 {
                    Condition::Fouled
                } else if !looked {
                    Condition::NotInspected
                } else {
                    match seen {
                        None => Condition::SeenUnknown,
                        Some(s) if s >= SEEN_WHOLE => Condition::Whole,
                        Some(_) => Condition::PartlySeen,
                    }
                };
                PenCondition {
                    pen: id,
                    condition,
                    holes,
                    fouling,
                    seen,
                }
            })
            .collect();
        let steps = summary
            .actions
            .iter()
            .map(|a| Step {
                number: a.index + 1,
                action: a.action.clone(),
                state: wire(&a.state),
                started_s: a.started_s.map(|t| t - start),
                finished_s: a.finished_s.map(|t| t - start),
                note: a.note.clone(),
            })
            .collect();
        let replans = (summary.replans.iter())
            .map(|r| ReplanStep {
                at_s: r.stamp_s - start,
                plan_id: r.plan_id,
                reason: r.reason.clone(),
            })
            .collect();
        Self {
            replans,
            command: summary.plan.as_ref().and_then(|p| p.command.clone()),
            status: wire(&summary.status),
            reason: summary.reason.clone(),
            mission_time_s: summary.sim_time_s,
            pens,
            findings,
            steps,
            pictures: summary.captures,
            deepest_m: summary.safety.max_depth_m,
            closest_to_net_m: summary.safety.closest_net_m,
            limit_crossed: summary.safety.limit_crossed,
            max_depth_m: site.limits.max_depth_m,
            min_standoff_m: site.limits.min_standoff_m,
            coverage: CoverageFigures::new(summary, site),
            grids: (summary.coverage.iter())
                .filter_map(|c| Some((site.pen(&c.pen)?.clone(), c.grid.clone()?)))
                .collect(),
            picture_files: Vec::new(),
            picture_data: Vec::new(),
        }
    }

    /// The report with the pictures taken on request (`camera/image` captures).
    pub fn with_pictures(mut self, pictures: &[Picture]) -> Self {
        self.picture_files = (pictures.iter().enumerate())
            .map(|(i, p)| format!("pictures/capture-{:02}.{}", i + 1, p.format.extension()))
            .collect();
        self.picture_data = pictures.to_vec();
        self
    }

    /// Writes `report.json`, `report.md` and `report.html` into `dir` (made if missing); the
    /// HTML inlines the path figures among `figures` (those just drawn: `path_top.svg`,
    /// `path_3d.svg`), never an older run's left in `dir`.
    pub fn write(&self, dir: &Path, figures: &[std::path::PathBuf]) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        for f in &self.findings {
            if let (Some(file), Some(data)) = (&f.picture, &f.picture_data) {
                let path = dir.join(file);
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                std::fs::write(path, data)?;
            }
        }
        for (file, picture) in self.picture_files.iter().zip(&self.picture_data) {
            let path = dir.join(file);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent)?;
            }
            std::fs::write(path, &picture.data)?;
        }
        let json = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        std::fs::write(dir.join("report.json"), json)?;
        std::fs::write(dir.join("report.md"), markdown::render(self))?;
        let drawn = |name: &str| {
            figures
                .iter()
                .any(|f| f.file_name().is_some_and(|n| n == name))
        };
        let figures: Vec<(String, String)> = ["path_top.svg", "path_3d.svg"]
            .iter()
            .filter(|f| drawn(f))
            .filter_map(|f| Some((f.to_string(), std::fs::read_to_string(dir.join(f)).ok()?)))
            .collect();
        std::fs::write(dir.join("report.html"), html::render(self, &figures))
    }
}

/// The file, relative to the report, of the picture of the `index`-th detection (from 0), a
/// `kind`, encoded as `format`.
pub fn picture_file(index: usize, kind: DefectKind, format: ImageFormat) -> String {
    format!("pictures/{:02}-{kind}.{}", index + 1, format.extension())
}

/// Where on its pen the `index`-th detection lies, in a farmer's words.
fn finding(index: usize, d: &Detection, site: &Site, start_s: f64) -> Finding {
    let pen = site.pen(&d.pen);
    let depth = d.position.z;
    let band = pen
        .map(|p| coverage::band_of(p, depth))
        .unwrap_or("")
        .to_string();
    let (face, bearing_deg) = match pen {
        Some(Pen::Cylinder { center, .. }) => {
            let b = (d.position.y - center.y).atan2(d.position.x - center.x);
            (
                coverage::face_of(b).to_string(),
                Some(b.to_degrees().rem_euclid(360.0)),
            )
        }
        Some(Pen::Panel { .. }) => ("panel".to_string(), None),
        None => (String::new(), None),
    };
    Finding {
        kind: d.defect,
        pen: d.pen.clone(),
        face,
        band,
        depth_m: depth,
        bearing_deg,
        size_m: d.size_m,
        confidence: d.confidence,
        found_at_s: d.stamp_s - start_s,
        picture: (d.picture.as_ref()).map(|p| picture_file(index, d.defect, p.format)),
        picture_data: d.picture.as_ref().map(|p| p.data.clone()),
    }
}

/// The safety figures against the site's limits, in words: "deepest 4.18 m (the site
/// allows 20.0 m), closest to a net 0.99 m (the site asks at least 0.50 m)".
pub(crate) fn safety_words(r: &InspectionReport) -> String {
    let mut s = format!(
        "deepest {:.2} m (the site allows {:.1} m)",
        r.deepest_m, r.max_depth_m
    );
    if let Some(c) = r.closest_to_net_m {
        s.push_str(&format!(
            ", closest to a net {c:.2} m (the site asks at least {:.2} m)",
            r.min_standoff_m
        ));
    }
    s
}

/// `s` with its first letter a capital.
pub(crate) fn capitalised(s: &str) -> String {
    let mut chars = s.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

/// A duration as a pilot says it: "2 min 21 s".
pub(crate) fn duration(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    match (s / 3600, (s % 3600) / 60, s % 60) {
        (0, 0, sec) => format!("{sec} s"),
        (0, min, sec) => format!("{min} min {sec} s"),
        (h, min, _) => format!("{h} h {min} min"),
    }
}

/// A size as a farmer says it: "40 cm", "1.2 m".
pub(crate) fn size(m: f64) -> String {
    if m < 1.0 {
        format!("{:.0} cm", m * 100.0)
    } else {
        format!("{m:.1} m")
    }
}

/// Where, in words: "east face, middle band, 2.6 m deep (bearing 100 deg)".
pub(crate) fn place(f: &Finding) -> String {
    let mut s = String::new();
    if !f.face.is_empty() {
        s.push_str(&f.face);
        s.push_str(if f.face == "panel" { ", " } else { " face, " });
    }
    if !f.band.is_empty() {
        s.push_str(&f.band);
        s.push_str(" band, ");
    }
    s.push_str(&format!("{:.1} m deep", f.depth_m));
    if let Some(b) = f.bearing_deg {
        s.push_str(&format!(" (bearing {b:.0} deg)"));
    }
    s
}

#[cfg(test)]
mod tests;
