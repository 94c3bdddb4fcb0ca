//! `aquachat sim-serve --as blueye`: the simulated vehicle as a Blueye drone, on the drone's
//! fixed ports of one address (HTTP 80, ZeroMQ 5555 telemetry, 5556 requests, 5557
//! control), for Blueye's SDK and app or our own `blueye` backend in another process. The
//! drone's behaviour is in [`face`]; this is its network and its loop. Port 80 wants an
//! address of its own (on Linux every 127.x.y.z is loopback: 127.0.0.2 by default).

pub mod face;

use std::io;
use std::net::IpAddr;
use std::time::Duration;

use aquachat_runtime::Clock;
use aquachat_runtime::backend::{VehicleBackend, VehicleError};
use aquachat_runtime::msg::VehicleMode;
use bytes::Bytes;
use http_body_util::Full;
use hyper::body::Incoming;
use hyper::{Request, Response, StatusCode};
use hyper_util::rt::TokioIo;
use tokio::net::TcpListener;
use zeromq::{PubSocket, RepSocket, Socket, SocketRecv, SocketSend, SubSocket, ZmqMessage};

use crate::vehicle::blueye::proto;
use face::{BlueyeFace, Frames};

/// Why serving stopped.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    /// A port could not be opened.
    #[error("cannot listen on {what}: {error}")]
    Listen {
        /// Which port.
        what: String,
        /// Why.
        error: String,
    },
    /// The simulator failed.
    #[error("the simulated vehicle failed: {0}")]
    Sim(#[from] VehicleError),
}

/// What the drone says it is, on `GET /diagnostics/drone_info`.
fn drone_info() -> String {
    serde_json::json!({
        "sw_version": "4.4.1-aquachat-sim",
        "serial_number": "AQUASIM0001",
        "hardware_id": "aquachat-simulated-bluerov2",
        "manufacturer": "AquaChat (a simulated BlueROV2 in a Blueye's clothes)",
        "model_name": "X3",
        "model_description": "simulated",
        "operating_system": "blunux",
        "features": "",
        "depth_sensor": "simulated",
    })
    .to_string()
}

/// Serves `sim` as a Blueye drone on `address`, stepping it at `rate_hz` of `clock`, until
/// `stop`; `ready` is told once every port is open.
pub async fn serve(
    mut sim: Box<dyn VehicleBackend>,
    clock: Clock,
    address: IpAddr,
    rate_hz: f64,
    ready: impl FnOnce(),
    stop: impl Future<Output = ()>,
) -> Result<(), ServeError> {
    let listen = |what: &str, e: &dyn std::fmt::Display| ServeError::Listen {
        what: format!("{what} of {address}"),
        error: e.to_string(),
    };
    let web = TcpListener::bind((address, 80))
        .await
        .map_err(|e| listen("HTTP port 80", &e))?;
    tokio::spawn(serve_http(web));
    let mut telemetry_out = PubSocket::new();
    telemetry_out
        .bind(&format!("tcp://{address}:5555"))
        .await
        .map_err(|e| listen("telemetry port 5555", &e))?;
    let mut requests = RepSocket::new();
    requests
        .bind(&format!("tcp://{address}:5556"))
        .await
        .map_err(|e| listen("request port 5556", &e))?;
    let mut controls = SubSocket::new();
    controls
        .bind(&format!("tcp://{address}:5557"))
        .await
        .map_err(|e| listen("control port 5557", &e))?;
    controls
        .subscribe("")
        .await
        .map_err(|e| listen("control port 5557", &e))?;
    ready();
    let mut face = BlueyeFace::new();
    let mut tick = clock.interval(Duration::from_secs_f64(1.0 / rate_hz));
    // A Blueye is passively stable and always ready: armed, its attitude held.
    sim.arm(true).await?;
    sim.set_mode(VehicleMode::Stabilize).await?;
    let mut latest = sim.update(clock.now_s()).await?;
    tokio::pin!(stop);
    loop {
        tokio::select! {
            _ = &mut stop => return Ok(()),
            req = requests.recv() => {
                let reply = match req {
                    Ok(m) => match split(&m) {
                        Some((name, body)) => face.request(&name, &body, clock.now_s(), &latest),
                        None => [Vec::from(&b"blueye.protocol.Empty"[..]), Vec::new()],
                    },
                    Err(e) => {
                        tracing::warn!(error = %e, "request socket failed");
                        continue;
                    }
                };
                if let Err(e) = requests.send(to_message(reply)).await {
                    tracing::warn!(error = %e, "reply not sent");
                }
            }
            ctrl = controls.recv() => {
                if let Ok(m) = ctrl
                    && let Some((name, body)) = split(&m)
                {
                    face.control(&name, &body, clock.now_s());
                }
            }
            now = tick.tick() => {
                latest = sim.update(now).await?;
                for frames in face.tick(now, &latest) {
                    // Nobody subscribed is no error.
                    let _ = telemetry_out.send(to_message(frames)).await;
                }
                sim.command(face.demand(&latest.nav)).await?;
            }
        }
    }
}

/// A message's name (without the package) and body; `None` for what is not two frames.
fn split(m: &ZmqMessage) -> Option<(String, Vec<u8>)> {
    let name = proto::name_of(m.get(0)?)?.to_string();
    Some((name, m.get(1).map(|b| b.to_vec()).unwrap_or_default()))
}

fn to_message([name, body]: Frames) -> ZmqMessage {
    let mut m = ZmqMessage::from(Bytes::from(name));
    m.push_back(Bytes::from(body));
    m
}

/// The drone's web server on `listener` (port 80): its info, and 404 for anything else.
pub async fn serve_http(listener: TcpListener) {
    loop {
        let Ok((stream, _)) = listener.accept().await else {
            continue;
        };
        tokio::spawn(async move {
            let service = hyper::service::service_fn(|req: Request<Incoming>| async move {
                let (status, body) = if req.uri().path() == "/diagnostics/drone_info" {
                    (StatusCode::OK, drone_info())
                } else {
                    (StatusCode::NOT_FOUND, String::new())
                };
                Response::builder()
                    .status(status)
                    .header("content-type", "application/json")
                    .body(Full::new(Bytes::from(body)))
                    .map_err(io::Error::other)
            });
            let _ = hyper::server::conn::http1::Builder::new()
                .serve_connection(TokioIo::new(stream), service)
                .await;
        });
    }
}
