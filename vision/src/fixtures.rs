//! The scene the detectors are measured on (`cargo bench --bench vision`, their tests, the
//! `aquachat detect` test): one cage, 12 m across and 8 m deep, centred at the origin.

use aquachat_runtime::site::{BasePose, NetDefect, NetMaterial, Pen, Point2, Water, World};

/// The measuring cage, with `defects` on its net (name it `cage-1`).
pub fn measuring_cage(defects: Vec<NetDefect>) -> World {
    World {
        base: BasePose {
            x: -10.0,
            y: -7.0,
            z: 0.0,
            yaw_deg: 0.0,
        },
        pens: vec![Pen::Cylinder {
            id: "cage-1".into(),
            center: Point2 { x: 0.0, y: 0.0 },
            diameter_m: 12.0,
            depth_m: 8.0,
            top_z: 0.0,
        }],
        water: Water::default(),
        defects,
        obstacles: vec![],
        net: NetMaterial::default(),
    }
}
