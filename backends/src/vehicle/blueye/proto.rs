//! The messages of Blueye's protocol v3 that AquaChat uses, written here from their published
//! field numbers (those of the `blueye.protocol` 3.5.0 package, checked against Blueye's
//! ProtocolDefinitions): not generated from, nor copied out of, Blueye's LGPL `.proto` files.
//! Every message travels as two ZeroMQ frames: its full name (`blueye.protocol.DepthTel`) and
//! its protobuf bytes (empty for a message of defaults).
//!
//! Units as the drone sends them: depth in metres below the surface, attitude in degrees
//! (-180..180, yaw a compass heading, clockwise), battery level 0..1. Motion input: surge
//! forward, sway right, heave **down**, yaw **clockwise**, each -1..1. (The `.proto`'s comment
//! on yaw, "left (positive)", is from 2021 and was corrected in `blueye.protocol` 3.5.0; the
//! SDK's own code and docs say clockwise. Pinned in `convert`'s tests.)

/// The package prefix of every message name on the wire.
pub const PACKAGE: &str = "blueye.protocol.";

/// A message with its name on the wire.
pub trait Named: prost::Message + Default {
    /// The name after the package (`DepthTel`).
    const NAME: &'static str;
}

macro_rules! named {
    ($($t:ident),* $(,)?) => { $(impl Named for $t { const NAME: &'static str = stringify!($t); })* };
}

// ---- Shared parts -------------------------------------------------------------------------

/// `google.protobuf.Timestamp`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct Timestamp {
    /// Seconds since the Unix epoch.
    #[prost(int64, tag = "1")]
    pub seconds: i64,
    /// Nanoseconds.
    #[prost(int32, tag = "2")]
    pub nanos: i32,
}

/// `google.protobuf.Any`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct Any {
    /// `type.googleapis.com/blueye.protocol.<Name>`.
    #[prost(string, tag = "1")]
    pub type_url: String,
    /// The message's bytes.
    #[prost(bytes = "vec", tag = "2")]
    pub value: Vec<u8>,
}

/// `SystemTime`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct SystemTime {
    /// Unix time.
    #[prost(message, optional, tag = "1")]
    pub unix_timestamp: Option<Timestamp>,
}

/// `ClientInfo`: who a client is.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ClientInfo {
    /// Kind of client (`SDK`, `Blueye App`).
    #[prost(string, tag = "1")]
    pub r#type: String,
    /// Its version.
    #[prost(string, tag = "2")]
    pub version: String,
    /// Device type.
    #[prost(string, tag = "3")]
    pub device_type: String,
    /// Platform.
    #[prost(string, tag = "4")]
    pub platform: String,
    /// Platform version.
    #[prost(string, tag = "5")]
    pub platform_version: String,
    /// Name.
    #[prost(string, tag = "6")]
    pub name: String,
    /// An observer never takes control.
    #[prost(bool, tag = "7")]
    pub is_observer: bool,
}

/// `ConnectedClient`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ConnectedClient {
    /// Its id.
    #[prost(uint32, tag = "1")]
    pub client_id: u32,
    /// Who it is.
    #[prost(message, optional, tag = "2")]
    pub client_info: Option<ClientInfo>,
}

// ---- Requests and replies (port 5556) ------------------------------------------------------

/// `PingReq`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct PingReq {}
/// `PingRep`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct PingRep {}

/// `ConnectClientReq`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ConnectClientReq {
    /// Who connects.
    #[prost(message, optional, tag = "1")]
    pub client_info: Option<ClientInfo>,
}

/// `ConnectClientRep`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ConnectClientRep {
    /// The id given to the new client.
    #[prost(uint32, tag = "1")]
    pub client_id: u32,
    /// The client in control (0: none).
    #[prost(uint32, tag = "2")]
    pub client_id_in_control: u32,
    /// Everyone connected.
    #[prost(message, repeated, tag = "3")]
    pub connected_clients: Vec<ConnectedClient>,
}

/// `DisconnectClientReq`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct DisconnectClientReq {
    /// The client to drop.
    #[prost(uint32, tag = "1")]
    pub client_id: u32,
}

/// `DisconnectClientRep`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct DisconnectClientRep {
    /// The client in control afterwards (0: none).
    #[prost(uint32, tag = "1")]
    pub client_id_in_control: u32,
    /// Everyone connected afterwards.
    #[prost(message, repeated, tag = "2")]
    pub connected_clients: Vec<ConnectedClient>,
}

/// `SyncTimeReq`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct SyncTimeReq {
    /// The time to set.
    #[prost(message, optional, tag = "1")]
    pub time: Option<SystemTime>,
}

/// `SyncTimeRep`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct SyncTimeRep {
    /// Set.
    #[prost(bool, tag = "1")]
    pub success: bool,
}

/// `SetPubFrequencyReq`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct SetPubFrequencyReq {
    /// Message name without the package (`DepthTel`).
    #[prost(string, tag = "1")]
    pub message_type: String,
    /// Hz, at most 100.
    #[prost(float, tag = "2")]
    pub frequency: f32,
}

/// `SetPubFrequencyRep`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct SetPubFrequencyRep {
    /// The name was known and the rate taken.
    #[prost(bool, tag = "1")]
    pub success: bool,
}

/// `GetTelemetryReq`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct GetTelemetryReq {
    /// Message name without the package.
    #[prost(string, tag = "1")]
    pub message_type: String,
}

/// `GetTelemetryRep`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct GetTelemetryRep {
    /// The newest of that message, empty when there is none.
    #[prost(message, optional, tag = "1")]
    pub payload: Option<Any>,
}

// ---- Control (port 5557) -------------------------------------------------------------------

/// `MotionInput`: -1..1 on each axis (see the module docs for the signs).
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct MotionInput {
    /// Forward.
    #[prost(float, tag = "1")]
    pub surge: f32,
    /// Right.
    #[prost(float, tag = "2")]
    pub sway: f32,
    /// Down.
    #[prost(float, tag = "3")]
    pub heave: f32,
    /// Clockwise.
    #[prost(float, tag = "4")]
    pub yaw: f32,
    /// Slower, 0..1.
    #[prost(float, tag = "5")]
    pub slow: f32,
    /// Faster, 0..1.
    #[prost(float, tag = "6")]
    pub boost: f32,
}

/// `MotionInputCtrl`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct MotionInputCtrl {
    /// The input.
    #[prost(message, optional, tag = "1")]
    pub motion_input: Option<MotionInput>,
}

/// `ConnectionDuration`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ConnectionDuration {
    /// Seconds since the client connected.
    #[prost(int32, tag = "1")]
    pub value: i32,
}

/// `WatchdogCtrl`: every second from the client in control, or the drone's failsafe stops it
/// after three.
#[derive(Clone, PartialEq, prost::Message)]
pub struct WatchdogCtrl {
    /// How long connected.
    #[prost(message, optional, tag = "1")]
    pub connection_duration: Option<ConnectionDuration>,
    /// The client's id.
    #[prost(uint32, tag = "2")]
    pub client_id: u32,
}

/// An on/off state (`AutoDepthState`, `AutoHeadingState`, `StationKeepingState`: one field).
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Enabled {
    /// On.
    #[prost(bool, tag = "1")]
    pub enabled: bool,
}

/// `AutoDepthCtrl`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct AutoDepthCtrl {
    /// On or off.
    #[prost(message, optional, tag = "1")]
    pub state: Option<Enabled>,
}

/// `AutoHeadingCtrl`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct AutoHeadingCtrl {
    /// On or off.
    #[prost(message, optional, tag = "1")]
    pub state: Option<Enabled>,
}

/// `StationKeepingCtrl`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct StationKeepingCtrl {
    /// On or off.
    #[prost(message, optional, tag = "1")]
    pub state: Option<Enabled>,
}

/// `Lights`.
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Lights {
    /// 0..1.
    #[prost(float, tag = "1")]
    pub value: f32,
}

/// `LightsCtrl`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct LightsCtrl {
    /// Intensity.
    #[prost(message, optional, tag = "1")]
    pub lights: Option<Lights>,
}

/// `TakePictureCtrl`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct TakePictureCtrl {
    /// Where to store it (0: the drone's default).
    #[prost(int32, tag = "1")]
    pub storage_location: i32,
}

// ---- Telemetry (port 5555) -----------------------------------------------------------------

/// `Depth`.
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Depth {
    /// Metres below the surface.
    #[prost(float, tag = "1")]
    pub value: f32,
}

/// `DepthTel`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct DepthTel {
    /// The depth.
    #[prost(message, optional, tag = "1")]
    pub depth: Option<Depth>,
}

/// `Attitude`, degrees.
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Attitude {
    /// Roll.
    #[prost(float, tag = "1")]
    pub roll: f32,
    /// Pitch.
    #[prost(float, tag = "2")]
    pub pitch: f32,
    /// Yaw: the compass heading, clockwise.
    #[prost(float, tag = "3")]
    pub yaw: f32,
}

/// `AttitudeTel`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct AttitudeTel {
    /// The attitude.
    #[prost(message, optional, tag = "1")]
    pub attitude: Option<Attitude>,
}

/// `Battery`.
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Battery {
    /// Volts.
    #[prost(float, tag = "1")]
    pub voltage: f32,
    /// 0..1.
    #[prost(float, tag = "2")]
    pub level: f32,
    /// Degrees Celsius.
    #[prost(float, tag = "3")]
    pub temperature: f32,
}

/// `BatteryTel`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct BatteryTel {
    /// The battery.
    #[prost(message, optional, tag = "1")]
    pub battery: Option<Battery>,
}

/// `ConnectedClientsTel`: who is connected, and who is in control.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ConnectedClientsTel {
    /// The client in control (0: none).
    #[prost(uint32, tag = "1")]
    pub client_id_in_control: u32,
    /// Everyone connected.
    #[prost(message, repeated, tag = "2")]
    pub connected_clients: Vec<ConnectedClient>,
}

/// `ControlMode`.
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct ControlMode {
    /// Depth held.
    #[prost(bool, tag = "1")]
    pub auto_depth: bool,
    /// Heading held.
    #[prost(bool, tag = "2")]
    pub auto_heading: bool,
    /// Altitude over the bottom held.
    #[prost(bool, tag = "3")]
    pub auto_altitude: bool,
    /// Position held.
    #[prost(bool, tag = "4")]
    pub station_keeping: bool,
    /// Position held, turning into the current.
    #[prost(bool, tag = "5")]
    pub weather_vaning: bool,
}

/// `ControlModeTel`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct ControlModeTel {
    /// The modes.
    #[prost(message, optional, tag = "1")]
    pub state: Option<ControlMode>,
}

/// `PositionEstimate` (only a drone with a DVL or a positioning system has a valid one).
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct PositionEstimate {
    /// North of the reset point, m.
    #[prost(float, tag = "1")]
    pub northing: f32,
    /// East of the reset point, m.
    #[prost(float, tag = "2")]
    pub easting: f32,
    /// Heading, rad (continuous, not wrapped).
    #[prost(float, tag = "3")]
    pub heading: f32,
    /// Forward speed, m/s.
    #[prost(float, tag = "4")]
    pub surge_rate: f32,
    /// Sideways speed, m/s.
    #[prost(float, tag = "5")]
    pub sway_rate: f32,
    /// Turn rate, rad/s.
    #[prost(float, tag = "6")]
    pub yaw_rate: f32,
    /// The estimate can be trusted.
    #[prost(bool, tag = "9")]
    pub is_valid: bool,
}

/// `PositionEstimateTel`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct PositionEstimateTel {
    /// The estimate.
    #[prost(message, optional, tag = "1")]
    pub position_estimate: Option<PositionEstimate>,
}

/// `Vector3`.
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Vector3 {
    /// X.
    #[prost(double, tag = "1")]
    pub x: f64,
    /// Y.
    #[prost(double, tag = "2")]
    pub y: f64,
    /// Z.
    #[prost(double, tag = "3")]
    pub z: f64,
}

/// `Imu`, in the drone's body frame (x forward, y right, z down).
#[derive(Clone, Copy, PartialEq, prost::Message)]
pub struct Imu {
    /// Acceleration, g.
    #[prost(message, optional, tag = "1")]
    pub accelerometer: Option<Vector3>,
    /// Angular velocity, rad/s.
    #[prost(message, optional, tag = "2")]
    pub gyroscope: Option<Vector3>,
    /// Magnetic field, uT.
    #[prost(message, optional, tag = "3")]
    pub magnetometer: Option<Vector3>,
    /// Degrees Celsius.
    #[prost(float, tag = "4")]
    pub temperature: f32,
}

/// `CalibratedImuTel`: where a Blueye's body rates come from (its attitude has none).
#[derive(Clone, PartialEq, prost::Message)]
pub struct CalibratedImuTel {
    /// The IMU.
    #[prost(message, optional, tag = "1")]
    pub imu: Option<Imu>,
}

named!(
    CalibratedImuTel,
    PingReq,
    PingRep,
    ConnectClientReq,
    ConnectClientRep,
    DisconnectClientReq,
    DisconnectClientRep,
    SyncTimeReq,
    SyncTimeRep,
    SetPubFrequencyReq,
    SetPubFrequencyRep,
    GetTelemetryReq,
    GetTelemetryRep,
    MotionInputCtrl,
    WatchdogCtrl,
    AutoDepthCtrl,
    AutoHeadingCtrl,
    StationKeepingCtrl,
    LightsCtrl,
    TakePictureCtrl,
    DepthTel,
    AttitudeTel,
    BatteryTel,
    ConnectedClientsTel,
    ControlModeTel,
    PositionEstimateTel,
);

/// A message as its two frames.
pub fn frames<M: Named>(msg: &M) -> [Vec<u8>; 2] {
    [
        format!("{PACKAGE}{}", M::NAME).into_bytes(),
        msg.encode_to_vec(),
    ]
}

/// The name of a message from its first frame, without the package (the SDK accepts both).
pub fn name_of(frame: &[u8]) -> Option<&str> {
    let s = std::str::from_utf8(frame).ok()?;
    Some(s.strip_prefix(PACKAGE).unwrap_or(s))
}

/// `bytes` as `M`, or why not.
pub fn decode<M: Named>(bytes: &[u8]) -> Result<M, prost::DecodeError> {
    M::decode(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use prost::Message;

    fn hex(b: &[u8]) -> String {
        b.iter().map(|x| format!("{x:02x}")).collect()
    }

    /// Bytes the `blueye.protocol` package itself produced (its 3.5.0, by the SDK's own
    /// serialisation), so that ours are known to match theirs field for field.
    #[test]
    fn our_messages_encode_as_blueyes_own_package_does() {
        let depth = DepthTel {
            depth: Some(Depth { value: 1.5 }),
        };
        assert_eq!(hex(&depth.encode_to_vec()), "0a050d0000c03f");
        let attitude = AttitudeTel {
            attitude: Some(Attitude {
                roll: -1.0,
                pitch: 2.0,
                yaw: -90.0,
            }),
        };
        assert_eq!(
            hex(&attitude.encode_to_vec()),
            "0a0f0d000080bf15000000401d0000b4c2"
        );
        let motion = MotionInputCtrl {
            motion_input: Some(MotionInput {
                surge: 0.1,
                sway: 0.2,
                heave: 0.3,
                yaw: 0.4,
                ..Default::default()
            }),
        };
        assert_eq!(
            hex(&motion.encode_to_vec()),
            "0a140dcdcccc3d15cdcc4c3e1d9a99993e25cdcccc3e"
        );
        let zero = MotionInputCtrl {
            motion_input: Some(MotionInput::default()),
        };
        assert_eq!(
            hex(&zero.encode_to_vec()),
            "0a00",
            "an all-zero input still says so"
        );
        let dog = WatchdogCtrl {
            connection_duration: Some(ConnectionDuration { value: 5 }),
            client_id: 1,
        };
        assert_eq!(hex(&dog.encode_to_vec()), "0a0208051001");
        let rep = ConnectedClientsTel::decode(&[0x08, 0x01, 0x12, 0x02, 0x08, 0x01][..]);
        assert_eq!(
            rep.map(|r| (r.client_id_in_control, r.connected_clients.len())),
            Ok((1, 1))
        );
        let battery = BatteryTel::decode(
            &[
                0x0a, 0x0f, 0x0d, 0x9a, 0x99, 0x81, 0x41, 0x15, 0xcd, 0xcc, 0x4c, 0x3f, 0x1d, 0, 0,
                0xa0, 0x41,
            ][..],
        );
        assert!(battery.is_ok_and(|b| b.battery.is_some_and(|b| (b.level - 0.8).abs() < 1e-6)));
        assert_eq!(
            frames(&PingReq {}),
            [b"blueye.protocol.PingReq".to_vec(), Vec::new()]
        );
        assert_eq!(name_of(b"blueye.protocol.DepthTel"), Some("DepthTel"));
    }
}
