//! The wiring check runs before anything starts and names the actors at fault.

mod common;

use aquachat_runtime::launch::PrepareError;
use aquachat_runtime::msg::{NavState, VehicleStatus};
use aquachat_runtime::wiring::WiringError;
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Registry, Topic, async_trait,
    prepare,
};

struct Declares(Ports);

#[async_trait]
impl Actor for Declares {
    fn ports(&self) -> Ports {
        self.0.clone()
    }
    async fn run(&mut self, _ctx: &Context) -> Result<(), ActorError> {
        Ok(())
    }
}

fn registry() -> Registry {
    let nav: Topic<NavState> = Topic::stream("nav/state", 8);
    let nav_as_status: Topic<VehicleStatus> = Topic::stream("nav/state", 8);
    let mut r = Registry::new();
    let add = |r: &mut Registry, kind: &str, ports: Ports| {
        r.add_actor(
            kind,
            "test",
            move |_: &ActorInit<'_>| -> Result<Box<dyn Actor>, ConfigError> {
                Ok(Box::new(Declares(ports.clone())))
            },
        );
    };
    add(&mut r, "nav_source", Ports::new().output(&nav));
    add(&mut r, "nav_reader", Ports::new().input(&nav));
    add(&mut r, "status_reader", Ports::new().input(&nav_as_status));
    add(&mut r, "optional_reader", Ports::new().optional_input(&nav));
    r
}

fn wiring_errors(actors: &str) -> Vec<WiringError> {
    match prepare(&registry(), &common::deployment(actors), None) {
        Err(PrepareError::Wiring(errors)) => errors,
        Err(other) => panic!("expected a wiring error, got {other}"),
        Ok(_) => panic!("expected a wiring error, the deployment prepared"),
    }
}

#[test]
fn an_input_nobody_produces_is_an_error_naming_the_reader() {
    let errors = wiring_errors("[actors]\ncontroller = { kind = \"nav_reader\" }\n");
    assert_eq!(
        errors,
        vec![WiringError::NoProducer {
            topic: "nav/state".into(),
            consumer: "controller".into(),
            type_name: "NavState",
        }]
    );
    assert!(
        errors[0]
            .to_string()
            .contains("`controller` reads `nav/state`")
    );
}

#[test]
fn two_types_on_one_topic_name_both_actors() {
    let errors = wiring_errors(
        "[actors]\nvehicle = { kind = \"nav_source\" }\nplotter = { kind = \"status_reader\" }\n",
    );
    let text = errors
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        text.contains("`plotter`") && text.contains("`vehicle`"),
        "{text}"
    );
    assert!(
        text.contains("NavState") && text.contains("VehicleStatus"),
        "{text}"
    );
}

#[test]
fn an_optional_input_may_go_unproduced_and_a_good_graph_passes() {
    let prepared = prepare(
        &registry(),
        &common::deployment("[actors]\nlogger = { kind = \"optional_reader\" }\n"),
        None,
    );
    assert!(prepared.is_ok());
    let prepared = prepare(
        &registry(),
        &common::deployment(
            "[actors]\nvehicle = { kind = \"nav_source\" }\ncontroller = { kind = \"nav_reader\" }\n",
        ),
        None,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let nav = &prepared.graph.topics["nav/state"];
    assert_eq!(nav.producers[0].0, "vehicle");
    assert_eq!(nav.consumers[0].0, "controller");
}

#[test]
fn an_unknown_kind_is_a_config_error_naming_the_key() {
    match prepare(
        &registry(),
        &common::deployment("[actors]\nx = { kind = \"nav_sourc\" }\n"),
        None,
    ) {
        Err(PrepareError::Config(e)) => {
            let e = &e.0[0];
            assert_eq!(e.key, "actors.x.kind");
            assert!(e.problem.contains("did you mean `nav_source`"), "{e}");
        }
        Err(other) => panic!("{other}"),
        Ok(_) => panic!("unknown kind accepted"),
    }
}
