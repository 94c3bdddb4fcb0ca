//! The bridge: the topics that cross hosts, between this process's bus and Zenoh.
//!
//! Actors never see it. For each topic this host produces and another host consumes, the
//! bridge subscribes on the local bus and publishes each message, as JSON with Zenoh's
//! `application/json` encoding, on `aquachat/<deployment>/<vehicle>/<topic>`. For each topic
//! this host consumes and another produces, it subscribes on Zenoh and publishes on the local
//! bus; it also takes the [`EXTERNAL_INPUTS`] it consumes from any Zenoh client (a Python
//! plugin sending an operator's command). A message that came in from Zenoh carries the
//! bridge's [`Origin`] on the bus and is never sent back out; Zenoh's own loopback is off
//! (`Locality::Remote` both ways).
//!
//! Snapshot topics (latest-value topics, and streams whose messages are whole states such as
//! `mission/status`) are also answered as queries: a host that starts, or restarts, late
//! asks for the last value of each before its actors start, and so knows where the vehicle is
//! and what it is doing. It asks again when a lost host comes back ([`crate::snapshot`]).

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use aquachat_runtime::bus::{ErasedTopic, Origin};
use aquachat_runtime::config::{ConfigError, ConfigErrors};
use aquachat_runtime::deployment::ClockMode;
use aquachat_runtime::wiring::Graph;
use aquachat_runtime::{Bus, Clock, Deployment, TopicSpec};
use tokio::task::JoinHandle;
use zenoh::Session;
use zenoh::Wait;
use zenoh::bytes::Encoding;
use zenoh::pubsub::Subscriber;
use zenoh::qos::CongestionControl;
use zenoh::sample::Locality;

use crate::config::HostConfig;
use crate::delay::{DelayFigures, DelayStats, stamp};
use crate::keys::Keys;
use crate::link::LinkWatch;
use crate::qos::Qos;
use crate::snapshot::{LastSeen, SnapshotImport, refetch_on_return};

/// Topics that any Zenoh client may send to the host that consumes them, whether or not
/// another host of the deployment produces them: an operator's command and mission orders
/// (resume, abort) from an out-of-process plugin (`examples/zenoh_plugin.py`). Under access
/// control only `command_publishers` may send them.
pub const EXTERNAL_INPUTS: &[&str] = &["mission/command", "mission/control"];

/// The bus origin of messages that came in over Zenoh.
pub const ZENOH_ORIGIN: Origin = Origin(1);

/// What one host's bridge will carry, worked out before anything starts.
#[derive(Debug, Clone)]
pub struct BridgePlan {
    /// This host.
    pub host: String,
    /// The other hosts of the deployment.
    pub peers: Vec<String>,
    /// The key space.
    pub keys: Keys,
    /// This host's Zenoh settings.
    pub config: HostConfig,
    /// Topics sent to other hosts.
    pub exports: Vec<TopicSpec>,
    /// Topics received from other hosts.
    pub imports: Vec<TopicSpec>,
    zenoh: zenoh::Config,
}

impl BridgePlan {
    /// The bridge `host` needs: `None` when the deployment runs on one host only.
    pub fn for_host(
        deployment: &Deployment,
        graph: &Graph,
        host: &str,
    ) -> Result<Option<Self>, ConfigErrors> {
        Self::make(deployment, graph, host, true, true)
    }

    /// Checks `host`'s Zenoh settings as [`BridgePlan::for_host`] would, except that its
    /// password need not be set here, nor (without `here`) its certificate and user files
    /// exist: `aquachat check` may run on another machine than `host`.
    pub fn check(
        deployment: &Deployment,
        graph: &Graph,
        host: &str,
        here: bool,
    ) -> Result<(), ConfigErrors> {
        Self::make(deployment, graph, host, false, here).map(|_| ())
    }

    fn make(
        deployment: &Deployment,
        graph: &Graph,
        host: &str,
        require_secrets: bool,
        check_files: bool,
    ) -> Result<Option<Self>, ConfigErrors> {
        let peers: Vec<String> = deployment
            .hosts()
            .into_iter()
            .filter(|h| h != host)
            .collect();
        if peers.is_empty() {
            return Ok(None);
        }
        let section = deployment.section("hosts").sub(host);
        let file = deployment
            .files()
            .last()
            .map(|p| p.display().to_string())
            .unwrap_or_default();
        if !section.exists() {
            return Err(ConfigError::new(
                file,
                format!("hosts.{host}"),
                format!(
                    "host `{host}` shares topics with {} over Zenoh: it needs a [hosts.{host}] section with its endpoints",
                    peers.join(", ")
                ),
            )
            .into());
        }
        if deployment.clock.mode == ClockMode::Sim {
            return Err(ConfigError::new(
                file,
                "clock.mode",
                "lockstep sim time cannot cross processes: a deployment split across hosts needs mode = \"wall\" (a `factor` above 1 still runs it faster than real time)",
            )
            .into());
        }
        let config = HostConfig::read(&section, check_files)?;
        let keys = Keys::new(&deployment.info.name, &deployment.info.vehicle).map_err(|e| {
            ConfigErrors::from(
                deployment
                    .section("deployment")
                    .error("name", e.to_string()),
            )
        })?;
        let mut exports = Vec::new();
        let mut imports = Vec::new();
        for t in graph.topics.values() {
            if t.exported_by(host) {
                exports.push(t.spec.clone());
            }
            let consumed_here = t.consumers.iter().any(|(_, h)| h == host);
            if t.imported_by(host)
                || (consumed_here && EXTERNAL_INPUTS.contains(&t.spec.name.as_str()))
            {
                imports.push(t.spec.clone());
            }
        }
        let topics: Vec<String> = graph.topics.keys().cloned().collect();
        let zenoh = config.to_zenoh(&section, &keys, &topics, require_secrets)?;
        Ok(Some(Self {
            host: host.to_string(),
            peers,
            keys,
            config,
            exports,
            imports,
            zenoh,
        }))
    }
}

/// Why the bridge could not start.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    /// The Zenoh session did not open (nothing listening, refused credentials ...).
    #[error("host `{host}`: cannot open the Zenoh session ({endpoints}): {reason}")]
    Open {
        /// This host.
        host: String,
        /// Its endpoints, for the message.
        endpoints: String,
        /// Zenoh's words.
        reason: String,
    },
    /// A publisher, subscriber, queryable or token could not be declared.
    #[error("cannot declare the Zenoh {what} on `{key}`: {reason}")]
    Declare {
        /// What.
        what: &'static str,
        /// Its key.
        key: String,
        /// Zenoh's words.
        reason: String,
    },
    /// The other hosts did not show up within `connect_timeout_s`.
    #[error(
        "host `{host}`: {missing} did not come up within {timeout_s} s (connect_timeout_s in [hosts.{host}])"
    )]
    PeersMissing {
        /// This host.
        host: String,
        /// The hosts not seen.
        missing: String,
        /// How long it waited.
        timeout_s: f64,
    },
    /// Zenoh, and the bridge's blocking puts, need a multi-thread tokio runtime.
    #[error("the Zenoh bridge needs a multi-thread tokio runtime")]
    Runtime,
    /// The local bus refused a topic.
    #[error(transparent)]
    Bus(#[from] aquachat_runtime::BusError),
}

/// A running bridge. Dropping it stops forwarding; [`Bridge::close`] also says goodbye to the
/// other hosts at once (instead of letting their lease run out).
pub struct Bridge {
    session: Session,
    host: String,
    tasks: Vec<JoinHandle<()>>,
    subscribers: Vec<Subscriber<()>>,
    /// Cleared at close: the bus taps stop putting.
    open: Arc<AtomicBool>,
    delays: Arc<DelayStats>,
    link: LinkWatch,
}

impl Bridge {
    /// Opens the session, starts forwarding, announces this host and fetches the last state of
    /// every imported snapshot topic. Call it before the actors start: their subscriptions see
    /// the fetched state, and nothing they publish is missed.
    ///
    /// With `wait_for_peers` (a host that sends commands), it first waits until every other
    /// host is reachable, for at most `connect_timeout_s`: a plan sent before the vehicle's
    /// subscriptions are known would be lost.
    pub async fn start(
        plan: BridgePlan,
        bus: &Bus,
        clock: &Clock,
        wait_for_peers: bool,
    ) -> Result<Self, BridgeError> {
        let BridgePlan {
            host,
            peers,
            keys,
            config,
            exports,
            imports,
            zenoh,
        } = plan;
        if tokio::runtime::Handle::current().runtime_flavor()
            != tokio::runtime::RuntimeFlavor::MultiThread
        {
            return Err(BridgeError::Runtime);
        }
        let endpoints = config
            .listen
            .iter()
            .map(|e| format!("listen {e}"))
            .chain(config.connect.iter().map(|e| format!("connect {e}")))
            .collect::<Vec<_>>()
            .join(", ");
        let session = zenoh::open(zenoh).await.map_err(|e| BridgeError::Open {
            host: host.clone(),
            endpoints,
            reason: e.to_string(),
        })?;
        let delays = Arc::new(DelayStats::for_hosts(&peers));
        let mut tasks = Vec::new();
        let mut subscribers = Vec::new();
        let open = Arc::new(AtomicBool::new(true));
        for spec in &exports {
            tasks.extend(export(&session, bus, spec, &keys, &host, open.clone()).await?);
        }
        let mut snapshots = Vec::new();
        for spec in &imports {
            let seen = spec.snapshot.then(|| Arc::new(LastSeen::default()));
            subscribers
                .push(import(&session, bus, spec, &keys, delays.clone(), seen.clone()).await?);
            if let Some(seen) = seen {
                snapshots.push(SnapshotImport {
                    entry: bus.entry(spec)?,
                    key: keys.topic(&spec.name),
                    seen,
                });
            }
        }
        // Before the link watch starts, so that no return of a host is missed.
        let links = bus.subscribe(&aquachat_runtime::topics::SYSTEM_LINK)?;
        let link = LinkWatch::start(&session, bus, clock, &keys, &host, &peers).await?;
        tracing::info!(%host, waiting_for = %peers.join(", "), "Zenoh session open");
        if wait_for_peers {
            wait_for(&link, &host, &peers, config.connect_timeout()).await?;
        }
        let query_timeout = std::time::Duration::from_secs_f64(config.query_timeout_s);
        let mut replayed = 0;
        for s in &snapshots {
            replayed += s.fetch(&session, query_timeout).await.delivered;
        }
        if !snapshots.is_empty() {
            tasks.push(refetch_on_return(
                session.clone(),
                host.clone(),
                links,
                snapshots,
                query_timeout,
            ));
        }
        tracing::info!(
            %host,
            exports = exports.len(),
            imports = imports.len(),
            replayed,
            zid = %session.zid(),
            "Zenoh bridge up"
        );
        Ok(Self {
            session,
            host,
            tasks,
            subscribers,
            open,
            delays,
            link,
        })
    }

    /// One-way delays of the messages received, by sending host.
    pub fn delays(&self) -> std::collections::BTreeMap<String, DelayFigures> {
        self.delays.figures()
    }

    /// The Zenoh session, for what the bridge does not carry (a plugin's own keys).
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// What tells the other hosts this one is here: run it between this host's actors
    /// subscribing and their first message ([`aquachat_runtime::Supervisor::start_with`]).
    pub fn announcer(&self) -> crate::link::Announcer {
        self.link.announcer()
    }

    /// Sends what the actors said last, stops forwarding and closes the session.
    pub async fn close(mut self) {
        // The reliable exports may still hold the statuses of a shutdown: a moment for them.
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
        self.stop_forwarding();
        for s in std::mem::take(&mut self.subscribers) {
            if let Err(e) = s.undeclare().await {
                tracing::debug!(error = %e, "Zenoh subscriber did not undeclare");
            }
        }
        if let Err(e) = self.session.close().await {
            tracing::warn!(host = %self.host, error = %e, "Zenoh session did not close cleanly");
        }
    }

    fn stop_forwarding(&self) {
        self.open.store(false, Ordering::Release);
        for t in &self.tasks {
            t.abort();
        }
        self.link.stop();
    }
}

impl Drop for Bridge {
    /// Dropped without [`Bridge::close`]: forwarding stops (the session closes when its last
    /// handle goes; the other hosts then see this one leave).
    fn drop(&mut self) {
        self.stop_forwarding();
    }
}

async fn export(
    session: &Session,
    bus: &Bus,
    spec: &TopicSpec,
    keys: &Keys,
    host: &str,
    open: Arc<AtomicBool>,
) -> Result<Vec<JoinHandle<()>>, BridgeError> {
    let entry = bus.entry(spec)?;
    let key = keys.topic(&spec.name);
    let qos = Qos::for_topic(&spec.name);
    let publisher = session
        .declare_publisher(key.clone())
        .encoding(Encoding::APPLICATION_JSON)
        .congestion_control(qos.congestion)
        .priority(qos.priority)
        .express(qos.express)
        .allowed_destination(Locality::Remote)
        .await
        .map_err(|e| declare_error("publisher", &key, e))?;
    let last: Arc<Mutex<Option<Vec<u8>>>> = Arc::default();
    let mut tasks = Vec::new();
    if spec.snapshot {
        tasks.push(answer_queries(session, &key, last.clone()).await?);
    }
    let host = host.to_string();
    let snapshot = spec.snapshot;
    // Real-time traffic is put from the publishing actor's own thread: a put that may drop
    // never blocks, and a task in between would cost a thread wake-up per message. Reliable
    // traffic may block on a congested link, so a task of its own takes that wait.
    if qos.congestion == CongestionControl::Drop {
        entry.tap_json(
            Some(ZENOH_ORIGIN),
            Box::new(move |json| {
                // The tap outlives a closed bridge on the bus; it must go quiet then.
                if !open.load(Ordering::Acquire) {
                    return;
                }
                if snapshot && let Ok(mut l) = last.lock() {
                    *l = Some(json.clone());
                }
                if let Err(e) = publisher.put(json).attachment(stamp(&host)).wait() {
                    tracing::warn!(key = %publisher.key_expr(), error = %e, "Zenoh put failed");
                }
            }),
        );
        return Ok(tasks);
    }
    // Subscribe now, before the actors start, so their first messages are not missed.
    let mut local = entry.subscribe_json(Some(ZENOH_ORIGIN));
    tasks.push(tokio::spawn(async move {
        while let Some(json) = local.recv().await {
            if snapshot && let Ok(mut l) = last.lock() {
                *l = Some(json.clone());
            }
            // A reliable put blocks while the link is congested (Zenoh's put is synchronous
            // under its future): tell tokio, so the other tasks of this worker move on.
            let put =
                tokio::task::block_in_place(|| publisher.put(json).attachment(stamp(&host)).wait());
            if let Err(e) = put {
                tracing::warn!(key = %publisher.key_expr(), error = %e, "Zenoh put failed");
            }
        }
    }));
    Ok(tasks)
}

async fn answer_queries(
    session: &Session,
    key: &str,
    last: Arc<Mutex<Option<Vec<u8>>>>,
) -> Result<JoinHandle<()>, BridgeError> {
    let queryable = session
        .declare_queryable(key.to_string())
        .allowed_origin(Locality::Remote)
        .await
        .map_err(|e| declare_error("queryable", key, e))?;
    Ok(tokio::spawn(async move {
        while let Ok(query) = queryable.recv_async().await {
            let value = last.lock().ok().and_then(|l| l.clone());
            if let Some(json) = value {
                let reply = query
                    .reply(queryable.key_expr().clone(), json)
                    .encoding(Encoding::APPLICATION_JSON);
                if let Err(e) = reply.await {
                    tracing::debug!(error = %e, "query reply failed");
                }
            }
        }
    }))
}

/// Subscribes on Zenoh and publishes what arrives on the bus from Zenoh's own callback: the
/// bus never blocks, so there is no need for a task (and a thread wake-up) in between.
async fn import(
    session: &Session,
    bus: &Bus,
    spec: &TopicSpec,
    keys: &Keys,
    delays: Arc<DelayStats>,
    seen: Option<Arc<LastSeen>>,
) -> Result<Subscriber<()>, BridgeError> {
    let entry = bus.entry(spec)?;
    let key = keys.topic(&spec.name);
    let refused = AtomicU64::new(0);
    session
        .declare_subscriber(key.clone())
        .allowed_origin(Locality::Remote)
        .callback(move |sample| {
            if let Some(a) = sample.attachment() {
                delays.record(&a.to_bytes());
            }
            let json = sample.payload().to_bytes();
            match &seen {
                Some(seen) => seen.live(&*entry, &json, &refused),
                None => {
                    deliver(&*entry, &json, &refused);
                }
            }
        })
        .await
        .map_err(|e| declare_error("subscriber", &key, e))
}

/// Publishes a message from Zenoh on the local bus; one that does not decode as the topic's
/// type is dropped (and said so, sparingly): a foreign client's mistake must not reach actors.
/// Says whether it was published.
pub(crate) fn deliver(entry: &dyn ErasedTopic, json: &[u8], refused: &AtomicU64) -> bool {
    let Err(e) = entry.publish_json(json, ZENOH_ORIGIN) else {
        return true;
    };
    let refused = refused.fetch_add(1, Ordering::Relaxed) + 1;
    if refused.is_power_of_two() {
        tracing::warn!(
            topic = %entry.spec().name,
            type_name = entry.spec().type_name,
            error = %e,
            refused,
            "message from Zenoh is not a valid {}; dropped",
            entry.spec().type_name
        );
    }
    false
}

async fn wait_for(
    link: &LinkWatch,
    host: &str,
    peers: &[String],
    timeout: Option<std::time::Duration>,
) -> Result<(), BridgeError> {
    let all_up = link.all_up(peers);
    tokio::pin!(all_up);
    let started = std::time::Instant::now();
    let mut said = false;
    loop {
        let step = std::time::Duration::from_secs(2);
        let wait = match timeout {
            Some(t) => step.min(t.saturating_sub(started.elapsed())),
            None => step,
        };
        if tokio::time::timeout(wait, &mut all_up).await.is_ok() {
            return Ok(());
        }
        let up = link.up();
        let missing: Vec<&str> = peers
            .iter()
            .filter(|p| !up.contains(p))
            .map(String::as_str)
            .collect();
        if let Some(t) = timeout
            && started.elapsed() >= t
        {
            return Err(BridgeError::PeersMissing {
                host: host.to_string(),
                missing: missing.join(", "),
                timeout_s: t.as_secs_f64(),
            });
        }
        if !said {
            tracing::info!(%host, waiting_for = %missing.join(", "), "waiting for the other hosts");
            said = true;
        }
    }
}

fn declare_error(what: &'static str, key: &str, e: zenoh::Error) -> BridgeError {
    BridgeError::Declare {
        what,
        key: key.to_string(),
        reason: e.to_string(),
    }
}
