//! The offline planner: a rule-based semantic parser that turns an operator's command into plan
//! actions without an LLM.
//!
//! A command written in the plan format itself (`plan_json`: a JSON array of actions, or
//! action objects joined by "then") is taken as written and validated. Otherwise, the
//! pipeline, one file each: `normalise` (tokens) -> `tables` (a pasted table's rows as
//! orders) -> `slips` (sound-alike words) ->
//! `numbers` (number words, units) -> `lexicon` + `words` (what words mean) -> `headings`
//! with `asides`, `corrections` (framing, words said around the work, changes of mind) ->
//! `records` or `clauses` (steps and their order) -> `slots` (the values of one clause, a
//! `frame`) -> `fragments` (an order said a sentence a part, joined) -> `references`
//! (questions, statements and settings folded into the order they lean on) -> `compose` with
//! `grounding` (steps checked against the site) -> `explain` (which words made which slot,
//! confidence). The draft is validated against the site
//! before it is returned; a plan that fails validation is a refusal, never a draft.
//!
//! Every word is accounted for: a slot used it (the explanation quotes it), or it is framing
//! (articles, filler, headings, cue words), or it is left over. A left-over word that carries
//! a value ("north 80", "cut", "twenty minutes" after a correction) keeps the confidence at
//! or below [`UNSURE`], and the planner around this one asks the operator back rather than
//! fly the reading (see `explain::left_over`).
//!
//! Where a fix goes:
//!
//! | the planner ...                                   | file                    |
//! |---------------------------------------------------|-------------------------|
//! | does not know a word or phrase                    | `words` (one group per meaning) |
//! | misreads a number, a unit, radio digits           | `numbers`               |
//! | takes a sound-alike slip at its word ("four holes") | `slips`               |
//! | reads a heading or ticket id as work              | `headings`              |
//! | reads a reason, a name, a sign-off or a remark as work | `asides`           |
//! | misreads a work order of "Key: value" lines       | `records`               |
//! | misreads a pasted table (CSV, markdown, tabs)     | `tables`                |
//! | misses a correction ("no wait, the west face")    | `corrections`           |
//! | splits or orders steps wrongly                    | `clauses`               |
//! | plans a question and the order answering it apart | `references`            |
//! | plans each of "west. bottom. weed." as an order   | `fragments`             |
//! | gives a number the wrong role (depth vs standoff) | `slots`                 |
//! | misreads a point ("N5 E-3 D2", "(x, y, z) = ...") | `slots/points`          |
//! | takes a statement for an order, or the reverse    | `slots/statements`      |
//! | picks the wrong region, exclusion, band by depth  | `regions`, `compose/places` |
//! | adds or drops a step, or repeats one              | `compose` (`inspect`, `places`) |
//! | flies twice what was asked once (a wish, then the order) | `compose/twice` |
//! | misjudges a special case (a pleasantry, "then the east", a bare "check") | `compose/checks` (one named check each) |
//! | checks a step against the site wrongly            | `grounding`, `compose/bounds` |
//! | is sure where it should ask (or the reverse)      | `explain` (`left_over`, `confidence`) |
//!
//! Measure a change on `cargo bench --bench planner` (the generated commands) and on blind
//! probes, not only on the tests in `tests/`.

mod asides;
mod clauses;
mod compose;
mod corrections;
mod explain;
mod fragments;
mod frame;
mod grounding;
mod headings;
mod lexicon;
mod normalise;
mod numbers;
mod plan_json;
mod records;
mod references;
mod regions;
mod slips;
mod slots;
mod tables;
mod words;

#[cfg(test)]
mod tests;

use std::cell::RefCell;
use std::fmt;
use std::sync::Arc;

use aquachat_runtime::Site;
use aquachat_runtime::plan::{self, Action, OperatorLimits, Plan, SlotTrace};

use self::compose::Composer;
use self::explain::Quoter;
use self::lexicon::Lexicon;
use self::normalise::Token;

/// Longest command read, in bytes; longer ones are refused rather than parsed.
pub const MAX_COMMAND_BYTES: usize = 2000;

/// Settings of the offline planner (`[planner.offline]`).
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OfflineConfig {
    /// Standoff used when the operator gives none, m.
    pub default_standoff_m: f64,
    /// Standoff for high-detail inspections with no standoff given; `None` keeps the default.
    pub high_detail_standoff_m: Option<f64>,
    /// Standoff for "a tight standoff", "close to the net", m (never under the site's
    /// minimum).
    pub close_standoff_m: f64,
    /// Hold time when the operator gives none, s.
    pub default_hold_s: f64,
    /// Add a `report` after defect detection when the operator did not ask for one.
    pub add_report_for_detect: bool,
}

impl Default for OfflineConfig {
    fn default() -> Self {
        Self {
            default_standoff_m: plan::DEFAULT_STANDOFF_M,
            high_detail_standoff_m: None,
            close_standoff_m: 1.0,
            default_hold_s: 10.0,
            add_report_for_detect: false,
        }
    }
}

/// A plan the planner believes in, before it is wrapped into a [`Plan`].
#[derive(Debug, Clone, PartialEq)]
pub struct Draft {
    /// The actions, in order; they pass `plan::validate` against the planner's site.
    pub actions: Vec<Action>,
    /// The depth limits the command set ("stay above 3 m"); the actions keep to them.
    pub limits: OperatorLimits,
    /// 0..=1: 1 when every word was understood and nothing was guessed.
    pub confidence: f64,
    /// For each slot of each action, the words that produced it (empty for a default).
    pub explain: Vec<SlotTrace>,
    /// The operator's words no slot used ("north 80", "cut"), as they were written: while
    /// any is left, the confidence stays below [`UNSURE`].
    pub left_over: Vec<String>,
}

/// The confidence of a draft that left words over is at most this.
pub const UNSURE: f64 = explain::LEFT_OVER_CONFIDENCE;

/// Why the planner will not plan a command.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Refusal {
    /// One sentence for the operator.
    pub reason: String,
    /// The command spoke of the net or the vehicle, and the planner found no task in it:
    /// it may be phrasing the parser does not know. Every other refusal is sure: the
    /// command is beyond the site, the vehicle or the job.
    pub understood_nothing: bool,
}

impl Refusal {
    fn understood_nothing(reason: impl Into<String>) -> Self {
        Self {
            understood_nothing: true,
            ..Self::new(reason)
        }
    }

    fn new(reason: impl Into<String>) -> Self {
        let mut reason = reason.into();
        if let Some(first) = reason.chars().next()
            && first.is_lowercase()
        {
            reason = first.to_uppercase().chain(reason.chars().skip(1)).collect();
        }
        Self {
            reason,
            understood_nothing: false,
        }
    }
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.reason)
    }
}

impl std::error::Error for Refusal {}

/// The offline planner for one site.
pub struct OfflinePlanner {
    site: Arc<Site>,
    config: OfflineConfig,
    lexicon: Lexicon,
    /// Pen ids as token sequences, to find them verbatim in commands.
    pen_ids: Vec<(String, Vec<Token>)>,
}

impl OfflinePlanner {
    pub fn new(site: Arc<Site>, config: OfflineConfig) -> Self {
        let pen_ids = site
            .pen_ids()
            .into_iter()
            .map(|id| (id.to_string(), numbers::merge(normalise::tokenise(id))))
            .collect();
        Self {
            site,
            config,
            lexicon: Lexicon::new(),
            pen_ids,
        }
    }

    /// Plans `command`. Never panics, on any input.
    pub fn plan(&self, command: &str) -> Result<Draft, Refusal> {
        if command.len() > MAX_COMMAND_BYTES {
            return Err(Refusal::new(format!(
                "The command is too long ({} bytes); say it in under {MAX_COMMAND_BYTES}.",
                command.len()
            )));
        }
        if let Some(actions) = plan_json::read(command) {
            return self.as_written(actions);
        }
        let tokens = numbers::merge(tables::expand(normalise::tokenise(command), command));
        if !tokens.iter().any(|t| t.word().is_some()) {
            return Err(Refusal::new(
                "The command is empty: tell me what to do, e.g. 'inspect the east side of the net'.",
            ));
        }
        let (items, frames) = self.read(&tokens, command);
        let frames = fragments::join(frames);
        let references::Folded {
            mut frames,
            context,
        } = references::fold(frames);
        references::share_trailing_settings(&mut frames, &tokens);
        // Statements no order leans on are understood as context.
        let quoted = RefCell::new(context);
        let quoter = Quoter {
            input: command,
            tokens: &tokens,
            quoted: &quoted,
        };
        let mut composer = Composer::new(&self.site, &self.config, quoter);
        let stray: Vec<_> = frames
            .iter()
            .flat_map(|f| f.discourse.stray_numbers.iter().copied())
            .collect();
        composer.prepare(&frames);
        let mut produced = Vec::with_capacity(frames.len());
        for frame in &frames {
            let before = composer.steps.len();
            composer.frame(frame).map_err(Refusal::new)?;
            produced.push(composer.steps.len() != before);
        }
        composer.finish().map_err(Refusal::new)?;
        if let (true, Some(refusal)) = (composer.steps.is_empty(), composer.out_of_scope.take()) {
            return Err(Refusal::new(refusal));
        }
        if composer.steps.is_empty() && composer.negated_only {
            return Err(Refusal::new(
                "Nothing is left to do: the command only says what not to do.",
            ));
        }
        if composer.steps.is_empty() {
            let reason = format!(
                "I only plan net-pen work for the vehicle (inspect, move, take pictures, look for \
                 defects, report, hold, surface); I found none of that in \"{}\".",
                clip(command)
            );
            return Err(if frames.iter().any(|f| f.scope.domain) {
                Refusal::understood_nothing(reason)
            } else {
                Refusal::new(reason)
            });
        }
        let coverage = explain::coverage(&tokens, &items, &stray);
        let steps = std::mem::take(&mut composer.steps);
        let guesses = std::mem::take(&mut composer.guesses);
        let limits = composer.limits();
        drop(composer);
        let actions: Vec<Action> = steps.iter().map(|s| s.action.clone()).collect();
        let left_over: Vec<String> = explain::left_over(
            &tokens,
            &items,
            &quoted.borrow(),
            &frames,
            &produced,
            &actions,
        )
        .into_iter()
        .map(|span| quoter.text(span))
        .collect();
        let confidence = explain::confidence(coverage, &guesses, left_over.len());
        let (actions, explain) = explain::finish(steps);
        let plan = Plan {
            actions,
            limits,
            ..Plan::default()
        };
        if let Some(issue) = plan::validate(&plan, &self.site).first() {
            return Err(Refusal::new(grounding::issue_reason(issue, &plan.actions)));
        }
        Ok(Draft {
            actions: plan.actions,
            limits: plan.limits,
            confidence,
            explain,
            left_over,
        })
    }

    /// Actions given in the plan format: taken as written, validated like any plan.
    fn as_written(&self, actions: Vec<Action>) -> Result<Draft, Refusal> {
        let plan = Plan {
            actions,
            ..Plan::default()
        };
        if let Some(issue) = plan::validate(&plan, &self.site).first() {
            return Err(Refusal::new(grounding::issue_reason(issue, &plan.actions)));
        }
        let explain = plan
            .actions
            .iter()
            .enumerate()
            .map(|(i, a)| SlotTrace {
                action: i,
                slot: "action".into(),
                value: a.name().into(),
                words: "given in the plan format".into(),
            })
            .collect();
        Ok(Draft {
            actions: plan.actions,
            limits: plan.limits,
            confidence: 1.0,
            explain,
            left_over: Vec::new(),
        })
    }

    /// The depth limits a command sets ("stay above 3 m", "no deeper than 2 m"), read without
    /// planning it: what an LLM's plan for the command is held to.
    pub fn limits(&self, command: &str) -> OperatorLimits {
        if command.len() > MAX_COMMAND_BYTES {
            return OperatorLimits::default();
        }
        let tokens = numbers::merge(normalise::tokenise(command));
        let (_, frames) = self.read(&tokens, command);
        let quoted = RefCell::new(Vec::new());
        let quoter = Quoter {
            input: command,
            tokens: &tokens,
            quoted: &quoted,
        };
        let mut composer = Composer::new(&self.site, &self.config, quoter);
        composer.prepare(&frames);
        composer.limits()
    }

    /// The words' meanings, and the values of each clause in the order they are done.
    fn read(&self, tokens: &[Token], input: &str) -> (Vec<lexicon::Item>, Vec<frame::Frame>) {
        let mut items = self.lexicon.scan(tokens);
        headings::apply(&mut items, tokens, input);
        corrections::apply(&mut items, tokens, input);
        let clauses = records::split(&mut items, tokens, input)
            .unwrap_or_else(|| clauses::split(&items, tokens));
        let frames = clauses::order(&clauses)
            .into_iter()
            .map(|k| slots::read(&clauses[k], tokens, &self.pen_ids))
            .collect();
        (items, frames)
    }
}

fn clip(s: &str) -> String {
    let s = s.trim();
    if s.chars().count() <= 60 {
        s.to_string()
    } else {
        s.chars().take(57).chain("...".chars()).collect()
    }
}
