//! `report.html`: the report in one self-contained file (no script, no outside file: the
//! figures and pictures are inlined), to open in any browser or attach to a mail.

use std::fmt::Write as _;

use super::{
    Condition, Finding, InspectionReport, capitalised, coverage, duration, place, safety_words,
    size,
};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

const STYLE: &str = "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;color:#123}\
h1{font-size:1.6em}table{border-collapse:collapse;width:100%}td,th{border:1px solid #bcd;padding:.3em .5em;text-align:left}\
.pen{margin:.4em 0;padding:.5em;border-radius:.3em}.bad{background:#fdd}.warn{background:#ffe9c7}.good{background:#dfd}.none{background:#eee}\
.bar{background:#ddd;height:.6em;border-radius:.3em;overflow:hidden;max-width:20em}.bar div{background:#3a7;height:100%}\
figure{margin:1em 0}figure svg{max-width:100%;height:auto}\
img.defect{width:8em;image-rendering:pixelated;display:block}\
.pictures{display:flex;flex-wrap:wrap;gap:.5em}.pictures figure{margin:0}img.taken{width:320px;max-width:100%}";

/// How much was seen: of what was asked, per face and band, and each pen's net unrolled.
fn coverage_section(h: &mut String, r: &InspectionReport) {
    let c = &r.coverage;
    if c.requested.is_none() && r.grids.is_empty() {
        return;
    }
    let _ = write!(h, "<h2>What the camera saw</h2>");
    if let Some(f) = c.requested {
        let _ = write!(
            h,
            "<p>{:.0}% of the net you asked to inspect was seen.</p>",
            f * 100.0
        );
    }
    for (pen, grid) in &r.grids {
        // Numbered as in the table of all pens' defects.
        let on_pen: Vec<(usize, &Finding)> = (r.findings.iter().enumerate())
            .filter(|(_, f)| f.pen == pen.id())
            .collect();
        let _ = write!(
            h,
            "<figure>{}<figcaption>{}: the net unrolled (bearing from north across, depth down); green seen, grey not; defects numbered as below</figcaption></figure>",
            coverage::net_map(pen, grid, &on_pen),
            escape(pen.id())
        );
    }
    let rows: Vec<_> = (c.pens.iter())
        .flat_map(|p| p.regions.iter().map(move |g| (p, g)))
        .collect();
    if !rows.is_empty() {
        let _ = write!(
            h,
            "<table><tr><th>pen</th><th>face</th><th>band</th><th>seen</th></tr>"
        );
        for (p, g) in rows {
            let _ = write!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.0}%</td></tr>",
                escape(&p.pen),
                escape(&g.face),
                escape(&g.band),
                g.fraction * 100.0
            );
        }
        let _ = write!(h, "</table>");
    }
}

/// The most pictures taken on request shown in the page; the rest are only beside it.
const PICTURES_SHOWN: usize = 24;

/// The pictures taken on request, inlined.
fn pictures_section(h: &mut String, r: &InspectionReport) {
    if r.picture_files.is_empty() {
        return;
    }
    let _ = write!(h, "<h2>Pictures taken</h2><div class=\"pictures\">");
    for (file, picture) in (r.picture_files.iter().zip(&r.picture_data)).take(PICTURES_SHOWN) {
        let _ = write!(
            h,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            inline(file, &picture.data, "taken"),
            escape(file)
        );
    }
    let _ = write!(h, "</div>");
    if r.picture_files.len() > PICTURES_SHOWN {
        let _ = write!(
            h,
            "<p>And {} more beside this report, in <code>pictures/</code>.</p>",
            r.picture_files.len() - PICTURES_SHOWN
        );
    }
}

/// An image file's bytes as an `<img>` of the page.
fn inline(file: &str, data: &[u8], class: &str) -> String {
    use base64::Engine;
    let mime = if file.ends_with(".jpg") {
        "image/jpeg"
    } else {
        "image/png"
    };
    format!(
        "<img class=\"{class}\" alt=\"{}\" src=\"data:{mime};base64,{}\">",
        escape(file),
        base64::engine::general_purpose::STANDARD.encode(data)
    )
}

/// A finding's picture inlined, or nothing.
fn picture(f: &Finding) -> String {
    match (&f.picture, &f.picture_data) {
        (Some(file), Some(data)) => inline(file, data, "defect"),
        _ => String::new(),
    }
}

/// The HTML of `r`, with `figures` (file name, SVG text) inlined.
pub fn render(r: &InspectionReport, figures: &[(String, String)]) -> String {
    let mut h = String::new();
    // Writing to a String cannot fail; the results are ignored for that reason only.
    let _ = write!(
        h,
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Net inspection</title><style>{STYLE}</style></head><body>"
    );
    let _ = write!(h, "<h1>Net inspection</h1>");
    if let Some(c) = &r.command {
        let _ = write!(h, "<p>Asked: &ldquo;{}&rdquo;</p>", escape(c));
    }
    let _ = write!(
        h,
        "<p>Mission {} in {}{}.</p>",
        escape(&r.status),
        duration(r.mission_time_s),
        r.reason
            .as_deref()
            .map(|w| format!(": {}", escape(w)))
            .unwrap_or_default()
    );
    let _ = write!(h, "<h2>The nets</h2>");
    for p in &r.pens {
        let class = match p.condition {
            Condition::HolesFound => "bad",
            Condition::Fouled | Condition::PartlySeen | Condition::SeenUnknown => "warn",
            Condition::Whole => "good",
            Condition::NotInspected => "none",
        };
        let _ = write!(
            h,
            "<div class=\"pen {class}\"><b>{}</b>: {} ({} holes, {} fouled patches)",
            escape(&p.pen),
            p.condition.words(),
            p.holes,
            p.fouling
        );
        if let Some(s) = p.seen {
            let _ = write!(
                h,
                "<div>{:.0}% of the net seen</div><div class=\"bar\"><div style=\"width:{:.0}%\"></div></div>",
                s * 100.0,
                (s * 100.0).clamp(0.0, 100.0)
            );
        }
        let _ = write!(h, "</div>");
    }
    coverage_section(&mut h, r);
    let _ = write!(h, "<h2>Defects</h2>");
    if r.findings.is_empty() {
        let _ = write!(h, "<p>None found.</p>");
    } else {
        let _ = write!(
            h,
            "<table><tr><th>#</th><th>what</th><th>pen</th><th>where</th><th>size</th><th>sure</th><th>found at</th><th>picture</th></tr>"
        );
        for (i, f) in r.findings.iter().enumerate() {
            let _ = write!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.0}%</td><td>{}</td><td>{}</td></tr>",
                i + 1,
                f.kind,
                escape(&f.pen),
                escape(&place(f)),
                f.size_m.map(size).unwrap_or_else(|| "?".into()),
                f.confidence * 100.0,
                duration(f.found_at_s),
                picture(f)
            );
        }
        let _ = write!(h, "</table>");
    }
    let _ = write!(h, "<h2>What the vehicle did</h2><ol>");
    for s in &r.steps {
        let when = match (s.started_s, s.finished_s) {
            (Some(a), Some(b)) => format!(" ({} to {})", duration(a), duration(b)),
            _ => String::new(),
        };
        let note = s
            .note
            .as_deref()
            .map(|n| format!(": {}", escape(n)))
            .unwrap_or_default();
        let _ = write!(
            h,
            "<li>{} {}{when}{note}</li>",
            escape(&s.action),
            escape(&s.state)
        );
    }
    let _ = write!(h, "</ol>");
    if !r.replans.is_empty() {
        let _ = write!(h, "<p>The plan changed on the way:</p><ul>");
        for p in &r.replans {
            let _ = write!(
                h,
                "<li>at {} (plan {}): {}</li>",
                duration(p.at_s),
                p.plan_id,
                escape(&p.reason)
            );
        }
        let _ = write!(h, "</ul>");
    }
    let _ = write!(
        h,
        "<h2>Safety</h2><p>{}; {}. Pictures taken: {}.</p>",
        capitalised(&safety_words(r)),
        if r.limit_crossed {
            "<b>a limit of the site was crossed</b>"
        } else {
            "no limit of the site crossed"
        },
        r.pictures
    );
    pictures_section(&mut h, r);
    if !figures.is_empty() {
        let _ = write!(h, "<h2>The vehicle's path</h2>");
        for (name, svg) in figures {
            // The figure's own XML declaration has no place inside HTML.
            let body = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
            let _ = write!(
                h,
                "<figure>{body}<figcaption>{}</figcaption></figure>",
                escape(name)
            );
        }
    }
    let _ = write!(h, "</body></html>");
    h
}
