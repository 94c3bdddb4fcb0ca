//! Whole-report tests: every file written, well formed and labelled, on good and bad traces.

use std::f64::consts::{PI, TAU};
use std::path::{Path, PathBuf};

use aquachat_runtime::msg::{Attitude, NavState, Pose, Position, wrap_angle};

use super::errors::{BAND_NAME, EX_NAME, EY_NAME, EZ_NAME, NORM_NAME, YAW_NAME};
use super::path::PEN_NAME;
use super::timeseries::{NAV_NAME, ON_PATH_NAME, REFERENCE_NAME, TRUTH_NAME};
use super::{MissionTrace, PenOutline, ReportError, TraceSample, write_figures};

const FILES: [&str; 7] = [
    "path_3d.svg",
    "path_top.svg",
    "position.svg",
    "attitude.svg",
    "errors.svg",
    "errors_normalised.svg",
    "summary.txt",
];

/// A fresh folder for one test, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("aquachat-report-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        Scratch(dir)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn nav_state(t_s: f64, position: Position, attitude: Attitude) -> NavState {
    NavState {
        stamp_s: t_s,
        position,
        attitude,
        ..NavState::default()
    }
}

/// Two turns of a helix of radius 5.5 m around (0, 0) from 1.7 m to 3.3 m deep, facing the
/// pen's centre, at 10 Hz; the truth off the reference by a few centimetres and degrees,
/// the estimate off the truth by less. The first tenth is the transit, off the path.
fn helix_trace() -> MissionTrace {
    const SAMPLES: usize = 1000;
    let samples = (0..SAMPLES)
        .map(|i| {
            let t_s = i as f64 * 0.1;
            let progress = i as f64 / (SAMPLES - 1) as f64;
            let angle = 2.0 * TAU * progress;
            let reference = Pose {
                position: Position::new(5.5 * angle.cos(), 5.5 * angle.sin(), 1.7 + 1.6 * progress),
                yaw: wrap_angle(angle + PI),
            };
            let wobble = |freq: f64, amp: f64| amp * (freq * t_s).sin();
            let truth_position = Position::new(
                reference.position.x + wobble(0.31, 0.06),
                reference.position.y + wobble(0.23, 0.05),
                reference.position.z + wobble(0.53, 0.03),
            );
            let truth_attitude = Attitude {
                roll: wobble(0.7, 0.02),
                pitch: wobble(0.45, 0.03),
                yaw: wrap_angle(reference.yaw + wobble(0.2, 0.04)),
            };
            let nav_position = Position::new(
                truth_position.x + wobble(1.1, 0.02),
                truth_position.y + wobble(0.9, 0.02),
                truth_position.z + wobble(1.3, 0.01),
            );
            let nav_attitude = Attitude {
                yaw: wrap_angle(truth_attitude.yaw + wobble(0.8, 0.01)),
                ..truth_attitude
            };
            TraceSample {
                t_s,
                reference,
                on_path: i >= SAMPLES / 10,
                truth: nav_state(t_s, truth_position, truth_attitude),
                nav: nav_state(t_s, nav_position, nav_attitude),
                action: Some(usize::from(i >= SAMPLES / 10)),
            }
        })
        .collect();
    MissionTrace {
        samples,
        title: "aquachat run \"inspect pen A in a helix\" --sim".to_string(),
        pens: vec![PenOutline {
            id: "A".to_string(),
            center: (0.0, 0.0),
            radius_m: 5.0,
            top_z: 0.0,
            bottom_z: 4.0,
        }],
    }
}

fn read(dir: &Path, file: &str) -> String {
    std::fs::read_to_string(dir.join(file)).unwrap_or_else(|e| panic!("{file} not readable: {e}"))
}

/// Well formed enough for a viewer: one root element, and every element that opens text
/// closes it.
fn assert_svg(file: &str, svg: &str) {
    assert!(svg.starts_with("<svg"), "{file} does not start with <svg");
    assert!(
        svg.trim_end().ends_with("</svg>"),
        "{file} does not end with </svg>"
    );
    assert_eq!(svg.matches("<svg").count(), 1, "{file} has nested <svg>");
    assert_eq!(
        svg.matches("<text").count(),
        svg.matches("</text>").count(),
        "{file} has unclosed <text>"
    );
    assert!(!svg.contains("NaN"), "{file} has a NaN coordinate");
}

fn assert_texts(file: &str, svg: &str, texts: &[&str]) {
    for text in texts {
        let escaped = text
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        assert!(svg.contains(&escaped), "{file} lacks the text {text:?}");
    }
}

fn write_all(name: &str, trace: &MissionTrace) -> Scratch {
    let scratch = Scratch::new(name);
    let written = match write_figures(trace, &scratch.0) {
        Ok(written) => written,
        Err(e) => panic!("{name}: {e}"),
    };
    let expected: Vec<PathBuf> = FILES.iter().map(|f| scratch.0.join(f)).collect();
    assert_eq!(written, expected);
    for file in &FILES[..6] {
        assert_svg(file, &read(&scratch.0, file));
    }
    scratch
}

#[test]
fn helix_writes_every_figure_with_its_labels_and_legend() {
    let scratch = write_all("helix", &helix_trace());
    let dir = &scratch.0;
    let paths = [REFERENCE_NAME, TRUTH_NAME, NAV_NAME, PEN_NAME];
    assert_texts(
        "path_3d.svg",
        &read(dir, "path_3d.svg"),
        &[
            &paths[..],
            &["east y (m)", "north x (m)", "depth z (m)", "start"],
        ]
        .concat(),
    );
    assert_texts(
        "path_top.svg",
        &read(dir, "path_top.svg"),
        &[&paths[..], &["east y (m)", "north x (m)", "net pen A"]].concat(),
    );
    let over_time = [
        REFERENCE_NAME,
        TRUTH_NAME,
        NAV_NAME,
        ON_PATH_NAME,
        "time (s)",
    ];
    let position = ["north x (m)", "east y (m)", "depth z (m)"];
    assert_texts(
        "position.svg",
        &read(dir, "position.svg"),
        &[&over_time[..], &position].concat(),
    );
    let attitude = ["roll (deg)", "pitch (deg)", "yaw, unwrapped (deg)"];
    assert_texts(
        "attitude.svg",
        &read(dir, "attitude.svg"),
        &[&over_time[..], &attitude].concat(),
    );
    let errors = [
        EX_NAME,
        EY_NAME,
        EZ_NAME,
        NORM_NAME,
        YAW_NAME,
        ON_PATH_NAME,
        "time (s)",
    ];
    let errors_svg = read(dir, "errors.svg");
    assert_texts(
        "errors.svg",
        &errors_svg,
        &[
            &errors[..],
            &["position error (m)", "|e| 3-D (m)", "yaw error (deg)"],
        ]
        .concat(),
    );
    let normalised = read(dir, "errors_normalised.svg");
    assert_texts(
        "errors_normalised.svg",
        &normalised,
        &[
            &errors[..],
            &[BAND_NAME, "error / scale (-)", "on-path RMS of |e|"],
        ]
        .concat(),
    );

    let summary = read(dir, "summary.txt");
    for file in &FILES[..6] {
        assert!(
            summary.lines().any(|l| l.starts_with(&format!("{file}: "))),
            "summary lacks {file}"
        );
    }
    assert!(
        summary.contains("on-path 3-D position error |e|: RMS 0.0"),
        "summary: {summary}"
    );
}

#[test]
fn depth_ticks_show_depth_not_its_negation() {
    // Far from the origin, so that every negative tick would be a negated depth.
    let mut trace = helix_trace();
    for sample in &mut trace.samples {
        for position in [
            &mut sample.reference.position,
            &mut sample.truth.position,
            &mut sample.nav.position,
        ] {
            position.x += 100.0;
            position.y += 100.0;
        }
    }
    let scratch = write_all("depth-ticks", &trace);
    let position = read(&scratch.0, "position.svg");
    // plotters writes the content of a text on a line of its own.
    assert!(!position.contains(">\n-"), "a tick is negative");
    let tick = |d: &&str| position.contains(&format!(">\n{d}\n</text>"));
    assert!(["2", "2.0", "3", "3.0"].iter().any(tick), "no depth tick");
}

#[test]
fn empty_trace_writes_every_figure_saying_no_data() {
    let scratch = write_all("empty", &MissionTrace::default());
    for file in &FILES[..6] {
        assert_texts(file, &read(&scratch.0, file), &["no data"]);
    }
    assert!(read(&scratch.0, "summary.txt").contains("no on-path samples"));
}

#[test]
fn one_sample_trace_writes_every_figure() {
    let mut trace = helix_trace();
    trace.samples.truncate(1);
    trace.pens.clear();
    write_all("one-sample", &trace);
}

#[test]
fn nan_infinite_and_huge_values_leave_gaps_not_panics() {
    let mut trace = helix_trace();
    trace.samples[10].truth.position.x = f64::NAN;
    trace.samples[200].t_s = f64::NAN;
    trace.samples[300].reference.yaw = f64::INFINITY;
    trace.samples[400].nav.position.z = 1e300;
    trace.samples[500].truth.attitude.roll = f64::NEG_INFINITY;
    trace.pens[0].radius_m = f64::NAN;
    write_all("nan", &trace);
}

#[test]
fn all_nan_trace_writes_every_figure() {
    let mut trace = helix_trace();
    for sample in &mut trace.samples {
        sample.t_s = f64::NAN;
        sample.truth.position.z = f64::NAN;
    }
    write_all("all-nan", &trace);
}

#[test]
fn station_keeping_constant_series_gets_padded_axes() {
    let mut trace = helix_trace();
    let still = trace.samples[0].clone();
    for (i, sample) in trace.samples.iter_mut().enumerate() {
        *sample = TraceSample {
            t_s: i as f64 * 0.1,
            ..still.clone()
        };
        sample.truth = sample.nav;
        sample.truth.position = sample.reference.position;
        sample.truth.attitude.yaw = sample.reference.yaw;
        sample.on_path = true;
    }
    let scratch = write_all("constant", &trace);
    assert_texts(
        "errors_normalised.svg",
        &read(&scratch.0, "errors_normalised.svg"),
        &["fallback"],
    );
}

#[test]
fn unwritable_folder_is_an_io_error_naming_it() {
    let scratch = Scratch::new("blocked");
    if let Err(e) = std::fs::write(&scratch.0, "a file where the folder should be") {
        panic!("cannot set up: {e}");
    }
    let target = scratch.0.join("report");
    match write_figures(&helix_trace(), &target) {
        Err(error @ ReportError::Io { .. }) => {
            assert!(error.to_string().contains("report"), "{error}")
        }
        other => panic!("expected an io error, got {other:?}"),
    }
    let _ = std::fs::remove_file(&scratch.0);
}
