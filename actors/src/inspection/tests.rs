use aquachat_runtime::msg::{
    Coverage, Detection, MissionSummary, Position, Safety, SummaryStatus, Tracking,
};
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{Limits, Site};

use super::*;
use crate::perception::fixtures::{cage, world};

fn summary(detections: Vec<Detection>, seen: f64) -> MissionSummary {
    MissionSummary {
        stamp_s: 200.0,
        status: SummaryStatus::Completed,
        plan: None,
        reason: None,
        actions: vec![],
        sim_time_s: 150.0,
        tracking: Tracking::default(),
        captures: 3,
        detections,
        safety: Safety {
            closest_net_m: Some(1.2),
            max_depth_m: 4.1,
            ..Safety::default()
        },
        coverage: vec![Coverage {
            stamp_s: 200.0,
            pen: "cage-1".into(),
            fraction: seen,
            grid: None,
        }],
        replans: vec![],
    }
}

fn site() -> Site {
    Site {
        world: world(vec![cage()], vec![]),
        limits: Limits {
            max_depth_m: 20.0,
            min_standoff_m: 0.5,
            max_standoff_m: 10.0,
            max_speed_m_s: 1.0,
            max_hold_s: 600.0,
            geofence: None,
        },
        vehicle: Default::default(),
    }
}

fn hole_east() -> Detection {
    // The paper's cage: 5 m across at the origin; east of it, 2.6 m deep.
    Detection {
        stamp_s: 120.0,
        defect: DefectKind::Hole,
        position: Position::new(-0.43, 2.46, 2.6),
        pen: "cage-1".into(),
        confidence: 0.8,
        size_m: Some(0.4),
        picture: None,
    }
}

#[test]
fn a_hole_makes_the_answer_and_says_where_it_is_in_a_farmers_words() {
    let r = InspectionReport::new(&summary(vec![hole_east()], 0.95), &site());
    assert_eq!(r.pens[0].condition, Condition::HolesFound);
    let f = &r.findings[0];
    assert_eq!((f.face.as_str(), f.band.as_str()), ("east", "middle"));
    assert!((f.bearing_deg.expect("round pen") - 100.0).abs() < 1.0);
    assert!((f.found_at_s - 70.0).abs() < 1e-9, "mission seconds");
    let md = markdown::render(&r);
    assert!(
        md.contains("**cage-1**: HOLES FOUND: 1 hole, 95% of the net seen"),
        "{md}"
    );
    assert!(md.contains("| 1 | hole | cage-1 | east face, middle band, 2.6 m deep (bearing 100 deg) | 40 cm | 80% | 1 min 10 s |  |"), "{md}");
    assert!(
        md.contains("Deepest 4.10 m (the site allows 20.0 m), closest to a net 1.20 m (the site asks at least 0.50 m); no limit of the site crossed."),
        "{md}"
    );
}

#[test]
fn a_net_with_nothing_found_is_whole_only_when_most_of_it_was_seen() {
    let seen = InspectionReport::new(&summary(vec![], 0.95), &site());
    assert_eq!(seen.pens[0].condition, Condition::Whole);
    let half = InspectionReport::new(&summary(vec![], 0.5), &site());
    assert_eq!(half.pens[0].condition, Condition::PartlySeen);
}

#[test]
fn the_html_is_one_file_with_its_figures_inside() {
    let r = InspectionReport::new(&summary(vec![hole_east()], 0.95), &site());
    let svg = "<?xml version=\"1.0\"?><svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>"
        .to_string();
    let html = html::render(&r, &[("path_top.svg".into(), svg)]);
    assert!(html.starts_with("<!DOCTYPE html>") && html.ends_with("</html>"));
    assert!(
        html.contains("<figure><svg xmlns"),
        "the declaration is dropped"
    );
    assert!(!html.contains(" src="), "nothing to fetch");
    assert!(html.contains("class=\"pen bad\""));
}

#[test]
fn the_report_is_written_as_json_markdown_and_html() {
    let dir = std::env::temp_dir().join(format!("aquachat-inspection-{}", std::process::id()));
    let r = InspectionReport::new(&summary(vec![hole_east()], 0.95), &site());
    r.write(&dir, &[]).expect("written");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).expect("json"))
            .expect("valid");
    assert_eq!(json["pens"][0]["condition"], "holes_found");
    assert!(dir.join("report.md").exists() && dir.join("report.html").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The paper's cage's grid (10 degrees by 0.5 m) with the cells between bearings `from` and
/// `to` degrees seen, at every depth.
fn grid_seen_between(from: f64, to: f64) -> CoverageGrid {
    let (columns, rows) = (36u32, 10u32);
    let seen = (0..columns)
        .flat_map(|c| {
            let bearing = (f64::from(c) + 0.5) * 10.0;
            (0..rows).map(move |_| (from..to).contains(&bearing))
        })
        .collect();
    CoverageGrid {
        columns,
        rows,
        seen,
    }
}

#[test]
fn coverage_says_how_much_of_what_was_asked_was_seen_and_of_each_face_and_band() {
    use aquachat_runtime::plan::{Action, Band, Detail, Face, Part, Pattern, Plan, Region};
    let mut s = summary(vec![], 0.25);
    s.coverage[0].grid = Some(grid_seen_between(45.0, 135.0));
    let inspect = |face, band| Action::Inspect {
        region: Region {
            cage: None,
            face,
            band,
            part: Part::All,
        },
        pattern: Pattern::Auto,
        standoff_m: 2.0,
        detail: Detail::Normal,
        capture_every_m: None,
    };
    let plan = |actions| Plan {
        id: 1,
        actions,
        ..Plan::default()
    };
    s.plan = Some(plan(vec![inspect(Face::East, Band::All)]));
    let c = CoverageFigures::new(&s, &site());
    assert_eq!(c.requested, Some(1.0), "all of the east face");
    let region = |face: &str, band: &str| {
        c.pens[0]
            .regions
            .iter()
            .find(|r| r.face == face && r.band == band)
            .map(|r| r.fraction)
    };
    assert_eq!(region("east", "top"), Some(1.0));
    assert_eq!(region("east", "bottom"), Some(1.0));
    assert_eq!(region("west", "middle"), Some(0.0));
    assert_eq!(c.pens[0].regions.len(), 12);
    // Asked for the east face and the north face's top band: 90 cells and 27, 90 seen.
    s.plan = Some(plan(vec![
        inspect(Face::East, Band::All),
        inspect(Face::North, Band::Top),
    ]));
    let both = CoverageFigures::new(&s, &site())
        .requested
        .expect("a figure");
    assert!((both - 90.0 / 117.0).abs() < 1e-9, "{both}");
    // Nothing asked: no figure.
    s.plan = None;
    assert_eq!(CoverageFigures::new(&s, &site()).requested, None);
}

#[test]
fn the_unrolled_net_shows_what_was_seen_and_where_the_defects_are() {
    let mut s = summary(vec![hole_east()], 0.25);
    s.coverage[0].grid = Some(grid_seen_between(45.0, 135.0));
    let r = InspectionReport::new(&s, &site());
    let (pen, grid) = &r.grids[0];
    let text = coverage::net_text(grid);
    assert_eq!(text.lines().count(), 10);
    assert!(
        text.lines()
            .all(|l| l == format!("{}{}{}", ".".repeat(4), "#".repeat(9), ".".repeat(23))),
        "{text}"
    );
    let numbered: Vec<(usize, &Finding)> = r.findings.iter().enumerate().collect();
    let svg = coverage::net_map(pen, grid, &numbered);
    assert_eq!(svg.matches("fill=\"#4a9\"").count(), 90, "the seen cells");
    assert_eq!(svg.matches("<circle").count(), 1, "the hole");
    let html = html::render(&r, &[]);
    assert!(html.contains("the net unrolled"), "{html}");
}
