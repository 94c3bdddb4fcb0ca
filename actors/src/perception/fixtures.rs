//! Worlds the unit tests share: the paper's cage and the pool's panel.

use aquachat_runtime::msg::Position;
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{BasePose, NetDefect, Pen, Point2, Water, World};

/// The paper's pen: 5 m wide, 5 m deep, centred at the origin.
pub fn cage() -> Pen {
    Pen::Cylinder {
        id: "cage-1".into(),
        center: Point2 { x: 0.0, y: 0.0 },
        diameter_m: 5.0,
        depth_m: 5.0,
        top_z: 0.0,
    }
}

/// The pool's net: 3.35 m x 2.13 m at the origin, facing south.
pub fn panel() -> Pen {
    Pen::Panel {
        id: "net-1".into(),
        top_center: Position::new(0.0, 0.0, 0.2),
        width_m: 3.35,
        height_m: 2.13,
        facing_deg: 180.0,
    }
}

/// A world of `pens` and `defects`, 8 m visibility, no obstacles.
pub fn world(pens: Vec<Pen>, defects: Vec<NetDefect>) -> World {
    World {
        base: BasePose {
            x: -10.0,
            y: -7.0,
            z: 0.0,
            yaw_deg: 0.0,
        },
        pens,
        water: Water::default(),
        defects,
        obstacles: Vec::new(),
        net: Default::default(),
    }
}

/// A hole on the cage's north side.
pub fn hole_north(depth_m: f64, size_m: f64) -> NetDefect {
    NetDefect {
        pen: "cage-1".into(),
        kind: DefectKind::Hole,
        bearing_deg: 0.0,
        depth_m,
        size_m,
    }
}
