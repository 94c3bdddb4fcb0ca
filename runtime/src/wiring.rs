//! The wiring check: before anything runs, every required input has a producer, and every
//! topic carries one type and one delivery kind. Also says which topics cross hosts.

use std::collections::BTreeMap;
use std::fmt;

use crate::actor::Ports;
use crate::topic::TopicSpec;

/// Topics the runtime itself produces.
pub const RUNTIME_TOPICS: &[&str] = &["system/events", "system/link"];

/// A wiring problem.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum WiringError {
    /// A required input that no actor produces.
    NoProducer {
        /// Topic.
        topic: String,
        /// The actor that needs it.
        consumer: String,
        /// The type it expects.
        type_name: &'static str,
    },
    /// Two actors use one topic with two types.
    TypeConflict {
        /// Topic.
        topic: String,
        /// First actor and its type.
        first: (String, &'static str),
        /// Second actor and its type.
        second: (String, &'static str),
    },
    /// Two actors use one topic with two delivery kinds.
    KindConflict {
        /// Topic.
        topic: String,
        /// First actor.
        first: String,
        /// Second actor.
        second: String,
    },
}

impl fmt::Display for WiringError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WiringError::NoProducer {
                topic,
                consumer,
                type_name,
            } => write!(
                f,
                "actor `{consumer}` reads `{topic}` ({type_name}), but no actor in the deployment publishes it"
            ),
            WiringError::TypeConflict {
                topic,
                first,
                second,
            } => write!(
                f,
                "topic `{topic}` carries two types: actor `{}` uses `{}`, actor `{}` uses `{}`",
                first.0, first.1, second.0, second.1
            ),
            WiringError::KindConflict {
                topic,
                first,
                second,
            } => write!(
                f,
                "topic `{topic}` is a stream for one of actors `{first}` and `{second}` and a latest-value topic for the other"
            ),
        }
    }
}

/// One actor as the wiring check sees it.
pub struct Node<'a> {
    /// Actor name.
    pub name: &'a str,
    /// Host it runs on.
    pub host: &'a str,
    /// Its ports.
    pub ports: &'a Ports,
}

/// Who produces and who consumes a topic.
#[derive(Debug, Clone)]
pub struct TopicUse {
    /// The topic.
    pub spec: TopicSpec,
    /// (actor, host) of each producer.
    pub producers: Vec<(String, String)>,
    /// (actor, host) of each consumer.
    pub consumers: Vec<(String, String)>,
}

impl TopicUse {
    /// True when a producer and a consumer run on different hosts.
    pub fn crosses_hosts(&self) -> bool {
        self.producers
            .iter()
            .any(|(_, ph)| self.consumers.iter().any(|(_, ch)| ch != ph))
    }

    /// True when this host must send the topic to others (it produces it, another consumes).
    pub fn exported_by(&self, host: &str) -> bool {
        self.producers.iter().any(|(_, h)| h == host)
            && self.consumers.iter().any(|(_, h)| h != host)
    }

    /// True when this host must receive the topic (it consumes it, another produces it).
    pub fn imported_by(&self, host: &str) -> bool {
        self.consumers.iter().any(|(_, h)| h == host)
            && self.producers.iter().any(|(_, h)| h != host)
    }
}

/// The checked graph: every topic with its producers and consumers.
#[derive(Debug, Clone, Default)]
pub struct Graph {
    /// Topics by name.
    pub topics: BTreeMap<String, TopicUse>,
}

/// Checks the wiring of a whole deployment (every host). Returns every problem found.
pub fn check(nodes: &[Node<'_>]) -> Result<Graph, Vec<WiringError>> {
    let mut graph = Graph::default();
    let mut errors = Vec::new();
    let mut first_user: BTreeMap<String, String> = BTreeMap::new();
    for node in nodes {
        let uses = node
            .ports
            .outputs()
            .iter()
            .map(|p| (p, true))
            .chain(node.ports.inputs().iter().map(|p| (p, false)));
        for (port, is_output) in uses {
            let name = &port.spec.name;
            let entry = graph
                .topics
                .entry(name.clone())
                .or_insert_with(|| TopicUse {
                    spec: port.spec.clone(),
                    producers: Vec::new(),
                    consumers: Vec::new(),
                });
            let first = first_user
                .entry(name.clone())
                .or_insert_with(|| node.name.to_string())
                .clone();
            if !entry.spec.same_type(&port.spec) {
                let err = WiringError::TypeConflict {
                    topic: name.clone(),
                    first: (first.clone(), entry.spec.type_name),
                    second: (node.name.to_string(), port.spec.type_name),
                };
                if !errors.contains(&err) {
                    errors.push(err);
                }
                continue;
            }
            if entry.spec.kind != port.spec.kind {
                errors.push(WiringError::KindConflict {
                    topic: name.clone(),
                    first,
                    second: node.name.to_string(),
                });
                continue;
            }
            let who = (node.name.to_string(), node.host.to_string());
            if is_output {
                entry.producers.push(who);
            } else {
                entry.consumers.push(who);
            }
        }
    }
    for node in nodes {
        for port in node.ports.inputs().iter().filter(|p| p.required) {
            let name = &port.spec.name;
            let produced = RUNTIME_TOPICS.contains(&name.as_str())
                || graph
                    .topics
                    .get(name)
                    .is_some_and(|t| !t.producers.is_empty());
            if !produced {
                errors.push(WiringError::NoProducer {
                    topic: name.clone(),
                    consumer: node.name.to_string(),
                    type_name: port.spec.type_name,
                });
            }
        }
    }
    if errors.is_empty() {
        Ok(graph)
    } else {
        Err(errors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::topic::Topic;
    use crate::topics::NAV_STATE;

    #[test]
    fn missing_producer_names_the_consumer() {
        let ports = Ports::new().input(&NAV_STATE);
        let errs = check(&[Node {
            name: "controller",
            host: "local",
            ports: &ports,
        }])
        .unwrap_err();
        assert_eq!(
            errs[0].to_string(),
            "actor `controller` reads `nav/state` (NavState), but no actor in the deployment publishes it"
        );
    }

    #[test]
    fn type_conflict_names_both_actors() {
        let a = Ports::new().output(&NAV_STATE);
        let wrong: Topic<crate::msg::VehicleStatus> = Topic::stream("nav/state", 8);
        let b = Ports::new().input(&wrong);
        let errs = check(&[
            Node {
                name: "vehicle",
                host: "local",
                ports: &a,
            },
            Node {
                name: "plotter",
                host: "local",
                ports: &b,
            },
        ])
        .unwrap_err();
        let text = errs[0].to_string();
        assert!(
            text.contains("`vehicle`") && text.contains("`plotter`"),
            "{text}"
        );
        assert!(
            text.contains("NavState") && text.contains("VehicleStatus"),
            "{text}"
        );
    }

    #[test]
    fn crossing_topics_are_found() {
        let a = Ports::new().output(&NAV_STATE);
        let b = Ports::new().input(&NAV_STATE);
        let g = check(&[
            Node {
                name: "vehicle",
                host: "vehicle",
                ports: &a,
            },
            Node {
                name: "console",
                host: "topside",
                ports: &b,
            },
        ])
        .unwrap();
        let t = &g.topics["nav/state"];
        assert!(t.crosses_hosts() && t.exported_by("vehicle") && t.imported_by("topside"));
    }
}
