//! The camera and the detectors together: frames rendered of a pen with and without defects,
//! read back by the detectors, which know nothing of the scene.

use std::f64::consts::PI;

use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{NetDefect, World};
use nalgebra::Vector3;

use crate::fixtures::measuring_cage;
use crate::locate::locate;
use crate::{CameraPose, CameraSpec, DetectConfig, Optics, Renderer, Scene, detect};

/// A pen 12 m across, 8 m deep, at the origin, with `defects` on it.
fn defect(kind: DefectKind, bearing_deg: f64, depth_m: f64, size_m: f64) -> NetDefect {
    NetDefect {
        pen: "cage-1".into(),
        kind,
        bearing_deg,
        depth_m,
        size_m,
    }
}

/// `standoff` m off the net at `bearing_deg`, at 3 m depth, facing the pen's axis.
fn looking_at(bearing_deg: f64, standoff: f64) -> CameraPose {
    let b = bearing_deg.to_radians();
    let r = 6.0 + standoff;
    CameraPose::level(Vector3::new(r * b.cos(), r * b.sin(), 3.0), b + PI)
}

fn frame_of(w: &World, pose: &CameraPose, visibility_m: f64) -> (Renderer, crate::GrayImage) {
    let r = Renderer::new(
        Scene::of(w),
        w.net,
        CameraSpec::default(),
        Optics::default(),
    );
    let img = r.render(pose, visibility_m, 7);
    (r, img)
}

#[test]
fn a_clean_net_shows_no_defect() {
    let w = measuring_cage(vec![]);
    for (standoff, visibility) in [
        (1.0, 1.5),
        (1.0, 3.0),
        (1.0, 8.0),
        (1.5, 3.0),
        (1.5, 8.0),
        (2.0, 8.0),
    ] {
        let (_, img) = frame_of(&w, &looking_at(30.0, standoff), visibility);
        let found = detect(&img, &DetectConfig::default());
        assert!(
            found.is_empty(),
            "{standoff} m off, {visibility} m visibility: {found:?}"
        );
    }
}

#[test]
fn a_frame_that_does_not_resolve_the_mesh_is_not_judged() {
    // From 3 m a 60 mm mesh is under 4 px at 320 x 240: a cut twine cannot be told from one
    // the frame lost, so nothing is claimed, the hole included.
    let w = measuring_cage(vec![defect(DefectKind::Hole, 30.0, 3.0, 0.3)]);
    for visibility in [1.5, 3.0, 8.0] {
        let (_, img) = frame_of(&w, &looking_at(30.0, 3.0), visibility);
        assert_eq!(
            detect(&img, &DetectConfig::default()),
            vec![],
            "{visibility} m"
        );
    }
}

#[test]
fn a_hole_is_found_where_it_is_and_as_large_as_it_is() {
    for (size, standoff) in [(0.1, 1.0), (0.2, 1.5), (0.5, 1.5), (0.15, 2.0)] {
        let w = measuring_cage(vec![defect(DefectKind::Hole, 30.0, 3.0, size)]);
        let pose = looking_at(30.0, standoff);
        let (r, img) = frame_of(&w, &pose, 8.0);
        let found = detect(&img, &DetectConfig::default());
        assert_eq!(
            found.len(),
            1,
            "a {size} m hole from {standoff} m: {found:?}"
        );
        assert_eq!(found[0].kind, DefectKind::Hole);
        let at = locate(&found[0], &pose, r.intrinsics(), r.scene()).expect("on the net");
        let truth = 30f64.to_radians() * 6.0;
        assert!(
            (at.s_m - truth).abs() < 0.1 && (at.z_m - 3.0).abs() < 0.1,
            "{at:?}"
        );
        assert!(
            at.size_m > 0.5 * size && at.size_m < 2.0 * size + 0.1,
            "a {size} m hole measured {} m",
            at.size_m
        );
    }
}

#[test]
fn fouling_is_told_from_a_hole() {
    let w = measuring_cage(vec![defect(DefectKind::Biofouling, 30.0, 3.0, 0.6)]);
    for standoff in [1.5, 2.0] {
        let (_, img) = frame_of(&w, &looking_at(30.0, standoff), 8.0);
        let found = detect(&img, &DetectConfig::default());
        assert!(!found.is_empty(), "biofouling from {standoff} m");
        assert!(
            found.iter().all(|d| d.kind == DefectKind::Biofouling),
            "from {standoff} m: {found:?}"
        );
    }
}

#[test]
fn vegetation_is_never_taken_for_a_hole() {
    // The blades are found at some distances only (see `cargo bench --bench vision`); what
    // is found is never a hole.
    let w = measuring_cage(vec![defect(DefectKind::Vegetation, 30.0, 3.0, 0.6)]);
    for standoff in [1.0, 1.5, 2.0] {
        let (_, img) = frame_of(&w, &looking_at(30.0, standoff), 8.0);
        let found = detect(&img, &DetectConfig::default());
        assert!(
            found.iter().all(|d| d.kind != DefectKind::Hole),
            "from {standoff} m: {found:?}"
        );
    }
}
