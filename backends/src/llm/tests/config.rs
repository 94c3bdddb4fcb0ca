//! Config sections: defaults, misspelt keys, bad values, and the registry building each kind.

use std::sync::Arc;

use aquachat_runtime::backend::LlmBackend;
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{ConfigSection, Registry};

use super::{deployment, temp_file};
use crate::llm::{OllamaBackend, OllamaConfig, OpenAiBackend, OpenAiConfig, SchemaMode, register};

fn openai_error(toml: &str) -> aquachat_runtime::ConfigError {
    OpenAiBackend::from_config(&ConfigSection::from_toml("llm.openai", toml)).unwrap_err()
}

#[test]
fn openai_defaults() {
    let config: OpenAiConfig = ConfigSection::from_toml("llm.openai", "model = \"m\"")
        .extract()
        .expect("config");
    assert_eq!(
        config,
        OpenAiConfig {
            base_url: "https://api.openai.com/v1".into(),
            model: "m".into(),
            api_key_env: "OPENAI_API_KEY".into(),
            timeout_s: 60.0,
            temperature: 0.0,
            max_tokens: 1024,
            max_retries: 2,
            schema_mode: SchemaMode::JsonSchema,
        }
    );
}

#[test]
fn ollama_defaults() {
    let config: OllamaConfig = ConfigSection::from_toml("llm.ollama", "model = \"m\"")
        .extract()
        .expect("config");
    assert_eq!(
        config,
        OllamaConfig {
            base_url: "http://127.0.0.1:11434".into(),
            model: "m".into(),
            timeout_s: 60.0,
            temperature: 0.0,
            max_tokens: 1024,
            max_retries: 2,
        }
    );
}

#[test]
fn a_misspelt_key_is_an_error_with_a_suggestion() {
    let e = openai_error("model = \"m\"\ntimeout = 5.0");
    assert_eq!(e.key, "llm.openai.timeout");
    assert!(e.problem.contains("did you mean `timeout_s`"), "{e}");
    let e = OllamaBackend::from_config(&ConfigSection::from_toml(
        "llm.ollama",
        "model = \"m\"\nschema_mode = \"none\"",
    ))
    .unwrap_err();
    assert_eq!(e.key, "llm.ollama.schema_mode");
}

#[test]
fn a_missing_model_and_an_unknown_schema_mode_are_named() {
    assert_eq!(openai_error("").key, "llm.openai.model");
    let e = openai_error("model = \"m\"\nschema_mode = \"json_scheme\"");
    assert_eq!(e.key, "llm.openai.schema_mode");
    assert!(e.problem.contains("did you mean `json_schema`"), "{e}");
}

#[test]
fn bad_values_are_named_with_what_was_expected() {
    for (toml, key) in [
        (
            "model = \"m\"\nbase_url = \"ftp://example.com\"",
            "base_url",
        ),
        ("model = \"m\"\nbase_url = \"localhost:8080\"", "base_url"),
        ("model = \"m\"\nbase_url = \"not a url\"", "base_url"),
        ("model = \"m\"\ntimeout_s = 0.0", "timeout_s"),
        ("model = \"m\"\ntimeout_s = 1e300", "timeout_s"),
        ("model = \"m\"\ntimeout_s = -1.0", "timeout_s"),
        ("model = \"m\"\nmax_retries = 11", "max_retries"),
        ("model = \"m\"\nmax_tokens = 0", "max_tokens"),
        ("model = \"m\"\ntemperature = -0.5", "temperature"),
        ("model = \"  \"", "model"),
        ("model = \"m\"\napi_key_env = \"\"", "api_key_env"),
        ("model = \"m\"\napi_key_env = \"MY-KEY\"", "api_key_env"),
    ] {
        let e = openai_error(toml);
        assert_eq!(e.key, format!("llm.openai.{key}"), "{toml}: {e}");
    }
}

#[test]
fn register_adds_three_kinds_that_build_from_their_sections() {
    let mut registry = Registry::new();
    register(&mut registry);
    let kinds: Vec<&str> = registry.llm_kinds().map(|(k, _)| k).collect();
    assert_eq!(kinds, ["ollama", "openai", "scripted"]);

    let script = temp_file("register", "demo.jsonl", "\"{}\"\n");
    let d = deployment(&format!(
        "[llm.openai]\nmodel = \"gpt-4o-mini\"\n[llm.ollama]\nmodel = \"qwen2.5:7b\"\n\
         [llm.scripted]\npath = {:?}\n",
        script.display().to_string()
    ));
    for (kind, model) in [
        ("openai", "gpt-4o-mini"),
        ("ollama", "qwen2.5:7b"),
        ("scripted", "demo.jsonl"),
    ] {
        let init = BackendInit {
            owner: "planner",
            config: d.section(&format!("llm.{kind}")),
            site: &d.site,
            seed: 0,
            clock: d.make_clock(),
        };
        let backend: Arc<dyn LlmBackend> = registry
            .llm(kind, &d.section("planner"), &init)
            .unwrap_or_else(|e| panic!("{kind}: {e}"));
        assert_eq!(backend.describe(), (kind.to_string(), model.to_string()));
    }
}

#[test]
fn a_config_error_in_a_deployment_names_the_file_and_key() {
    let d = deployment("[llm.openai]\nmodel = \"m\"\nbase_url = \"htp://x\"\n");
    let e = OpenAiBackend::from_config(&d.section("llm.openai")).unwrap_err();
    assert_eq!(
        (e.origin.as_str(), e.key.as_str()),
        ("<inline>", "llm.openai.base_url")
    );
    assert!(e.problem.contains("htp://x"), "{e}");
}
