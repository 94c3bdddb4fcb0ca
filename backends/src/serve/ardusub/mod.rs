//! `aquachat sim-serve --as ardusub`: the simulated BlueROV2 over MAVLink, as ArduSub, for
//! QGroundControl, pymavlink or our own `mavlink` backend in another process. The face's
//! behaviour is in [`face`]; this is its network: a TCP server (ArduSub SITL's
//! `tcp:5760`, several clients at once) or a UDP port (every peer heard in the last ten
//! seconds gets every frame, as BlueOS's mavlink-server serves them).

pub mod face;

use std::collections::HashMap;
use std::io;
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::{Duration, Instant};

use aquachat_runtime::Clock;
use aquachat_runtime::backend::{VehicleBackend, VehicleError};
use mavlink::MavHeader;
use mavlink::dialects::ardupilotmega::MavMessage;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, UdpSocket};
use tokio::sync::{broadcast, mpsc};

use crate::vehicle::mavlink::frames::{FrameReader, encode};
use face::{ArduSubFace, FaceConfig, sim_mode};

/// Where the face listens.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Listen {
    /// A TCP server.
    Tcp(SocketAddr),
    /// A UDP port.
    Udp(SocketAddr),
}

impl Listen {
    /// Reads `tcp:ADDR:PORT` or `udp:ADDR:PORT`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let bad =
            || format!("`{s}`: expected tcp:ADDR:PORT or udp:ADDR:PORT (e.g. tcp:127.0.0.1:5760)");
        let (scheme, addr) = s.split_once(':').ok_or_else(bad)?;
        let addr: SocketAddr = addr.parse().map_err(|_| bad())?;
        match scheme {
            "tcp" => Ok(Listen::Tcp(addr)),
            "udp" => Ok(Listen::Udp(addr)),
            _ => Err(bad()),
        }
    }
}

impl std::fmt::Display for Listen {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Listen::Tcp(a) => write!(f, "tcp:{a}"),
            Listen::Udp(a) => write!(f, "udp:{a}"),
        }
    }
}

/// Why serving stopped.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    /// The port could not be opened.
    #[error("cannot listen on {listen}: {error}")]
    Listen {
        /// Where.
        listen: Listen,
        /// Why.
        error: io::Error,
    },
    /// The simulator failed.
    #[error("the simulated vehicle failed: {0}")]
    Sim(#[from] VehicleError),
}

/// Serves `sim` as ArduSub on `listen`, stepping it at `rate_hz` of `clock`, until `stop`.
/// `ready` is told the address once the port is open (port 0 picks a free one).
pub async fn serve(
    mut sim: Box<dyn VehicleBackend>,
    clock: Clock,
    listen: Listen,
    rate_hz: f64,
    ready: impl FnOnce(SocketAddr),
    stop: impl Future<Output = ()>,
) -> Result<(), ServeError> {
    let (frames_in, mut incoming) = mpsc::channel::<(MavHeader, MavMessage)>(256);
    let (frames_out, _) = broadcast::channel::<Arc<Vec<u8>>>(1024);
    let err = |error| ServeError::Listen { listen, error };
    let local = match listen {
        Listen::Tcp(addr) => {
            let l = TcpListener::bind(addr).await.map_err(err)?;
            let local = l.local_addr().map_err(err)?;
            tokio::spawn(accept(l, frames_in, frames_out.clone()));
            local
        }
        Listen::Udp(addr) => {
            let s = Arc::new(UdpSocket::bind(addr).await.map_err(err)?);
            let local = s.local_addr().map_err(err)?;
            tokio::spawn(datagrams(s, frames_in, frames_out.subscribe()));
            local
        }
    };
    ready(local);
    let mut face = ArduSubFace::new(FaceConfig::default(), clock.now_s());
    let mut header = MavHeader {
        system_id: 1,
        component_id: 1,
        sequence: 0,
    };
    let mut send = |msgs: Vec<MavMessage>| {
        for m in msgs {
            let _ = frames_out.send(Arc::new(encode(header, &m)));
            header.sequence = header.sequence.wrapping_add(1);
        }
    };
    let mut tick = clock.interval(Duration::from_secs_f64(1.0 / rate_hz));
    let mut applied: Option<(bool, bool)> = None;
    // The simulation starts now.
    sim.update(clock.now_s()).await?;
    tokio::pin!(stop);
    loop {
        tokio::select! {
            _ = &mut stop => return Ok(()),
            got = incoming.recv() => {
                let Some((from, msg)) = got else { return Ok(()) };
                send(face.receive(&from, &msg, clock.now_s()));
            }
            now = tick.tick() => {
                let telemetry = sim.update(now).await?;
                send(face.tick(now, &telemetry));
                let c = face.control(&telemetry.nav);
                if applied != Some((c.armed, c.stabilize)) {
                    sim.arm(c.armed).await?;
                    sim.set_mode(sim_mode(&c)).await?;
                    applied = Some((c.armed, c.stabilize));
                }
                sim.command(c.wrench).await?;
            }
        }
    }
}

/// Accepts TCP clients: each reads into `frames_in` and writes every frame sent.
async fn accept(
    listener: TcpListener,
    frames_in: mpsc::Sender<(MavHeader, MavMessage)>,
    frames_out: broadcast::Sender<Arc<Vec<u8>>>,
) {
    loop {
        let Ok((stream, peer)) = listener.accept().await else {
            continue;
        };
        let _ = stream.set_nodelay(true);
        tracing::info!(%peer, "ground station connected");
        let (mut r, mut w) = stream.into_split();
        let frames_in = frames_in.clone();
        let mut out = frames_out.subscribe();
        let writer = tokio::spawn(async move {
            loop {
                match out.recv().await {
                    Ok(bytes) => {
                        if w.write_all(&bytes).await.is_err() {
                            return;
                        }
                    }
                    Err(broadcast::error::RecvError::Lagged(_)) => {}
                    Err(broadcast::error::RecvError::Closed) => return,
                }
            }
        });
        tokio::spawn(async move {
            let mut reader = FrameReader::new();
            let mut buf = vec![0u8; 2048];
            loop {
                match r.read(&mut buf).await {
                    Ok(0) | Err(_) => break,
                    Ok(n) => {
                        reader.push(&buf[..n]);
                        while let Some(frame) = reader.next_frame() {
                            if frames_in.send(frame).await.is_err() {
                                break;
                            }
                        }
                    }
                }
            }
            writer.abort();
            let s = reader.stats();
            tracing::info!(%peer, frames = s.frames, dropped = s.dropped(), "ground station gone");
        });
    }
}

/// A UDP port: frames in from anyone; frames out to every peer heard lately.
async fn datagrams(
    socket: Arc<UdpSocket>,
    frames_in: mpsc::Sender<(MavHeader, MavMessage)>,
    mut out: broadcast::Receiver<Arc<Vec<u8>>>,
) {
    let mut peers: HashMap<SocketAddr, Instant> = HashMap::new();
    let mut buf = vec![0u8; 2048];
    loop {
        tokio::select! {
            got = socket.recv_from(&mut buf) => {
                let Ok((n, from)) = got else { continue };
                peers.insert(from, Instant::now());
                let mut reader = FrameReader::new();
                reader.push(&buf[..n]);
                while let Some(frame) = reader.next_frame() {
                    if frames_in.send(frame).await.is_err() {
                        return;
                    }
                }
            }
            bytes = out.recv() => match bytes {
                Ok(bytes) => {
                    peers.retain(|_, at| at.elapsed() < Duration::from_secs(10));
                    for peer in peers.keys() {
                        let _ = socket.send_to(&bytes, peer).await;
                    }
                }
                Err(broadcast::error::RecvError::Lagged(_)) => {}
                Err(broadcast::error::RecvError::Closed) => return,
            },
        }
    }
}
