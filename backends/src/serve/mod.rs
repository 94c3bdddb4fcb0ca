//! The simulator served over real vehicles' protocols (`aquachat sim-serve`), so that tools
//! written for the real vehicles (QGroundControl, pymavlink, Blueye's SDK) fly our simulated
//! BlueROV2, and our own backends are tested end to end against it in another process.

#[cfg(feature = "mavlink")]
pub mod ardusub;
#[cfg(feature = "blueye")]
pub mod blueye;
