//! What Foxglove's 3-D panel draws, in its well-known schemas (JSON encoding): the vehicle's
//! pose and frame, the site's frames, and the pens.
//!
//! Frames: `ned` is the site's frame (x north, y east, z down, as every message of the bus);
//! `map` is the same place with z up (east, north, up), which a viewer expects of a world;
//! `vehicle` is the body (x forward, y right, z down), placed in `ned` by the navigation
//! estimate. The schemas are the published ones (<https://docs.foxglove.dev/docs/sdk/schemas>),
//! cut to the fields written here.

use aquachat_runtime::msg::{CameraImage, ImageFormat, NavState};
use aquachat_runtime::site::{Pen, Site};
use nalgebra::UnitQuaternion;
use serde::Serialize;
use serde_json::{Value, json};

/// The site's frame.
pub const NED_FRAME: &str = "ned";
/// The site with z up, for viewers.
pub const MAP_FRAME: &str = "map";
/// The vehicle's body.
pub const VEHICLE_FRAME: &str = "vehicle";

/// `foxglove.PoseInFrame`.
pub const POSE_IN_FRAME: &str = "foxglove.PoseInFrame";
/// `foxglove.FrameTransform`.
pub const FRAME_TRANSFORM: &str = "foxglove.FrameTransform";
/// `foxglove.SceneUpdate`.
pub const SCENE_UPDATE: &str = "foxglove.SceneUpdate";
/// `foxglove.CompressedImage`.
pub const COMPRESSED_IMAGE: &str = "foxglove.CompressedImage";

fn number() -> Value {
    json!({"type": "number"})
}

fn object(title: &str, properties: Value) -> Value {
    let required: Vec<&String> = properties
        .as_object()
        .map(|p| p.keys().collect())
        .unwrap_or_default();
    json!({"title": title, "type": "object", "properties": properties, "required": required})
}

fn time_schema() -> Value {
    object(
        "time",
        json!({
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999},
        }),
    )
}

fn vector3_schema() -> Value {
    object(
        "foxglove.Vector3",
        json!({"x": number(), "y": number(), "z": number()}),
    )
}

fn quaternion_schema() -> Value {
    object(
        "foxglove.Quaternion",
        json!({"x": number(), "y": number(), "z": number(), "w": number()}),
    )
}

fn pose_schema() -> Value {
    object(
        "foxglove.Pose",
        json!({"position": vector3_schema(), "orientation": quaternion_schema()}),
    )
}

fn color_schema() -> Value {
    object(
        "foxglove.Color",
        json!({"r": number(), "g": number(), "b": number(), "a": number()}),
    )
}

/// The JSON schema of one of the well-known schemas written here, by name.
pub fn schema(name: &str) -> Option<Value> {
    let s = match name {
        POSE_IN_FRAME => object(
            POSE_IN_FRAME,
            json!({"timestamp": time_schema(), "frame_id": {"type": "string"}, "pose": pose_schema()}),
        ),
        FRAME_TRANSFORM => object(
            FRAME_TRANSFORM,
            json!({
                "timestamp": time_schema(),
                "parent_frame_id": {"type": "string"},
                "child_frame_id": {"type": "string"},
                "translation": vector3_schema(),
                "rotation": quaternion_schema(),
            }),
        ),
        COMPRESSED_IMAGE => object(
            COMPRESSED_IMAGE,
            json!({
                "timestamp": time_schema(),
                "frame_id": {"type": "string"},
                "data": {"type": "string", "contentEncoding": "base64"},
                "format": {"type": "string"},
            }),
        ),
        SCENE_UPDATE => {
            let cylinder = object(
                "foxglove.CylinderPrimitive",
                json!({
                    "pose": pose_schema(),
                    "size": vector3_schema(),
                    "bottom_scale": number(),
                    "top_scale": number(),
                    "color": color_schema(),
                }),
            );
            let cube = object(
                "foxglove.CubePrimitive",
                json!({"pose": pose_schema(), "size": vector3_schema(), "color": color_schema()}),
            );
            let entity = object(
                "foxglove.SceneEntity",
                json!({
                    "timestamp": time_schema(),
                    "frame_id": {"type": "string"},
                    "id": {"type": "string"},
                    "frame_locked": {"type": "boolean"},
                    "cylinders": {"type": "array", "items": cylinder},
                    "cubes": {"type": "array", "items": cube},
                }),
            );
            object(
                SCENE_UPDATE,
                json!({"deletions": {"type": "array"}, "entities": {"type": "array", "items": entity}}),
            )
        }
        _ => return None,
    };
    Some(s)
}

/// `time`: seconds and nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Time {
    sec: u64,
    nsec: u64,
}

impl Time {
    /// The time `ns` nanoseconds after the clock's zero.
    pub fn from_nanos(ns: u64) -> Self {
        Self {
            sec: ns / 1_000_000_000,
            nsec: ns % 1_000_000_000,
        }
    }
}

/// `foxglove.Vector3`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Vector3 {
    x: f64,
    y: f64,
    z: f64,
}

/// `foxglove.Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quaternion {
    x: f64,
    y: f64,
    z: f64,
    w: f64,
}

impl From<&UnitQuaternion<f64>> for Quaternion {
    fn from(q: &UnitQuaternion<f64>) -> Self {
        Self {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        }
    }
}

/// `foxglove.Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    position: Vector3,
    orientation: Quaternion,
}

/// `foxglove.PoseInFrame`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PoseInFrame {
    timestamp: Time,
    frame_id: &'static str,
    pose: Pose,
}

/// `foxglove.FrameTransform`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameTransform {
    timestamp: Time,
    parent_frame_id: &'static str,
    child_frame_id: &'static str,
    translation: Vector3,
    rotation: Quaternion,
}

/// `foxglove.CompressedImage`: a camera frame, its bytes base64 as in the bus message.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompressedImage<'a> {
    timestamp: Time,
    frame_id: &'static str,
    data: String,
    format: &'a str,
}

/// A frame of the camera (which sits at the vehicle's origin, looking ahead) for Foxglove's
/// image panel.
pub fn compressed_image(image: &CameraImage, ns: u64) -> CompressedImage<'static> {
    use base64::Engine;
    CompressedImage {
        timestamp: Time::from_nanos(ns),
        frame_id: VEHICLE_FRAME,
        data: base64::engine::general_purpose::STANDARD.encode(&image.picture.data),
        format: match image.picture.format {
            ImageFormat::Png => "png",
            ImageFormat::Jpeg => "jpeg",
        },
    }
}

/// A `time` from nanoseconds, as JSON.
pub fn time(ns: u64) -> Value {
    json!(Time::from_nanos(ns))
}

fn vector3(x: f64, y: f64, z: f64) -> Value {
    json!({"x": x, "y": y, "z": z})
}

fn quaternion(q: &UnitQuaternion<f64>) -> Value {
    json!(Quaternion::from(q))
}

/// The body's orientation in `ned`: roll, pitch, yaw as ZYX Euler angles.
fn attitude(nav: &NavState) -> UnitQuaternion<f64> {
    let a = &nav.attitude;
    UnitQuaternion::from_euler_angles(a.roll, a.pitch, a.yaw)
}

fn nav_pose(nav: &NavState) -> Pose {
    let p = &nav.position;
    Pose {
        position: Vector3 {
            x: p.x,
            y: p.y,
            z: p.z,
        },
        orientation: Quaternion::from(&attitude(nav)),
    }
}

/// Where the navigation state puts the vehicle: a pose in `ned`.
pub fn pose_in_frame(nav: &NavState, ns: u64) -> PoseInFrame {
    PoseInFrame {
        timestamp: Time::from_nanos(ns),
        frame_id: NED_FRAME,
        pose: nav_pose(nav),
    }
}

/// The `vehicle` frame in `ned`.
pub fn vehicle_transform(nav: &NavState, ns: u64) -> FrameTransform {
    let pose = nav_pose(nav);
    FrameTransform {
        timestamp: Time::from_nanos(ns),
        parent_frame_id: NED_FRAME,
        child_frame_id: VEHICLE_FRAME,
        translation: pose.position,
        rotation: pose.orientation,
    }
}

/// The `ned` frame in `map`: north, east, down becomes east, north, up, a half turn about the
/// axis between north and east.
pub fn ned_in_map(ns: u64) -> Value {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    json!({
        "timestamp": time(ns),
        "parent_frame_id": MAP_FRAME,
        "child_frame_id": NED_FRAME,
        "translation": vector3(0.0, 0.0, 0.0),
        "rotation": {"x": h, "y": h, "z": 0.0, "w": 0.0},
    })
}

/// The site's pens, as net-coloured shapes in `ned`.
pub fn site_scene(site: &Site, ns: u64) -> Value {
    let net = json!({"r": 0.3, "g": 0.6, "b": 0.4, "a": 0.35});
    let level = quaternion(&UnitQuaternion::identity());
    let entities: Vec<Value> = site
        .world
        .pens
        .iter()
        .map(|pen| {
            let (cylinders, cubes) = match pen {
                Pen::Cylinder {
                    center,
                    diameter_m,
                    depth_m,
                    top_z,
                    ..
                } => (
                    vec![json!({
                        "pose": {"position": vector3(center.x, center.y, top_z + depth_m / 2.0), "orientation": level},
                        "size": vector3(*diameter_m, *diameter_m, *depth_m),
                        "bottom_scale": 1.0,
                        "top_scale": 1.0,
                        "color": net,
                    })],
                    vec![],
                ),
                Pen::Panel {
                    top_center,
                    width_m,
                    height_m,
                    facing_deg,
                    ..
                } => {
                    // The panel's width runs across the direction it faces.
                    let turn = UnitQuaternion::from_euler_angles(0.0, 0.0, facing_deg.to_radians());
                    let c = top_center;
                    (
                        vec![],
                        vec![json!({
                            "pose": {"position": vector3(c.x, c.y, c.z + height_m / 2.0), "orientation": quaternion(&turn)},
                            "size": vector3(0.05, *width_m, *height_m),
                            "color": net,
                        })],
                    )
                }
            };
            json!({
                "timestamp": time(ns),
                "frame_id": NED_FRAME,
                "id": pen.id(),
                "frame_locked": true,
                "cylinders": cylinders,
                "cubes": cubes,
            })
        })
        .collect();
    json!({"deletions": [], "entities": entities})
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::msg::{Attitude, Position};
    use nalgebra::{Quaternion, Vector3};

    fn quat(v: &Value) -> UnitQuaternion<f64> {
        let f = |k: &str| v[k].as_f64().expect("a number");
        UnitQuaternion::from_quaternion(Quaternion::new(f("w"), f("x"), f("y"), f("z")))
    }

    #[test]
    fn ned_turns_into_east_north_up() {
        let q = quat(&ned_in_map(0)["rotation"]);
        let north_1_east_2_down_3 = q * Vector3::new(1.0, 2.0, 3.0);
        assert!((north_1_east_2_down_3 - Vector3::new(2.0, 1.0, -3.0)).norm() < 1e-12);
    }

    #[test]
    fn a_vehicle_heading_east_points_its_nose_east() {
        let nav = NavState {
            position: Position::new(1.0, 2.0, 3.0),
            attitude: Attitude {
                roll: 0.0,
                pitch: 0.0,
                yaw: std::f64::consts::FRAC_PI_2,
            },
            ..NavState::default()
        };
        let tf = json!(vehicle_transform(&nav, 1_500_000_000));
        assert_eq!(tf["timestamp"], json!({"sec": 1, "nsec": 500_000_000}));
        assert_eq!(tf["translation"], json!({"x": 1.0, "y": 2.0, "z": 3.0}));
        let nose = quat(&tf["rotation"]) * Vector3::x();
        assert!((nose - Vector3::y()).norm() < 1e-12, "{nose}");
    }

    #[test]
    fn every_schema_names_what_it_describes() {
        for name in [
            POSE_IN_FRAME,
            FRAME_TRANSFORM,
            SCENE_UPDATE,
            COMPRESSED_IMAGE,
        ] {
            assert_eq!(schema(name).expect("known")["title"], name);
        }
        assert!(schema("foxglove.Nothing").is_none());
    }
}
