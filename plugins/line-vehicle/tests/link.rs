//! The example backend over a real TCP link, against a vehicle played by the test: telemetry
//! read and converted, the wrench sent in the vehicle's terms, a silent vehicle a lost link,
//! and the link back without a restart.

use std::time::Duration;

use aquachat_runtime::backend::VehicleError;
use aquachat_runtime::msg::Wrench;
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{Clock, Deployment, Registry};
use tokio::io::{AsyncBufReadExt, AsyncWriteExt, BufReader};
use tokio::net::TcpListener;

const SITE: &str = r#"
[deployment]
name = "line"
[clock]
mode = "wall"
[world]
base = { x = 0.0, y = 0.0 }
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
vehicle = { kind = "vehicle" }
"#;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_line_vehicle_is_read_commanded_lost_and_found_again() {
    let listener = TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let port = listener.local_addr().expect("address").port();
    let text =
        format!("{SITE}\n[vehicle.line]\naddress = \"127.0.0.1:{port}\"\nlink_timeout_s = 1.0\n");
    let deployment = Deployment::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let mut registry = Registry::new();
    aquachat_plugin_line_vehicle::register(&mut registry);
    let clock = Clock::wall(1.0);
    let at = deployment.section("vehicle");
    let mut backend = registry
        .vehicle(
            "line",
            &at.sub("backend"),
            &BackendInit {
                owner: "vehicle",
                config: at.sub("line"),
                site: &deployment.site,
                seed: 0,
                clock: clock.clone(),
            },
        )
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(backend.capabilities().navigation != aquachat_runtime::site::Navigation::Position);
    backend.connect().await.expect("connect");
    let e = backend
        .update(clock.now_s())
        .await
        .expect_err("nothing heard yet");
    assert!(matches!(e, VehicleError::Connecting(_)), "{e}");

    // The vehicle: telemetry at 20 Hz, and the first command it hears.
    let (stream, _) = listener.accept().await.expect("the backend connects");
    let (r, mut w) = stream.into_split();
    let talker = tokio::spawn(async move {
        for _ in 0..20 {
            let line = "{\"depth_m\": 2.5, \"heading_deg\": 90.0, \"armed\": true}\nnot json\n";
            if w.write_all(line.as_bytes()).await.is_err() {
                return;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        // Then silent, the connection still open.
        tokio::time::sleep(Duration::from_secs(3)).await;
    });
    tokio::time::sleep(Duration::from_millis(300)).await;
    let t = backend.update(clock.now_s()).await.expect("telemetry");
    assert_eq!(t.nav.position.z, 2.5);
    assert!(
        (t.nav.attitude.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
        "degrees to radians"
    );
    assert!(t.status.armed && !t.nav.position_known);

    backend.arm(true).await.expect("arm");
    let down = Wrench {
        heave: 0.5,
        ..Wrench::ZERO
    };
    backend.command(down).await.expect("command");
    let mut lines = BufReader::new(r).lines();
    let said = loop {
        let line = lines.next_line().await.expect("read").expect("a line");
        let v: serde_json::Value = serde_json::from_str(&line).expect("json");
        if v["heave"] != 0.0 {
            break v;
        }
    };
    assert_eq!(said["heave"], -0.5, "its heave is up positive: {said}");
    assert_eq!(said["armed"], true);

    // Silent for longer than the timeout: a lost link, said as such.
    tokio::time::sleep(Duration::from_millis(2000)).await;
    let lost = backend.update(clock.now_s()).await.expect_err("lost");
    assert!(
        matches!(lost, VehicleError::Link(_)) && lost.is_link(),
        "{lost}"
    );
    talker.abort();
    drop(lines);

    // The vehicle comes back: the backend connects again by itself.
    let (stream, _) = tokio::time::timeout(Duration::from_secs(5), listener.accept())
        .await
        .expect("reconnected within 5 s")
        .expect("accept");
    let (r, mut w) = stream.into_split();
    w.write_all(b"{\"depth_m\": 4.0, \"heading_deg\": -90.0}\n")
        .await
        .expect("write");
    tokio::time::sleep(Duration::from_millis(200)).await;
    let back = backend.update(clock.now_s()).await.expect("back");
    assert_eq!(back.nav.position.z, 4.0);
    // The vehicle back hears the command without a new one: zero, since the link was lost.
    let mut lines = BufReader::new(r).lines();
    let said = tokio::time::timeout(Duration::from_secs(1), lines.next_line())
        .await
        .expect("a command within a second")
        .expect("read")
        .expect("a line");
    let said: serde_json::Value = serde_json::from_str(&said).expect("json");
    assert_eq!(
        (said["heave"].as_f64(), said["armed"].as_bool()),
        (Some(0.0), Some(true)),
        "{said}"
    );
}
