//! `[vehicle.mavlink]`: where the vehicle is and how to fly it.

use std::fmt;

use aquachat_runtime::msg::VehicleMode;
use aquachat_runtime::site::BasePose;
use serde::Deserialize;

/// `[vehicle.mavlink]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MavlinkConfig {
    /// Where the vehicle is (see [`Connection`]): `udpin:0.0.0.0:14550`,
    /// `udpout:192.168.2.2:14550`, `tcpout:127.0.0.1:5777`, `serial:/dev/ttyACM0:115200`.
    pub connection: String,
    /// Our system id. ArduSub takes pilot input only from its ground station's id
    /// (`MAV_GCS_SYSID`, `SYSID_MYGCS` before 4.7), 255 by default: MANUAL_CONTROL from any
    /// other id is dropped without a word.
    pub gcs_sysid: u8,
    /// Our component id: 25 (`MAV_COMP_ID_USER1`), beside QGroundControl's 190.
    pub gcs_compid: u8,
    /// The vehicle's system id.
    pub target_sysid: u8,
    /// The autopilot's component id.
    pub target_compid: u8,
    /// The mode AquaChat flies in (`stabilize`: roll and pitch held level by ArduSub, the
    /// controller does the rest; `manual`: thrust only).
    pub mode: VehicleMode,
    /// Pilot input sent at least this often, Hz (ArduSub disarms after 3 s without it; 10 or
    /// more).
    pub manual_control_hz: f64,
    /// Attitude, depth and position asked of the autopilot at this rate, Hz. The rates are
    /// the autopilot's, shared by every ground station on its link (QGroundControl's too);
    /// 0 leaves them as they are (ArduSub sends attitude and depth at 10 Hz by default).
    pub telemetry_hz: f64,
    /// Nothing heard from the vehicle for this long is a lost link, s (at most 60): reported
    /// within this and one update of the vehicle actor. Attitude or depth not heard for this
    /// long is no navigation, and a heartbeat not heard for a second longer a lost link.
    pub link_timeout_s: f64,
    /// An arming or mode command unanswered for this long is sent again (three tries), s (at
    /// most 10).
    pub ack_timeout_s: f64,
    /// Where the vehicle's position comes from: `none` (depth and heading only, ArduSub
    /// without a DVL) or `local_position_ned` (a DVL or an acoustic positioning system feeds
    /// ArduSub's EKF).
    pub position: PositionSource,
    /// Where LOCAL_POSITION_NED's origin lies in the site's frame (its heading too: the
    /// vehicle's north may be the site's north or not); the site's origin when absent.
    pub local_origin: Option<BasePose>,
    /// Depth rating of the vehicle, m (a BlueROV2: 100 m with acrylic tubes, 300 m with
    /// aluminium).
    pub depth_rating_m: f64,
}

/// Where ArduSub's horizontal position comes from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PositionSource {
    /// None: depth and heading only.
    #[default]
    None,
    /// LOCAL_POSITION_NED, which ArduSub sends only with a position estimate.
    LocalPositionNed,
}

impl Default for MavlinkConfig {
    fn default() -> Self {
        Self {
            connection: "udpin:0.0.0.0:14550".into(),
            gcs_sysid: 255,
            gcs_compid: 25,
            target_sysid: 1,
            target_compid: 1,
            mode: VehicleMode::Stabilize,
            manual_control_hz: 20.0,
            telemetry_hz: 25.0,
            link_timeout_s: 1.5,
            ack_timeout_s: 1.0,
            position: PositionSource::None,
            local_origin: None,
            depth_rating_m: 100.0,
        }
    }
}

/// A parsed `connection`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Connection {
    /// Listen for the vehicle's datagrams on this address; answer whoever sent the last.
    UdpIn(String),
    /// Send datagrams to this host and port, and hear the answers.
    UdpOut(String),
    /// Connect to a TCP server (BlueOS's internal link, ArduSub SITL, `sim-serve`).
    TcpOut(String),
    /// A serial port (USB to the flight controller) at a baud rate.
    Serial {
        /// Device path.
        path: String,
        /// Baud rate.
        baud: u32,
    },
}

impl fmt::Display for Connection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Connection::UdpIn(a) => write!(f, "udpin:{a}"),
            Connection::UdpOut(a) => write!(f, "udpout:{a}"),
            Connection::TcpOut(a) => write!(f, "tcpout:{a}"),
            Connection::Serial { path, baud } => write!(f, "serial:{path}:{baud}"),
        }
    }
}

impl Connection {
    /// Reads `udpin:ADDR:PORT`, `udpout:HOST:PORT`, `tcpout:HOST:PORT` or
    /// `serial:PATH:BAUD`; the error says what was expected.
    pub fn parse(s: &str) -> Result<Self, String> {
        let expected =
            "expected udpin:ADDR:PORT, udpout:HOST:PORT, tcpout:HOST:PORT or serial:PATH:BAUD";
        let Some((scheme, rest)) = s.split_once(':') else {
            return Err(format!("`{s}`: {expected}"));
        };
        let host_port = |rest: &str| -> Result<String, String> {
            match rest.rsplit_once(':') {
                Some((host, port)) if !host.is_empty() && port.parse::<u16>().is_ok() => {
                    Ok(rest.to_string())
                }
                _ => Err(format!("`{s}`: `{rest}` is not HOST:PORT ({expected})")),
            }
        };
        match scheme {
            "udpin" => Ok(Connection::UdpIn(host_port(rest)?)),
            "udpout" => Ok(Connection::UdpOut(host_port(rest)?)),
            "tcpout" => Ok(Connection::TcpOut(host_port(rest)?)),
            "serial" => match rest.rsplit_once(':') {
                Some((path, baud)) if !path.is_empty() => match baud.parse::<u32>() {
                    Ok(baud) if baud > 0 => Ok(Connection::Serial {
                        path: path.to_string(),
                        baud,
                    }),
                    _ => Err(format!("`{s}`: `{baud}` is not a baud rate")),
                },
                _ => Err(format!("`{s}`: {expected}")),
            },
            other => Err(format!("`{s}`: unknown link `{other}`; {expected}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn connection_strings_parse_and_mistakes_say_what_was_expected() {
        assert_eq!(
            Connection::parse("udpin:0.0.0.0:14550"),
            Ok(Connection::UdpIn("0.0.0.0:14550".into()))
        );
        assert_eq!(
            Connection::parse("tcpout:127.0.0.1:5777").map(|c| c.to_string()),
            Ok("tcpout:127.0.0.1:5777".into())
        );
        assert_eq!(
            Connection::parse("serial:/dev/ttyACM0:115200"),
            Ok(Connection::Serial {
                path: "/dev/ttyACM0".into(),
                baud: 115200
            })
        );
        for bad in [
            "udp:1.2.3.4:5",
            "udpout:host",
            "tcpout::80",
            "serial:/dev/x:fast",
            "14550",
        ] {
            let e = Connection::parse(bad).unwrap_err();
            assert!(
                e.contains(bad) && e.contains("expected") || e.contains("baud"),
                "{e}"
            );
        }
    }
}
