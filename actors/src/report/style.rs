//! The look every figure shares: canvas, colours, line kinds, the header with its legend,
//! and writing the SVG file.

use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::ReportError;

/// Canvas of every figure, px.
pub(super) const CANVAS: (u32, u32) = (1000, 700);

/// The drawing surface the figures are drawn on.
pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// What plotters returns; its error wraps the SVG backend's `std::io::Error`.
pub(super) type DrawResult<T = ()> = Result<T, DrawingAreaErrorKind<std::io::Error>>;

pub(super) const FONT: &str = "sans-serif";
/// Font sizes as plotters takes them; the SVG gets these divided by 1.24.
pub(super) const TITLE_SIZE: f64 = 26.0;
pub(super) const LABEL_SIZE: f64 = 19.0;
pub(super) const TICK_SIZE: f64 = 16.0;

pub(super) const REFERENCE: RGBColor = RGBColor(31, 119, 180);
pub(super) const TRUTH: RGBColor = RGBColor(214, 39, 40);
pub(super) const NAV: RGBColor = RGBColor(44, 160, 44);
pub(super) const PEN: RGBColor = RGBColor(110, 110, 110);
pub(super) const ERROR_X: RGBColor = RGBColor(31, 119, 180);
pub(super) const ERROR_Y: RGBColor = RGBColor(255, 127, 14);
pub(super) const ERROR_Z: RGBColor = RGBColor(44, 160, 44);
pub(super) const ERROR_NORM: RGBColor = RGBColor(0, 0, 0);
pub(super) const ERROR_YAW: RGBColor = RGBColor(148, 103, 189);
/// Background of the time spans on the inspection path.
pub(super) const ON_PATH_SHADE: RGBColor = RGBColor(255, 241, 199);
/// The ±1 band of normalised errors: a see-through grey, so the on-path shade shows through.
pub(super) const BAND_SHADE: RGBColor = RGBColor(120, 120, 120);
pub(super) const BAND_ALPHA: f64 = 0.15;
pub(super) const GRID: RGBColor = RGBColor(225, 225, 225);

/// How a series is stroked: the reference dashed, the truth solid, the estimate faint, so
/// the three read apart even in greyscale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Stroke {
    Solid,
    Dashed,
    Faint,
}

impl Stroke {
    pub(super) fn style(self, colour: RGBColor) -> ShapeStyle {
        match self {
            Stroke::Solid | Stroke::Dashed => colour.stroke_width(2),
            Stroke::Faint => colour.mix(0.8).stroke_width(1),
        }
    }
}

/// One legend item: a line sample, or a filled swatch for a shaded region.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum LegendEntry {
    Line {
        name: String,
        colour: RGBColor,
        stroke: Stroke,
    },
    Swatch {
        name: String,
        colour: RGBColor,
    },
}

impl LegendEntry {
    pub(super) fn line(name: impl Into<String>, colour: RGBColor, stroke: Stroke) -> Self {
        LegendEntry::Line {
            name: name.into(),
            colour,
            stroke,
        }
    }

    pub(super) fn swatch(name: impl Into<String>, colour: RGBColor) -> Self {
        LegendEntry::Swatch {
            name: name.into(),
            colour,
        }
    }

    fn name(&self) -> &str {
        match self {
            LegendEntry::Line { name, .. } | LegendEntry::Swatch { name, .. } => name,
        }
    }
}

pub(super) fn text_style(size: f64) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font()).color(&BLACK)
}

/// Rough rendered width of `text` in px: SVG leaves measuring to the viewer, and the
/// machines have no fonts to measure with, so an average sans-serif glyph width it is.
fn text_width(text: &str, size: f64) -> i32 {
    (text.chars().count() as f64 * size / 1.24 * 0.56).ceil() as i32
}

const LEGEND_SAMPLE: i32 = 36;
const LEGEND_ROW: i32 = 24;
const LEGEND_GAP: i32 = 26;
const MARGIN_X: i32 = 20;

/// Lays the legend out in rows across `width`: (row, x) of each entry, and the row count.
fn legend_layout(entries: &[LegendEntry], width: i32) -> (Vec<(i32, i32)>, i32) {
    let mut places = Vec::with_capacity(entries.len());
    let (mut row, mut x) = (0, MARGIN_X);
    for entry in entries {
        let w = LEGEND_SAMPLE + 8 + text_width(entry.name(), LABEL_SIZE);
        if x + w > width - MARGIN_X && x > MARGIN_X {
            row += 1;
            x = MARGIN_X;
        }
        places.push((row, x));
        x += w + LEGEND_GAP;
    }
    let rows = if entries.is_empty() { 0 } else { row + 1 };
    (places, rows)
}

/// Draws the title, the subtitle lines under it (the mission, notes) and the legend across
/// the top, outside every plot so the legend never hides data; returns the area left for
/// the plots.
pub(super) fn header<'a>(
    root: &Area<'a>,
    title: &str,
    subtitles: &[&str],
    legend: &[LegendEntry],
) -> DrawResult<Area<'a>> {
    let width = root.dim_in_pixel().0 as i32;
    let (places, rows) = legend_layout(legend, width);
    let subtitles: Vec<String> = subtitles
        .iter()
        .map(|s| one_line(s, 120))
        .filter(|s| !s.is_empty())
        .collect();
    let title_h = 36;
    let subtitle_h = 20;
    let legend_top = title_h + subtitle_h * subtitles.len() as i32 + 4;
    let height = legend_top + rows * LEGEND_ROW + 6;
    let (top, rest) = root.split_vertically(height);

    let centred = |size| text_style(size).pos(Pos::new(HPos::Center, VPos::Top));
    top.draw(&Text::new(
        title.to_string(),
        (width / 2, 8),
        centred(TITLE_SIZE),
    ))?;
    for (i, line) in subtitles.into_iter().enumerate() {
        let style = centred(TICK_SIZE).color(&RGBColor(90, 90, 90));
        top.draw(&Text::new(
            line,
            (width / 2, title_h + 2 + subtitle_h * i as i32),
            style,
        ))?;
    }
    let label = text_style(LABEL_SIZE).pos(Pos::new(HPos::Left, VPos::Center));
    for (entry, (row, x)) in legend.iter().zip(places) {
        let y = legend_top + row * LEGEND_ROW + LEGEND_ROW / 2;
        match entry {
            LegendEntry::Line { colour, stroke, .. } => {
                let line = [(x, y), (x + LEGEND_SAMPLE, y)];
                let style = stroke.style(*colour);
                if *stroke == Stroke::Dashed {
                    top.draw(&DashedPathElement::new(line, 8, 5, style))?;
                } else {
                    top.draw(&PathElement::new(line, style))?;
                }
            }
            LegendEntry::Swatch { colour, .. } => {
                let corners = [(x, y - 8), (x + LEGEND_SAMPLE, y + 8)];
                let alpha = if *colour == BAND_SHADE {
                    BAND_ALPHA
                } else {
                    1.0
                };
                top.draw(&Rectangle::new(corners, colour.mix(alpha).filled()))?;
                top.draw(&Rectangle::new(
                    corners,
                    RGBColor(160, 160, 160).stroke_width(1),
                ))?;
            }
        }
        top.draw(&Text::new(
            entry.name().to_string(),
            (x + LEGEND_SAMPLE + 8, y),
            label.clone(),
        ))?;
    }
    Ok(rest)
}

/// `text` on one line of at most `max_chars`, so a long command cannot run off the canvas.
fn one_line(text: &str, max_chars: usize) -> String {
    let flat: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if flat.chars().count() <= max_chars {
        flat
    } else {
        let cut: String = flat.chars().take(max_chars.saturating_sub(1)).collect();
        format!("{cut}…")
    }
}

/// Writes `message` in the middle of `area`, framed: what a panel shows when the trace has
/// nothing to plot in it.
pub(super) fn no_data(area: &Area<'_>, message: &str) -> DrawResult {
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (w as i32, h as i32);
    area.draw(&Rectangle::new(
        [(MARGIN_X, 4), (w - MARGIN_X, h - 4)],
        RGBColor(160, 160, 160).stroke_width(1),
    ))?;
    let style = text_style(LABEL_SIZE)
        .pos(Pos::new(HPos::Center, VPos::Center))
        .color(&RGBColor(120, 120, 120));
    area.draw(&Text::new(message.to_string(), (w / 2, h / 2), style))
}

/// Draws one figure with `draw` and writes it to `path` as SVG. The SVG is built in memory
/// first so a drawing failure never leaves half a file behind.
pub(super) fn write_svg(
    path: &Path,
    draw: impl FnOnce(&Area<'_>) -> DrawResult,
) -> Result<(), ReportError> {
    let draw_error = |e: DrawingAreaErrorKind<std::io::Error>| ReportError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, CANVAS).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        draw(&root).map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    std::fs::write(path, svg).map_err(|source| ReportError::Io {
        path: path.to_path_buf(),
        source,
    })
}
