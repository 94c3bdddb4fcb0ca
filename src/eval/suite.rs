//! Planner suites: JSON lines of `{"id", "type", "source", "command", "expect"}`, where
//! `expect` is a list of expected actions or the string `"reject"` (see
//! `tests/suites/README.md`).

use std::path::Path;

use serde::Deserialize;
use serde_json::Value;

/// One command of a suite.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Case {
    /// Id, e.g. `p01`.
    pub id: String,
    /// `structured`, `unstructured`, ...
    #[serde(rename = "type", default)]
    pub kind: String,
    /// Where the case comes from.
    #[serde(default)]
    pub source: String,
    /// The command.
    pub command: String,
    /// The expected actions, or `"reject"`.
    pub expect: Value,
}

impl Case {
    /// True when the planner must refuse the command.
    pub fn expects_rejection(&self) -> bool {
        self.expect.as_str() == Some("reject")
    }
}

/// Reads a suite; an error names the file and the line.
pub fn load(path: &Path) -> Result<Vec<Case>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut cases = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() || line.trim_start().starts_with("//") {
            continue;
        }
        let case: Case = serde_json::from_str(line)
            .map_err(|e| format!("{}:{}: not a suite case: {e}", path.display(), n + 1))?;
        if !case.expects_rejection() && !case.expect.is_array() {
            return Err(format!(
                "{}:{}: `expect` must be a list of actions or \"reject\"",
                path.display(),
                n + 1
            ));
        }
        cases.push(case);
    }
    if cases.is_empty() {
        return Err(format!("{}: no cases", path.display()));
    }
    Ok(cases)
}
