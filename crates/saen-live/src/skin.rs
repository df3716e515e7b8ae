//! The touch skin for the viewer: the unfolded taxel heat map as an image (the layout of
//! `saen touch --out`, the seed's Fig. 2) and the taxels as tiles on the hand's surface in
//! the 3-D scene, both coloured by pressure with saen-touch's heat colour map.
//!
//! Both are set up once from the robot's taxel layout; drawing a scan only recolours: the
//! image keeps, per taxel, the pixels it covers, and the scene keeps, per link, its tiles.

use foxglove::schemas::{
    Color, CubePrimitive, Pose, Quaternion, RawImage, SceneEntity, SceneUpdate, Timestamp, Vector3,
};
use nalgebra::{UnitQuaternion, Vector2};
use saen_model::Robot;
use saen_touch::TouchError;
use saen_touch::picture::{Panel, Quad, View, heat, unfold};

/// Pixels per metre of the unfolded drawing (`saen touch --out` draws at 1800).
const SCALE: f64 = 900.0;
/// Margin around and between panels (px).
const MARGIN: usize = 12;
/// Background, outlines (palm faces, finger segments) and a non-finite taxel.
const BACKGROUND: [u8; 3] = [255, 255, 255];
const OUTLINE: [u8; 3] = [232, 232, 232];
const BROKEN: [u8; 3] = [85, 85, 85];
/// Tile thickness in the 3-D scene (m).
const TILE_DEPTH: f64 = 0.0008;

fn corners(q: &Quad) -> [Vector2<f64>; 4] {
    let a = q.axis * (0.5 * q.size.x);
    let b = Vector2::new(-q.axis.y, q.axis.x) * (0.5 * q.size.y);
    [
        q.center - a - b,
        q.center + a - b,
        q.center + a + b,
        q.center - a + b,
    ]
}

/// Drawing-space bounds of a panel: (min, max).
fn bounds(p: &Panel) -> (Vector2<f64>, Vector2<f64>) {
    let mut min = Vector2::repeat(f64::INFINITY);
    let mut max = Vector2::repeat(f64::NEG_INFINITY);
    for q in p.outlines.iter().chain(p.taxels.iter().map(|(_, q)| q)) {
        for c in corners(q) {
            min = min.inf(&c);
            max = max.sup(&c);
        }
    }
    if !min.x.is_finite() {
        return (Vector2::zeros(), Vector2::repeat(0.05));
    }
    (min, max)
}

/// Pixel indices (row-major) whose centres fall in `q`, mapped by `to_px`; at least the pixel
/// under its centre so that a taxel smaller than a pixel still shows.
fn pixels_of(
    q: &Quad,
    to_px: &dyn Fn(Vector2<f64>) -> Vector2<f64>,
    (w, h): (usize, usize),
) -> Vec<u32> {
    let c = to_px(q.center);
    // y flips between drawing and image, so the axis does too.
    let ax = Vector2::new(q.axis.x, -q.axis.y);
    let across = Vector2::new(-ax.y, ax.x);
    let half = q.size * (0.5 * SCALE);
    let reach = half.norm().ceil();
    let (x0, x1) = ((c.x - reach).floor(), (c.x + reach).ceil());
    let (y0, y1) = ((c.y - reach).floor(), (c.y + reach).ceil());
    let mut out = Vec::new();
    let mut y = y0.max(0.0);
    while y <= y1.min(h as f64 - 1.0) {
        let mut x = x0.max(0.0);
        while x <= x1.min(w as f64 - 1.0) {
            let d = Vector2::new(x + 0.5, y + 0.5) - c;
            if d.dot(&ax).abs() <= half.x && d.dot(&across).abs() <= half.y {
                out.push((y as usize * w + x as usize) as u32);
            }
            x += 1.0;
        }
        y += 1.0;
    }
    if out.is_empty() && c.x >= 0.0 && c.y >= 0.0 && c.x < w as f64 && c.y < h as f64 {
        out.push((c.y as usize * w + c.x as usize) as u32);
    }
    out
}

/// The unfolded heat map, drawn into one reused RGB buffer.
pub struct SkinPicture {
    width: usize,
    height: usize,
    base: Vec<u8>,
    image: Vec<u8>,
    /// `(taxel, pixels)`.
    taxels: Vec<(usize, Vec<u32>)>,
    count: usize,
}

impl SkinPicture {
    /// Lays out `robot`'s taxels: per hand its palmar panel left and dorsal panel right, hands
    /// stacked, as `saen touch --out` does (at half its scale, without text).
    pub fn new(robot: &Robot) -> Result<Self, TouchError> {
        let panels = unfold(robot)?;
        let boxes: Vec<_> = panels.iter().map(bounds).collect();
        let hands = robot.hand.hands.len().max(1);
        let mut col_w = [0usize; 2];
        let mut row_h = vec![0usize; hands];
        let px = |v: f64| (v * SCALE).ceil() as usize;
        for (p, (min, max)) in panels.iter().zip(&boxes) {
            let c = usize::from(p.view == View::Dorsal);
            col_w[c] = col_w[c].max(px(max.x - min.x));
            if let Some(h) = row_h.get_mut(p.hand) {
                *h = (*h).max(px(max.y - min.y));
            }
        }
        // Even sizes keep every image viewer's decoder happy.
        let width = (col_w[0] + col_w[1] + 3 * MARGIN)
            .max(16)
            .next_multiple_of(2);
        let height = (row_h.iter().sum::<usize>() + (hands + 1) * MARGIN)
            .max(16)
            .next_multiple_of(2);
        let mut base = BACKGROUND.repeat(width * height);
        let mut taxels = Vec::new();
        let mut y0 = MARGIN;
        for (h, rh) in row_h.iter().enumerate() {
            for (p, (min, max)) in panels.iter().zip(&boxes).filter(|(p, _)| p.hand == h) {
                let x0 = match p.view {
                    View::Palmar => MARGIN,
                    View::Dorsal => col_w[0] + 2 * MARGIN,
                } as f64;
                let (bx, by, y0) = (min.x, max.y, y0 as f64);
                let to_px = move |v: Vector2<f64>| {
                    Vector2::new(x0 + (v.x - bx) * SCALE, y0 + (by - v.y) * SCALE)
                };
                for q in &p.outlines {
                    for i in pixels_of(q, &to_px, (width, height)) {
                        let i = i as usize * 3;
                        base[i..i + 3].copy_from_slice(&OUTLINE);
                    }
                }
                for (t, q) in &p.taxels {
                    let shrunk = Quad {
                        size: q.size * 0.92,
                        ..*q
                    };
                    taxels.push((*t, pixels_of(&shrunk, &to_px, (width, height))));
                }
            }
            y0 += rh + MARGIN;
        }
        Ok(Self {
            width,
            height,
            image: base.clone(),
            base,
            taxels,
            count: robot.hand.taxels.len(),
        })
    }

    /// Image width (px).
    pub fn width(&self) -> usize {
        self.width
    }

    /// Image height (px).
    pub fn height(&self) -> usize {
        self.height
    }

    /// Draws one scan: `pressure(t)` (Pa) of taxel `t`, coloured against `full_scale` (Pa);
    /// a non-finite pressure is grey. Returns the RGB8 pixels, row-major, `3 × width` a row.
    pub fn draw(&mut self, pressure: &dyn Fn(usize) -> f64, full_scale: f64) -> &[u8] {
        self.image.copy_from_slice(&self.base);
        let full = if full_scale.is_finite() && full_scale > 0.0 {
            full_scale
        } else {
            1.0
        };
        for (t, pixels) in &self.taxels {
            let p = pressure(*t);
            let rgb = if p.is_finite() {
                heat(p / full)
            } else {
                BROKEN
            };
            for i in pixels {
                let i = *i as usize * 3;
                self.image[i..i + 3].copy_from_slice(&rgb);
            }
        }
        &self.image
    }

    /// The drawn image as a `foxglove.RawImage` (`rgb8`) stamped `ns` (simulated).
    pub fn raw_image(&self, ns: u64) -> RawImage {
        RawImage {
            timestamp: Some(stamp(ns)),
            frame_id: "skin".to_string(),
            width: self.width as u32,
            height: self.height as u32,
            encoding: "rgb8".to_string(),
            step: (3 * self.width) as u32,
            data: self.image.clone().into(),
        }
    }

    /// Taxels on the hand this picture was made for.
    pub fn taxel_count(&self) -> usize {
        self.count
    }
}

/// A time in simulated ns as a Foxglove timestamp (seconds saturate at `u32::MAX`).
pub fn stamp(ns: u64) -> Timestamp {
    let sec = u32::try_from(ns / 1_000_000_000).unwrap_or(u32::MAX);
    Timestamp::new(sec, (ns % 1_000_000_000) as u32)
}

fn color([r, g, b]: [u8; 3], a: f64) -> Color {
    let c = |v: u8| f64::from(v) / 255.0;
    Color {
        r: c(r),
        g: c(g),
        b: c(b),
        a,
    }
}

/// One taxel's tile: `(taxel, pose in its link's frame, side (m))`.
type Tile = (usize, Pose, f64);

/// The taxels as thin tiles on the links, one scene entity per link (`skin/<link>`, posed in
/// the link's frame, so `/tf` carries them along).
pub struct SkinScene {
    /// `(link name, its tiles)`.
    links: Vec<(String, Vec<Tile>)>,
}

impl SkinScene {
    /// Tiles for every taxel of `robot`: centred on the taxel, its face along the skin normal,
    /// as wide as the square of its area.
    pub fn new(robot: &Robot) -> Self {
        let mut links: Vec<(String, Vec<Tile>)> = Vec::new();
        let names = robot.model.links();
        for (t, taxel) in robot.hand.taxels.taxels().iter().enumerate() {
            let Some(link) = names.get(taxel.link.index()) else {
                continue;
            };
            let q = UnitQuaternion::rotation_between(&nalgebra::Vector3::z(), &taxel.normal)
                .unwrap_or_else(|| {
                    UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0)
                });
            let p = taxel.position;
            let pose = Pose {
                position: Some(Vector3 {
                    x: p.x,
                    y: p.y,
                    z: p.z,
                }),
                orientation: Some(Quaternion {
                    x: q.i,
                    y: q.j,
                    z: q.k,
                    w: q.w,
                }),
            };
            let side = taxel.area.max(0.0).sqrt() * 0.9;
            match links.iter_mut().find(|(n, _)| *n == link.name) {
                Some((_, tiles)) => tiles.push((t, pose, side)),
                None => links.push((link.name.clone(), vec![(t, pose, side)])),
            }
        }
        Self { links }
    }

    /// One scan as a `foxglove.SceneUpdate` stamped `ns`: pressed tiles in the heat colours,
    /// the rest pale and translucent.
    pub fn update(&self, ns: u64, pressure: &dyn Fn(usize) -> f64, full_scale: f64) -> SceneUpdate {
        let full = if full_scale.is_finite() && full_scale > 0.0 {
            full_scale
        } else {
            1.0
        };
        let entities = self
            .links
            .iter()
            .map(|(link, tiles)| SceneEntity {
                timestamp: Some(stamp(ns)),
                frame_id: link.clone(),
                id: format!("skin/{link}"),
                frame_locked: true,
                cubes: tiles
                    .iter()
                    .map(|(t, pose, side)| {
                        let p = pressure(*t);
                        let (rgb, a) = match p {
                            p if !p.is_finite() => (BROKEN, 1.0),
                            p if p > 0.0 => (heat(p / full), 1.0),
                            _ => (heat(0.0), 0.35),
                        };
                        CubePrimitive {
                            pose: Some(*pose),
                            size: Some(Vector3 {
                                x: *side,
                                y: *side,
                                z: TILE_DEPTH,
                            }),
                            color: Some(color(rgb, a)),
                        }
                    })
                    .collect(),
                ..SceneEntity::default()
            })
            .collect();
        SceneUpdate {
            deletions: Vec::new(),
            entities,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn picture_colours_a_pressed_taxel_and_leaves_the_rest_pale() {
        let robot = Robot::load("right-hand").unwrap();
        let mut pic = SkinPicture::new(&robot).unwrap();
        assert_eq!(pic.taxel_count(), robot.hand.taxels.len());
        assert!(pic.taxels.iter().all(|(_, px)| !px.is_empty()));
        let pressed = pic.taxels[0].0;
        let first_px = pic.taxels[0].1[0] as usize * 3;
        let (w, h) = (pic.width(), pic.height());
        let img = pic.draw(&|t| if t == pressed { 1000.0 } else { 0.0 }, 1000.0);
        assert_eq!(img.len(), w * h * 3);
        assert_eq!(img[first_px..first_px + 3], heat(1.0));
        let other = pic.taxels[1].1[0] as usize * 3;
        assert_eq!(pic.image[other..other + 3], heat(0.0));
        let raw = pic.raw_image(5_000_000);
        assert_eq!(raw.data.len(), (raw.step * raw.height) as usize);
    }

    #[test]
    fn scene_has_one_tile_per_taxel() {
        let robot = Robot::load("right-hand").unwrap();
        let scene = SkinScene::new(&robot);
        let update = scene.update(0, &|_| f64::NAN, 0.0);
        let tiles: usize = update.entities.iter().map(|e| e.cubes.len()).sum();
        assert_eq!(tiles, robot.hand.taxels.len());
    }
}
