//! The planner's decisions around an LLM: repair, refusal, fallback, hybrid. The model here is
//! an in-process script (the HTTP backends are tested against a real server elsewhere); what
//! is under test is what the planner does with each kind of reply.

use std::sync::{Arc, Mutex};

use aquachat_runtime::async_trait;
use aquachat_runtime::backend::{LlmBackend, LlmError, LlmReply, LlmRequest};
use aquachat_runtime::plan::{Action, Band, Pattern};

use super::backend::{PlanFailure, PlanState};
use super::llm::LlmPlanner;
use super::offline::{OfflineConfig, OfflinePlanner};
use super::prompt::{DEFAULT_TEMPLATE, Prompt};
use super::{Fallback, Mode, Offline, Planner};
use crate::controller::route::tests_support::paper_site;

/// Answers with the scripted replies in turn, recording what it was asked.
struct Script {
    replies: Mutex<Vec<Result<&'static str, LlmError>>>,
    asked: Mutex<Vec<LlmRequest>>,
}

impl Script {
    fn new(replies: Vec<Result<&'static str, LlmError>>) -> Arc<Self> {
        Arc::new(Self {
            replies: Mutex::new(replies.into_iter().rev().collect()),
            asked: Mutex::new(Vec::new()),
        })
    }
    fn calls(&self) -> usize {
        self.asked.lock().unwrap().len()
    }
}

#[async_trait]
impl LlmBackend for Script {
    fn describe(&self) -> (String, String) {
        ("script".into(), "test-model".into())
    }
    async fn complete(&self, request: &LlmRequest) -> Result<LlmReply, LlmError> {
        self.asked.lock().unwrap().push(request.clone());
        let next = self
            .replies
            .lock()
            .unwrap()
            .pop()
            .unwrap_or(Err(LlmError::Timeout(1.0)));
        next.map(|content| LlmReply {
            content: content.to_string(),
            model: "test-model".into(),
            prompt_tokens: Some(100),
            completion_tokens: Some(20),
        })
    }
}

fn planner(script: Arc<Script>, mode: Mode, fallback: Fallback) -> Planner {
    let site = Arc::new(paper_site());
    Planner {
        offline: Offline(OfflinePlanner::new(site.clone(), OfflineConfig::default())),
        llm: Some((
            "script".into(),
            LlmPlanner::new(script, Prompt::new(DEFAULT_TEMPLATE), 2, 2.0),
        )),
        mode,
        fallback,
        sure: 0.8,
        site,
    }
}

const GOOD: &str = r#"{"actions": [{"action": "inspect", "region": {"face": "east", "band": "all", "part": "all", "cage": null}, "pattern": "zigzag", "standoff_m": 2.0, "detail": "normal", "capture_every_m": null}], "rejected": null}"#;
const TOO_CLOSE: &str = r#"{"actions": [{"action": "inspect", "region": {"face": "east"}, "pattern": "zigzag", "standoff_m": 0.05, "detail": "normal", "capture_every_m": null}], "rejected": null}"#;

fn run(p: &Planner, command: &str) -> Result<aquachat_runtime::plan::Plan, PlanFailure> {
    let rt = tokio::runtime::Builder::new_current_thread()
        .build()
        .unwrap();
    rt.block_on(p.plan(command, 1, PlanState::default()))
}

#[test]
fn a_good_reply_is_taken_with_its_provenance() {
    let script = Script::new(vec![Ok(GOOD)]);
    let plan = run(
        &planner(script.clone(), Mode::Llm, Fallback::Refuse),
        "sweep the east side",
    )
    .unwrap();
    let p = plan.provenance.unwrap();
    assert_eq!(
        (p.backend.as_str(), p.model.as_deref(), p.repairs),
        ("script", Some("test-model"), 0)
    );
    assert_eq!(p.tokens.unwrap().prompt, 100);
    let asked = &script.asked.lock().unwrap()[0];
    assert!(asked.schema.is_some(), "the schema goes with the request");
    assert!(
        asked.messages[0].content.contains("cage-1"),
        "the prompt describes the site"
    );
}

#[test]
fn broken_json_and_unsafe_plans_are_sent_back_and_repaired() {
    let script = Script::new(vec![
        Ok("I think you should inspect the east side."),
        Ok(TOO_CLOSE),
        Ok(GOOD),
    ]);
    let plan = run(
        &planner(script.clone(), Mode::Llm, Fallback::Refuse),
        "sweep the east side",
    )
    .unwrap();
    assert_eq!(plan.provenance.unwrap().repairs, 2);
    let asked = script.asked.lock().unwrap();
    let last = asked[2].messages.last().unwrap();
    assert!(
        last.content.contains("closer than the minimum standoff"),
        "{}",
        last.content
    );
    assert_eq!(plan.actions.len(), 1);
}

#[test]
fn a_plan_still_unsafe_after_the_repairs_falls_back_or_is_refused() {
    let bad = || vec![Ok(TOO_CLOSE), Ok(TOO_CLOSE), Ok(TOO_CLOSE)];
    let refused = run(
        &planner(Script::new(bad()), Mode::Llm, Fallback::Refuse),
        "sweep the east side",
    );
    assert!(
        matches!(refused, Err(PlanFailure::Invalid { repairs: 2, .. })),
        "{refused:?}"
    );
    let offline = run(
        &planner(Script::new(bad()), Mode::Llm, Fallback::Offline),
        "inspect the east side",
    )
    .unwrap();
    let p = offline.provenance.unwrap();
    assert_eq!(p.backend, "offline");
    assert!(p.note.unwrap().contains("planned offline"));
}

#[test]
fn an_unreachable_server_falls_back_to_the_offline_planner() {
    let down = Script::new(vec![Err(LlmError::Unreachable {
        url: "http://127.0.0.1:9/v1".into(),
        reason: "connection refused".into(),
    })]);
    let plan = run(
        &planner(down, Mode::Llm, Fallback::Offline),
        "Inspect the western side.",
    )
    .unwrap();
    assert_eq!(plan.provenance.unwrap().backend, "offline");
}

#[test]
fn the_models_refusal_stands_and_nothing_moves() {
    let script = Script::new(vec![Ok(r#"{"actions": [], "rejected": "I cannot bake."}"#)]);
    let r = run(
        &planner(script, Mode::Llm, Fallback::Offline),
        "Bake me a cake",
    );
    assert_eq!(
        r.unwrap_err(),
        PlanFailure::Refused("I cannot bake.".into())
    );
}

#[test]
fn hybrid_asks_the_model_only_when_the_offline_planner_is_unsure() {
    let script = Script::new(vec![Ok(GOOD)]);
    let p = planner(script.clone(), Mode::Hybrid, Fallback::Offline);
    let sure = run(
        &p,
        "Inspect the entire net cage using a spiral method at a 3-meter distance",
    )
    .unwrap();
    assert_eq!(sure.provenance.unwrap().backend, "offline");
    assert!(matches!(
        sure.actions[0],
        Action::Inspect {
            pattern: Pattern::Helix,
            ..
        }
    ));
    assert_eq!(script.calls(), 0);
    // Words the offline planner does not know: the model is asked.
    let unsure = run(
        &p,
        "could u plz gimme some glimpse of whats going on with the nets somewhere over on the sunrise side",
    )
    .unwrap();
    assert_eq!(script.calls(), 1);
    let prov = unsure.provenance.unwrap();
    assert_eq!(prov.backend, "script", "{prov:?}");
    assert!(prov.note.is_some());
    // A refusal stands: the model is not asked to plan what the site, the vehicle or the
    // job rules out (a model asked anyway plans something else that passes validation).
    for refused in ["Dive to 500 m", "inspect cage-9", "Bake me a cake"] {
        let r = run(&p, refused);
        assert!(
            matches!(r, Err(PlanFailure::Refused(_))),
            "{refused}: {r:?}"
        );
    }
    assert_eq!(script.calls(), 1);
}

#[test]
fn a_reading_the_planner_is_unsure_of_is_asked_back_never_flown() {
    let offline = Planner::offline(Arc::new(paper_site()), OfflineConfig::default());
    let sure = run(&offline, "hold for 30 seconds").unwrap();
    assert!(sure.provenance.unwrap().confidence >= 0.8);
    // "glorp" unused: the reading holds 30 s, and the planner says what it left out.
    let asked = run(&offline, "hold for 30 seconds by the glorp");
    let Err(PlanFailure::Unsure(unsure)) = asked else {
        panic!("{asked:?}");
    };
    assert!(unsure.reason.contains("glorp"), "{}", unsure.reason);
    assert!(
        unsure.question.starts_with("Did you mean: "),
        "{}",
        unsure.question
    );
    assert!(!unsure.reading.actions.is_empty());
    // Hybrid asks the model; when the model has nothing, the operator is asked, and the
    // offline reading is not flown in its place.
    let down = Script::new(vec![Err(LlmError::Timeout(1.0)); 3]);
    let hybrid = planner(down.clone(), Mode::Hybrid, Fallback::Offline);
    let asked = run(&hybrid, "hold for 30 seconds by the glorp");
    assert!(matches!(asked, Err(PlanFailure::Unsure(_))), "{asked:?}");
    assert!(down.calls() >= 1, "the model was asked first");
}

const EAST_TOP: &str = r#"{"actions": [{"action": "inspect", "region": {"face": "east", "band": "top", "part": "all", "cage": null}, "pattern": "zigzag", "standoff_m": 2.0, "detail": "normal", "capture_every_m": null}], "rejected": null}"#;

#[test]
fn a_depth_limit_the_operator_spoke_holds_the_models_plan_too() {
    // GOOD sweeps the whole east side, 0-5 m deep: below the 3 m the operator allowed.
    let script = Script::new(vec![Ok(GOOD), Ok(EAST_TOP)]);
    let plan = run(
        &planner(script.clone(), Mode::Llm, Fallback::Refuse),
        "sweep the east side but stay above 3 m",
    )
    .unwrap();
    assert_eq!(
        plan.limits.max_depth_m,
        Some(3.0),
        "the plan carries the limit"
    );
    assert_eq!(plan.provenance.as_ref().map(|p| p.repairs), Some(1));
    assert!(matches!(
        &plan.actions[0],
        Action::Inspect { region, .. } if region.band == Band::Top
    ));
    let asked = script.asked.lock().unwrap();
    assert!(
        asked[0].messages[0].content.contains("stay above 3 m"),
        "the model is told the limit up front"
    );
    let repair = &asked[1].messages.last().unwrap().content;
    assert!(
        repair.contains("works from 0 to 5 m deep, but the operator said to stay above 3 m"),
        "{repair}"
    );
}

#[test]
fn a_model_that_keeps_breaking_the_limit_gets_no_plan_flown() {
    let deep = || vec![Ok(GOOD), Ok(GOOD), Ok(GOOD)];
    let refused = run(
        &planner(Script::new(deep()), Mode::Llm, Fallback::Refuse),
        "sweep the east side, max depth 3 m",
    );
    assert!(
        matches!(&refused, Err(PlanFailure::Invalid { issues, .. }) if issues[0].problem.contains("stay above 3 m")),
        "{refused:?}"
    );
    // The offline planner keeps to the limit: only the top third of the net is above 3 m.
    let offline = run(
        &planner(Script::new(deep()), Mode::Llm, Fallback::Offline),
        "inspect the east side, max depth 3 m",
    )
    .unwrap();
    assert_eq!(offline.provenance.as_ref().unwrap().backend, "offline");
    assert_eq!(offline.limits.max_depth_m, Some(3.0));
    assert!(matches!(
        &offline.actions[..],
        [Action::Inspect { region, .. }] if region.band == Band::Top
    ));
}

#[test]
fn hybrid_holds_the_model_to_the_limit_the_offline_planner_read() {
    // Loose words send hybrid to the model; the limit in them still binds its plan.
    let script = Script::new(vec![Ok(GOOD), Ok(EAST_TOP)]);
    let mut p = planner(script.clone(), Mode::Hybrid, Fallback::Refuse);
    p.sure = 0.99;
    let plan = run(
        &p,
        "gimme a glimpse of the sunrise side of the nets, but no deeper than 3 m",
    )
    .unwrap();
    assert_eq!(plan.provenance.as_ref().unwrap().backend, "script");
    assert_eq!(plan.limits.max_depth_m, Some(3.0));
    assert_eq!(script.calls(), 2, "the first reply broke the limit");
}
