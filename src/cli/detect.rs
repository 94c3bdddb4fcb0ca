//! `aquachat detect <image>... [--json]`: the pixel detectors on image files.

use std::path::PathBuf;

use aquachat_vision::{DetectConfig, GrayImage, judge};
use serde_json::json;

use super::EXIT_CONFIG;

pub fn run(images: &[PathBuf], json_out: bool) -> u8 {
    let cfg = DetectConfig::default();
    let mut failed = false;
    for path in images {
        let img = match GrayImage::load(path) {
            Ok(img) => img,
            Err(e) => {
                // The others are still read: one bad file loses nothing else.
                eprintln!("error: {e}");
                failed = true;
                continue;
            }
        };
        let judged = judge(&img, &cfg);
        let found = judged.clone().unwrap_or_default();
        if json_out {
            println!(
                "{}",
                json!({"image": path, "judged": judged.is_some(), "detections": found})
            );
            continue;
        }
        match &judged {
            None => println!(
                "{}: not judged: the net's mesh is not clear enough in it (too far, too murky, or no net)",
                path.display()
            ),
            Some(found) if found.is_empty() => println!("{}: nothing found", path.display()),
            Some(_) => {}
        }
        for d in &found {
            let [x, y, w, h] = d.bbox;
            println!(
                "{}: {} at x {x}, y {y} ({w} x {h} px), confidence {:.2}",
                path.display(),
                d.kind,
                d.confidence
            );
        }
    }
    if failed { EXIT_CONFIG } else { 0 }
}
