//! The plan: data, never code. The vocabulary of `DESIGN.md` ("The plan") as Rust types; the
//! JSON form is what `aquachat plan --json` prints and what LLM backends must produce.

mod domain;
mod limits;
pub mod pddl;
pub mod schema;
mod validate;
pub mod words;

pub use domain::{Predicate, SymbolicState};
pub use limits::{LIMIT_SLACK_M, OperatorLimits};
pub use validate::{PlanIssue, validate, validate_safety};

use std::fmt;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A plan: actions in order, and where the plan came from.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
pub struct Plan {
    /// The actions, executed in order.
    pub actions: Vec<Action>,
    /// Unique per planner; status messages refer to it.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub id: u64,
    /// The command this plan answers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command: Option<String>,
    /// Which backend made it, how fast, how sure.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub provenance: Option<Provenance>,
    /// A replan: the mission this plan continues, and where.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continues: Option<Continuation>,
    /// Limits the operator set in the command, inside the site's ([`OperatorLimits`]).
    #[serde(
        default,
        skip_serializing_if = "OperatorLimits::is_none",
        deserialize_with = "limits::null_as_none"
    )]
    pub limits: OperatorLimits,
}

/// Where a replan takes over. Actions before `from_action` are the old plan's, already done
/// (they are kept so the new plan validates from the start); if the action at `from_action` is
/// the one running, it keeps running and only what follows it changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct Continuation {
    /// The plan being replaced.
    pub plan_id: u64,
    /// The first action of this plan not yet done.
    pub from_action: usize,
}
crate::message!(Plan, "Plan");

fn is_zero(v: &u64) -> bool {
    *v == 0
}

/// Where a plan came from.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
pub struct Provenance {
    /// Planner backend (`offline`, `openai`, ...).
    pub backend: String,
    /// Model name, for LLM backends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// Time to plan, ms.
    pub latency_ms: f64,
    /// 0..=1: how sure the planner is that it understood.
    pub confidence: f64,
    /// Validation repairs the backend needed.
    #[serde(default)]
    pub repairs: u32,
    /// Tokens in the prompts and in the replies, for LLM backends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tokens: Option<Tokens>,
    /// Why the plan is not what the first backend proposed (a fallback, a repair).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// Which words produced which slot.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub explain: Vec<SlotTrace>,
}

/// LLM token counts.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
pub struct Tokens {
    /// Prompt tokens, summed over every request (repairs included).
    pub prompt: u32,
    /// Completion tokens, likewise.
    pub completion: u32,
}

/// One slot of the plan and the words that produced it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SlotTrace {
    /// Index of the action the slot belongs to.
    pub action: usize,
    /// Slot name (`face`, `pattern`, `standoff_m`, ...).
    pub slot: String,
    /// Its value, as text.
    pub value: String,
    /// The words of the command that produced it (empty for a default).
    pub words: String,
}

/// One step of a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "action", rename_all = "snake_case")]
pub enum Action {
    /// Go somewhere.
    MoveTo {
        /// Where.
        target: Target,
    },
    /// Fly an inspection path over a region of a net, camera on the net.
    Inspect {
        /// Which part of which net.
        #[serde(default)]
        region: Region,
        /// Path shape.
        #[serde(default)]
        pattern: Pattern,
        /// Distance from the net, m.
        #[serde(default = "default_standoff")]
        standoff_m: f64,
        /// Normal or high detail (slower, closer rows).
        #[serde(default)]
        detail: Detail,
        /// Take a picture every this many metres along the path.
        #[serde(default)]
        capture_every_m: Option<f64>,
    },
    /// Take a picture where the vehicle is; never moves it.
    Capture,
    /// Look for defects in what was imaged.
    Detect {
        /// Which kinds.
        #[serde(default = "any_defect")]
        defects: Vec<DefectKind>,
    },
    /// Send the inspection report.
    Report,
    /// Rise to the surface.
    Surface,
    /// Keep station.
    Hold {
        /// For how long, s.
        duration_s: f64,
    },
}

/// Standoff used when a plan does not give one, m.
pub const DEFAULT_STANDOFF_M: f64 = 2.0;

fn default_standoff() -> f64 {
    DEFAULT_STANDOFF_M
}

fn any_defect() -> Vec<DefectKind> {
    vec![DefectKind::Any]
}

impl Action {
    /// The action's name as in the JSON form (`move_to`, `inspect`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            Action::MoveTo { .. } => "move_to",
            Action::Inspect { .. } => "inspect",
            Action::Capture => "capture",
            Action::Detect { .. } => "detect",
            Action::Report => "report",
            Action::Surface => "surface",
            Action::Hold { .. } => "hold",
        }
    }
}

/// Where a `move_to` goes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Target {
    /// The base (launch and recovery point).
    Base,
    /// A pen, at the standoff distance on the side nearest the vehicle.
    Cage {
        /// Pen id, e.g. `cage-1`.
        id: String,
    },
    /// A region of a net, at the standoff distance, facing it.
    Region {
        /// Which region.
        region: Region,
    },
    /// A point, NED metres.
    Point {
        /// North, m.
        x: f64,
        /// East, m.
        y: f64,
        /// Down, m.
        z: f64,
    },
    /// A depth, where the vehicle is (straight down or up, heading kept): the one move a
    /// vehicle that knows no position can make.
    Depth {
        /// Down, m.
        z: f64,
    },
}

/// A part of a net. Missing keys mean `all`; `left` and `right` are as seen from the vehicle
/// facing that face.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
pub struct Region {
    /// Which pen; the only (or nearest) pen when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cage: Option<String>,
    /// Which side.
    #[serde(default)]
    pub face: Face,
    /// Which depth band.
    #[serde(default)]
    pub band: Band,
    /// Which part of the face.
    #[serde(default)]
    pub part: Part,
}

impl Region {
    /// The whole net.
    pub fn all() -> Self {
        Self::default()
    }
}

macro_rules! word_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $variant:ident => $word:literal),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
        #[serde(rename_all = "snake_case")]
        pub enum $name { $($(#[$vm])* $variant),+ }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The JSON word for this value.
            pub fn as_str(self) -> &'static str {
                match self { $($name::$variant => $word),+ }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

word_enum!(
    /// A side of a net.
    #[derive(Default)]
    Face {
        /// Every side.
        #[default]
        All => "all",
        /// Facing north.
        North => "north",
        /// Facing east.
        East => "east",
        /// Facing south.
        South => "south",
        /// Facing west.
        West => "west",
    }
);

word_enum!(
    /// A depth band of a net (thirds of its depth).
    #[derive(Default)]
    Band {
        /// Top to bottom.
        #[default]
        All => "all",
        /// Upper third.
        Top => "top",
        /// Middle third.
        Middle => "middle",
        /// Lower third.
        Bottom => "bottom",
    }
);

word_enum!(
    /// A part of a face (thirds of its width), as seen facing it.
    #[derive(Default)]
    Part {
        /// The whole face.
        #[default]
        All => "all",
        /// Left third.
        Left => "left",
        /// Middle third.
        Center => "center",
        /// Right third.
        Right => "right",
    }
);

word_enum!(
    /// Shape of an inspection path.
    #[derive(Default)]
    Pattern {
        /// Helix (spiral) around the pen.
        Helix => "helix",
        /// Back-and-forth rows (lawnmower).
        Zigzag => "zigzag",
        /// Circle at one depth.
        Orbit => "orbit",
        /// The best for the region: helix for a whole pen, zigzag for a face.
        #[default]
        Auto => "auto",
    }
);

word_enum!(
    /// Level of detail of an inspection.
    #[derive(Default)]
    Detail {
        /// Normal speed and row spacing.
        #[default]
        Normal => "normal",
        /// Slower, closer rows.
        High => "high",
    }
);

word_enum!(
    /// A kind of net defect.
    DefectKind {
        /// A hole or tear.
        Hole => "hole",
        /// Biofouling (algae, mussels, hydroids).
        Biofouling => "biofouling",
        /// Seaweed or other vegetation caught in the net.
        Vegetation => "vegetation",
        /// Any defect.
        Any => "any",
    }
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_form_matches_the_design() {
        let plan = Plan {
            actions: vec![
                Action::MoveTo {
                    target: Target::Cage {
                        id: "cage-1".into(),
                    },
                },
                Action::Inspect {
                    region: Region::all(),
                    pattern: Pattern::Helix,
                    standoff_m: 3.0,
                    detail: Detail::Normal,
                    capture_every_m: None,
                },
                Action::Capture,
            ],
            ..Plan::default()
        };
        let json = serde_json::to_value(&plan).unwrap();
        assert_eq!(
            json,
            serde_json::json!({"actions": [
                {"action": "move_to", "target": {"kind": "cage", "id": "cage-1"}},
                {"action": "inspect", "region": {"face": "all", "band": "all", "part": "all"},
                 "pattern": "helix", "standoff_m": 3.0, "detail": "normal", "capture_every_m": null},
                {"action": "capture"}
            ]})
        );
        let back: Plan = serde_json::from_value(json).unwrap();
        assert_eq!(back, plan);
    }

    #[test]
    fn missing_region_keys_mean_all() {
        let a: Action = serde_json::from_str(
            r#"{"action":"move_to","target":{"kind":"region","region":{"band":"bottom","part":"right"}}}"#,
        )
        .unwrap();
        assert_eq!(
            a,
            Action::MoveTo {
                target: Target::Region {
                    region: Region {
                        band: Band::Bottom,
                        part: Part::Right,
                        ..Region::all()
                    }
                }
            }
        );
    }

    #[test]
    fn unknown_action_is_an_error() {
        assert!(serde_json::from_str::<Action>(r#"{"action":"self_destruct"}"#).is_err());
    }
}
