//! The simulated camera: a grey-scale image of what it sees, ray-cast onto the nets.
//!
//! Each pixel's ray meets the nearest net ([`Scene::hit`]) or open water. On a net the pixel
//! sees twine and the water behind the mesh in the proportion its footprint covers them (the
//! square mesh integrated over the pixel, so a far net blurs to grey as a real one does);
//! inside a hole there is no twine, on fouling a dark granular growth, on vegetation lighter
//! blades hanging down. Then the water:
//!
//! - light falls with depth: `E(z) = exp(-kd z)`, `kd` a coastal 0.12 per metre;
//! - contrast falls with distance: what is `d` m away keeps `exp(-c d)` of its own light and
//!   takes the rest from the water between (backscatter), `c = ln(10) / visibility`, so at
//!   the visibility distance a net keeps a tenth of its contrast;
//! - the sensor blurs (a 3 x 3 binomial kernel), exposes (a gain that brings the frame's
//!   brightest part to 80% of full scale) and adds noise, fixed by a seed per frame.

use aquachat_runtime::site::NetMaterial;

use aquachat_runtime::site::CameraSpec;

use crate::camera::{CameraPose, Pinhole};
use crate::gray::GrayImage;
use crate::scene::{Patch, Scene};
use aquachat_runtime::plan::DefectKind;

/// What the renderer is given besides the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optics {
    /// Light lost per metre of depth, 1/m.
    pub kd_per_m: f64,
    /// Clean twine's reflectance.
    pub twine: f64,
    /// The water's own brightness (its backscatter) at the surface, relative to daylight.
    pub water: f64,
    /// Standard deviation of the sensor noise, of full scale.
    pub noise_sigma: f64,
}

impl Default for Optics {
    fn default() -> Self {
        Self {
            kd_per_m: 0.12,
            twine: 0.85,
            water: 0.25,
            noise_sigma: 0.006,
        }
    }
}

/// Renders frames of one world through one camera.
#[derive(Debug, Clone)]
pub struct Renderer {
    scene: Scene,
    net: NetMaterial,
    intrinsics: CameraSpec,
    optics: Optics,
}

impl Renderer {
    /// A renderer of `scene`, its nets of `net`, through `intrinsics`.
    pub fn new(scene: Scene, net: NetMaterial, intrinsics: CameraSpec, optics: Optics) -> Self {
        Self {
            scene,
            net,
            intrinsics,
            optics,
        }
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The camera.
    pub fn intrinsics(&self) -> &CameraSpec {
        &self.intrinsics
    }

    /// The frame seen from `pose` in water of `visibility_m`; `seed` fixes its noise.
    pub fn render(&self, pose: &CameraPose, visibility_m: f64, seed: u64) -> GrayImage {
        let (w, h) = (self.intrinsics.width_px, self.intrinsics.height_px);
        let mut img = GrayImage::new(w, h);
        if w == 0 || h == 0 {
            return img;
        }
        let frame = Frame::new(self, pose, visibility_m);
        // Bands of rows side by side: every pixel is its own ray, and the clock of a
        // lockstep simulation waits for the frame, so the other cores would only idle.
        let threads = std::thread::available_parallelism()
            .map_or(1, |n| n.get())
            .clamp(1, MAX_THREADS);
        let band = h.div_ceil(threads);
        std::thread::scope(|s| {
            let mut bands = img.pixels_mut().chunks_mut(band * w).enumerate();
            let last = bands.next_back();
            for (i, rows) in bands {
                let frame = &frame;
                s.spawn(move || frame.shade(i * band, rows));
            }
            if let Some((i, rows)) = last {
                frame.shade(i * band, rows);
            }
        });
        let mut img = blur3(&img);
        expose(&mut img);
        add_noise(&mut img, self.optics.noise_sigma, seed);
        img
    }
}

/// The most threads one frame is rendered on.
const MAX_THREADS: usize = 4;

/// Past this many visibility lengths a net keeps a ten-thousandth of its contrast: the
/// camera sees only water there, and the nets there are not traced.
const SEEN_WITHIN_VISIBILITIES: f64 = 4.0;

/// What every pixel of one frame shares.
struct Frame<'a> {
    renderer: &'a Renderer,
    pose: &'a CameraPose,
    rotation: nalgebra::Matrix3<f64>,
    focal: (f64, f64),
    center: (f64, f64),
    attenuation: f64,
    veil: f64,
    pens: Vec<usize>,
    patches: Vec<Patch>,
}

impl<'a> Frame<'a> {
    fn new(renderer: &'a Renderer, pose: &'a CameraPose, visibility_m: f64) -> Self {
        let k = &renderer.intrinsics;
        let range = SEEN_WITHIN_VISIBILITIES * visibility_m.max(0.05);
        let pens = renderer.scene.pens_within(&pose.position, range);
        let patches = (renderer.scene.patches.iter())
            .filter(|p| pens.contains(&p.pen))
            .copied()
            .collect();
        Self {
            renderer,
            pose,
            rotation: *pose.rotation.to_rotation_matrix().matrix(),
            focal: k.focal_px(),
            center: (k.width_px as f64 / 2.0, k.height_px as f64 / 2.0),
            attenuation: std::f64::consts::LN_10 / visibility_m.max(0.05),
            veil: renderer.optics.water * renderer.optics.light(pose.position.z),
            pens,
            patches,
        }
    }

    /// Fills `rows`, whole rows of the frame from row `first`, with the light each pixel
    /// takes in.
    fn shade(&self, first: usize, rows: &mut [f32]) {
        let w = self.renderer.intrinsics.width_px;
        for (i, px) in rows.iter_mut().enumerate() {
            *px = self.pixel(i % w, first + i / w) as f32;
        }
    }

    fn pixel(&self, u: usize, v: usize) -> f64 {
        let (fx, fy) = self.focal;
        let body = nalgebra::Vector3::new(
            1.0,
            (u as f64 + 0.5 - self.center.0) / fx,
            (v as f64 + 0.5 - self.center.1) / fy,
        );
        let dir = (self.rotation * body).normalize();
        let scene = &self.renderer.scene;
        let Some(hit) = scene.hit_among(self.pens.iter().copied(), &self.pose.position, &dir)
        else {
            return self.veil;
        };
        let o = &self.renderer.optics;
        let footprint = hit.distance_m / fx / hit.facing_cos.max(0.25);
        let patch = self.patches.iter().find(|p| {
            p.pen == hit.pen && {
                let ds = scene.pens[hit.pen].1.s_distance(hit.s_m, p.s_m);
                let dz = hit.z_m - p.z_m;
                ds * ds + dz * dz <= p.radius_m * p.radius_m
            }
        });
        let (cover, reflectance) = match patch.map(|p| p.kind) {
            Some(DefectKind::Hole) => (0.0, o.twine),
            Some(DefectKind::Vegetation) => {
                // Blades hang down: stripes along the net, little change with depth.
                let blade = cell_noise(hit.s_m / 0.03, hit.z_m / 0.4, 7);
                (0.95, 0.55 + 0.25 * blade)
            }
            Some(DefectKind::Biofouling | DefectKind::Any) => {
                // Mussels, hydroids, algae: a granular crust that fills the mesh.
                let grain = cell_noise(hit.s_m / 0.02, hit.z_m / 0.02, 3);
                (0.95, 0.3 + 0.4 * grain)
            }
            None => (
                mesh_cover(hit.s_m, hit.z_m, footprint, &self.renderer.net),
                o.twine,
            ),
        };
        let own = o.light(hit.z_m) * (reflectance * cover + o.water * (1.0 - cover));
        let keep = (-self.attenuation * hit.distance_m).exp();
        own * keep + self.veil * (1.0 - keep)
    }
}

impl Optics {
    /// Daylight left at depth `z`, of the surface's.
    fn light(&self, z: f64) -> f64 {
        (-self.kd_per_m * z.max(0.0)).exp()
    }
}

/// The fraction of a pixel's footprint (`f` m wide, centred on (`s`, `z`)) that twine covers.
fn mesh_cover(s: f64, z: f64, f: f64, net: &NetMaterial) -> f64 {
    let a = twine_fraction(s, f, net.mesh_m, net.twine_m);
    let b = twine_fraction(z, f, net.mesh_m, net.twine_m);
    a + b - a * b
}

/// The fraction of `[x - f/2, x + f/2]` covered by twines `w` wide every `m`, centred on the
/// multiples of `m`.
fn twine_fraction(x: f64, f: f64, m: f64, w: f64) -> f64 {
    if m <= 0.0 || w <= 0.0 {
        return 0.0;
    }
    // Covered length from 0 to x, counting twines from the one at 0.
    let covered = |x: f64| {
        let shifted = x + w / 2.0;
        let k = floor(shifted / m);
        k * w + (shifted - k * m).min(w)
    };
    if f <= 1e-9 {
        return if covered(x + 1e-9) > covered(x - 1e-9) {
            1.0
        } else {
            0.0
        };
    }
    ((covered(x + f / 2.0) - covered(x - f / 2.0)) / f).clamp(0.0, 1.0)
}

/// `x.floor()` for the range of a frame's coordinates, without the library call that
/// `floor` is on a CPU without SSE 4.1 (the baseline x86-64 target).
fn floor(x: f64) -> f64 {
    let t = x as i64 as f64;
    if t > x { t - 1.0 } else { t }
}

/// A value in [0, 1) fixed for each unit cell of (`a`, `b`).
fn cell_noise(a: f64, b: f64, salt: u64) -> f64 {
    let (i, j) = (floor(a) as i64 as u64, floor(b) as i64 as u64);
    unit(splitmix(
        i.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ j.wrapping_mul(0xC2B2_AE3D_27D4_EB4F) ^ salt,
    ))
}

fn splitmix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

fn unit(x: u64) -> f64 {
    (x >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Auto-exposure, as a camera's: a gain (1x to 8x) that brings the brightest part of the
/// frame (its 99th percentile) to 80% of full scale.
fn expose(img: &mut GrayImage) {
    let top = f64::from(img.quantile(0.99)).max(1e-3);
    let gain = (0.8 / top).clamp(1.0, 8.0) as f32;
    let (w, h) = (img.width(), img.height());
    for y in 0..h {
        for x in 0..w {
            img.set(x, y, img.get(x, y) * gain);
        }
    }
}

/// A 3 x 3 binomial blur (the optics and the sensor's own), edges repeated.
fn blur3(img: &GrayImage) -> GrayImage {
    let (w, h) = (img.width(), img.height());
    let mut out = GrayImage::new(w, h);
    if w == 0 || h == 0 {
        return out;
    }
    let at = |x: isize, y: isize| {
        img.get(
            x.clamp(0, w as isize - 1) as usize,
            y.clamp(0, h as isize - 1) as usize,
        )
    };
    for y in 0..h as isize {
        for x in 0..w as isize {
            let row = |yy| at(x - 1, yy) + 2.0 * at(x, yy) + at(x + 1, yy);
            out.set(
                x as usize,
                y as usize,
                (row(y - 1) + 2.0 * row(y) + row(y + 1)) / 16.0,
            );
        }
    }
    out
}

/// Sensor noise of standard deviation `sigma` (uniform, cheap), then 8-bit levels.
fn add_noise(img: &mut GrayImage, sigma: f64, seed: u64) {
    let (w, h) = (img.width(), img.height());
    let half_width = sigma * 3f64.sqrt();
    for y in 0..h {
        for x in 0..w {
            let r = unit(splitmix(
                seed ^ ((y * w + x) as u64).wrapping_mul(0xD6E8_FEB8_6659_FD93),
            ));
            let v = f64::from(img.get(x, y)) + (2.0 * r - 1.0) * half_width;
            // Non-negative: adding a half and truncating rounds it.
            let level = (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            img.set(x, y, f32::from(level) / 255.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twine_covers_its_share_of_a_wide_footprint_and_all_or_nothing_of_a_point() {
        let (m, w) = (0.06, 0.006);
        assert!((twine_fraction(0.013, 0.6, m, w) - 0.1).abs() < 1e-9);
        assert_eq!(twine_fraction(0.0, 0.0, m, w), 1.0);
        assert_eq!(twine_fraction(0.03, 0.0, m, w), 0.0);
        // A footprint of half a twine on the twine's centre is all twine.
        assert!((twine_fraction(0.06, 0.003, m, w) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn noise_is_fixed_by_the_seed() {
        let mut a = GrayImage::new(8, 8);
        let mut b = GrayImage::new(8, 8);
        let mut c = GrayImage::new(8, 8);
        add_noise(&mut a, 0.05, 1);
        add_noise(&mut b, 0.05, 1);
        add_noise(&mut c, 0.05, 2);
        assert_eq!(a, b);
        assert_ne!(a, c);
    }
}
