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
        }],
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
    assert!(md.contains("| 1 | hole | cage-1 | east face, middle band, 2.6 m deep (bearing 100 deg) | 40 cm | 80% | 1 min 10 s |"), "{md}");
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
