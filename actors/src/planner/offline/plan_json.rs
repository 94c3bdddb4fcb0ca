//! Actions written in the plan format itself, as an engineer pastes them: a JSON array of
//! actions, `{"actions": [...]}`, or action objects one after another ("{...} then {...}").
//! They need no reading: each is taken as written, with the plan format's own defaults, and
//! validated against the site like any other plan.

use aquachat_runtime::plan::Action;

#[derive(serde::Deserialize)]
struct Actions {
    actions: Vec<Action>,
}

/// The actions `command` writes in the plan format, or `None` when it is not that (or not
/// all of it is).
pub(super) fn read(command: &str) -> Option<Vec<Action>> {
    let text = command.trim();
    if !(text.starts_with('{') || text.starts_with('[')) {
        return None;
    }
    if let Ok(actions) = serde_json::from_str::<Vec<Action>>(text) {
        return Some(actions);
    }
    if let Ok(Actions { actions }) = serde_json::from_str::<Actions>(text) {
        return Some(actions);
    }
    // "{...} then {...}", "{...}, {...}": objects joined by connectives.
    let mut actions = Vec::new();
    for (object, between) in objects(text)? {
        let joined = between
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty())
            .all(|w| matches!(w.to_lowercase().as_str(), "then" | "and" | "after" | "next"));
        if !joined {
            return None;
        }
        actions.push(serde_json::from_str::<Action>(object).ok()?);
    }
    (!actions.is_empty()).then_some(actions)
}

/// The top-level `{...}` objects of `text`, each with the text before it; `None` when braces
/// do not balance or text follows the last object.
fn objects(text: &str) -> Option<Vec<(&str, &str)>> {
    let mut out = Vec::new();
    let (mut depth, mut start, mut last_end) = (0usize, 0usize, 0usize);
    let mut in_string = false;
    let mut escaped = false;
    for (i, c) in text.char_indices() {
        if in_string {
            match c {
                _ if escaped => escaped = false,
                '\\' => escaped = true,
                '"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_string = true,
            '{' => {
                if depth == 0 {
                    start = i;
                }
                depth += 1;
            }
            '}' => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    out.push((&text[start..=i], &text[last_end..start]));
                    last_end = i + 1;
                }
            }
            _ => {}
        }
    }
    let tail = text[last_end..].trim_matches(|c: char| c.is_whitespace() || c == '.');
    (depth == 0 && tail.is_empty()).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plan_format_is_taken_as_written() {
        let got = read(
            r#"{"action":"inspect","region":{"face":"west"},"detail":"high","standoff_m":1.2} then {"action":"detect","defects":["hole"]}"#,
        )
        .unwrap_or_default();
        assert_eq!(got.len(), 2);
        assert_eq!(got[0].name(), "inspect");
        let got = read(r#"[{"action":"surface"}]"#).unwrap_or_default();
        assert_eq!(got.len(), 1);
        let got = read(r#"{"actions":[{"action":"hold","duration_s":30}]}"#).unwrap_or_default();
        assert_eq!(got.len(), 1);
    }

    #[test]
    fn anything_else_is_read_as_words() {
        assert!(read("inspect the east face").is_none());
        // Not the plan format: a machine's own keys are read as words.
        assert!(read(r#"{"task":"inspection","face":"east"}"#).is_none());
        // Text after the objects is more than a plan.
        assert!(read(r#"{"action":"surface"} and clean the net"#).is_none());
    }
}
