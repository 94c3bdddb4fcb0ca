//! Ties what the operator said to this deployment: cage names to pen ids, depths to the bands
//! of a real net, and every number to the site's limits. Each failure is one sentence an
//! operator can act on.

use aquachat_runtime::Site;
use aquachat_runtime::msg::Position;
use aquachat_runtime::plan::{Action, Band, PlanIssue};
use aquachat_runtime::site::Pen;

use super::frame::CageRef;

/// The ids the operator's words name. `All` is every pen.
pub(super) fn resolve_cage(site: &Site, cage: &CageRef) -> Result<Vec<String>, String> {
    let pens = &site.world.pens;
    let found = match cage {
        CageRef::Id(id) => pens.iter().find(|p| p.id() == id),
        CageRef::All => {
            return if pens.is_empty() {
                Err("this site has no net pens".into())
            } else {
                Ok(pens.iter().map(|p| p.id().to_string()).collect())
            };
        }
        CageRef::Number(n) => pens.iter().find(|p| trailing_number(p.id()) == Some(*n)),
        CageRef::Ordinal(n) => pens
            .iter()
            .find(|p| trailing_number(p.id()) == Some(f64::from(*n)))
            .or_else(|| pens.get((*n as usize).wrapping_sub(1))),
    };
    match found {
        Some(p) => Ok(vec![p.id().to_string()]),
        None => Err(format!(
            "there is no {} at this site; {}",
            describe(cage),
            known_pens(site)
        )),
    }
}

fn describe(cage: &CageRef) -> String {
    match cage {
        CageRef::Id(id) => format!("pen `{id}`"),
        CageRef::Number(n) => format!("cage {}", trim(*n)),
        CageRef::Ordinal(n) => format!("pen number {n}"),
        CageRef::All => "pen".into(),
    }
}

/// "it has cage-1" / "it has cage-1 and cage-2".
pub(super) fn known_pens(site: &Site) -> String {
    let ids = site.pen_ids();
    match ids.as_slice() {
        [] => "it has no net pens".into(),
        [one] => format!("it has only {one}"),
        [rest @ .., last] => format!("it has {} and {last}", rest.join(", ")),
    }
}

/// The number at the end of an id: `cage-12` is 12.
fn trailing_number(id: &str) -> Option<f64> {
    let digits: String = id
        .chars()
        .rev()
        .take_while(char::is_ascii_digit)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    digits.parse().ok()
}

/// A number as an operator would write it: `2`, `2.5`.
pub(super) fn trim(v: f64) -> String {
    if v.fract().abs() < 1e-9 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        let s = format!("{v:.2}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The pen meant when none was named: the one in context, else the one nearest the base.
pub(super) fn default_pen(site: &Site, current: Option<&str>) -> Option<String> {
    if let Some(id) = current
        && site.pen(id).is_some()
    {
        return Some(id.to_string());
    }
    let b = &site.world.base;
    let base = Position::new(b.x, b.y, b.z);
    site.world
        .pens
        .iter()
        .min_by(|a, b| {
            a.distance_to_net(&base)
                .abs()
                .total_cmp(&b.distance_to_net(&base).abs())
        })
        .map(|p| p.id().to_string())
}

/// The band of `pen` that holds `depth`, with a note saying so.
pub(super) fn band_for_depth(site: &Site, pen: &Pen, depth: f64) -> Result<(Band, String), String> {
    check_depth(site, depth)?;
    let (top, bottom) = pen.depth_range();
    if depth < top - 1e-9 || depth > bottom + 1e-9 {
        return Err(format!(
            "{} m is outside the net of {} ({}-{} m deep); to go there give a full point, e.g. \
             'go to x 10 y 0 depth {}'",
            trim(depth),
            pen.id(),
            trim(top),
            trim(bottom),
            trim(depth)
        ));
    }
    let third = ((depth - top) / (bottom - top).max(1e-9) * 3.0).floor();
    let band = match third as i64 {
        i64::MIN..=0 => Band::Top,
        1 => Band::Middle,
        _ => Band::Bottom,
    };
    let (a, b) = pen.band_range(band);
    let note = format!(
        "depth {} m is in the {band} band of {} ({:.1}-{:.1} m)",
        trim(depth),
        pen.id(),
        a,
        b
    );
    Ok((band, note))
}

/// The bands of `pen` a depth range covers: each band at least half inside the range, or the
/// one most inside it; `[All]` when that is every band. With a note saying so.
pub(super) fn bands_for_range(pen: &Pen, lo: f64, hi: f64) -> Result<(Vec<Band>, String), String> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let (top, bottom) = pen.depth_range();
    if hi < top - 1e-9 || lo > bottom + 1e-9 {
        return Err(format!(
            "{}-{} m is outside the net of {} ({}-{} m deep)",
            trim(lo),
            trim(hi),
            pen.id(),
            trim(top),
            trim(bottom)
        ));
    }
    let inside = |band: Band| {
        let (a, b) = pen.band_range(band);
        (hi.min(b) - lo.max(a)).max(0.0) / (b - a).max(1e-9)
    };
    let thirds = [Band::Top, Band::Middle, Band::Bottom];
    let mut bands: Vec<Band> = thirds.into_iter().filter(|b| inside(*b) >= 0.5).collect();
    if bands.is_empty()
        && let Some(most) = thirds
            .into_iter()
            .max_by(|a, b| inside(*a).total_cmp(&inside(*b)))
    {
        bands.push(most);
    }
    if bands.len() == 3 {
        bands = vec![Band::All];
    }
    let names: Vec<&str> = bands.iter().map(|b| b.as_str()).collect();
    let note = format!(
        "depths {}-{} m cover the {} band of {}",
        trim(lo),
        trim(hi),
        names.join(" and "),
        pen.id()
    );
    Ok((bands, note))
}

pub(super) fn check_depth(site: &Site, depth: f64) -> Result<(), String> {
    let max = site.limits.max_depth_m;
    if !depth.is_finite() || depth > max {
        return Err(format!(
            "{} m is deeper than this site allows (maximum depth {} m)",
            trim(depth),
            trim(max)
        ));
    }
    if depth < 0.0 {
        return Err(format!("a depth of {} m is above the surface", trim(depth)));
    }
    Ok(())
}

pub(super) fn check_standoff(site: &Site, standoff: f64) -> Result<(), String> {
    let l = &site.limits;
    if !standoff.is_finite() || standoff < l.min_standoff_m {
        return Err(format!(
            "{} from the net is closer than the minimum standoff of {} m",
            metres_and_cm(standoff),
            trim(l.min_standoff_m)
        ));
    }
    if standoff > l.max_standoff_m {
        return Err(format!(
            "{} m from the net is farther than the maximum inspection standoff of {} m",
            trim(standoff),
            trim(l.max_standoff_m)
        ));
    }
    Ok(())
}

fn metres_and_cm(v: f64) -> String {
    if v.is_finite() && v > 0.0 && v < 1.0 {
        format!("{} cm", trim(v * 100.0))
    } else {
        format!("{} m", trim(v))
    }
}

pub(super) fn check_hold(site: &Site, seconds: f64) -> Result<(), String> {
    let max = site.limits.max_hold_s;
    if !seconds.is_finite() || seconds <= 0.0 {
        return Err("a hold needs a positive duration".into());
    }
    if seconds > max {
        return Err(format!(
            "a hold of {} s is longer than the longest allowed hold of {} s",
            trim(seconds),
            trim(max)
        ));
    }
    Ok(())
}

pub(super) fn check_interval(every: f64) -> Result<(), String> {
    if !every.is_finite() || every <= 0.0 || every > 100.0 {
        return Err(format!(
            "a picture every {} m is not a usable interval (more than 0 and at most 100 m)",
            trim(every)
        ));
    }
    Ok(())
}

/// A validation problem as an operator reads it.
pub(super) fn issue_reason(issue: &PlanIssue, actions: &[Action]) -> String {
    let what = issue
        .action
        .and_then(|i| actions.get(i))
        .map(Action::name)
        .unwrap_or("plan");
    format!(
        "I can't plan that safely: the {what} step fails a check ({}).",
        issue.problem
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_naturally() {
        assert_eq!(trim(2.0), "2");
        assert_eq!(trim(2.5), "2.5");
        assert_eq!(trim(0.05), "0.05");
        assert_eq!(trailing_number("cage-12"), Some(12.0));
        assert_eq!(trailing_number("north"), None);
    }
}
