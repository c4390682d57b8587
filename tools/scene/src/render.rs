//! The renderer: the radiance factor (I/F) each camera pixel sees, with cast and self shadows.
//!
//! Method (independent of the CLAMB templates, which are analytic Lambert discs): the bodies are
//! closed triangle meshes. A supersampled z-buffer is rasterised in undistorted pinhole coordinates
//! (perspective-correct depth); each visible sample is then shaded by intersecting its exact pixel
//! ray with the triangle that owns it, interpolating the vertex normals, and applying the
//! reflectance law. Shadows come from one orthographic shadow map per receiving body, looked along
//! the sun direction and holding every body's triangles, so Dimorphos shadows Didymos and back, and
//! each body shadows itself; look-ups use a normal offset and 2 x 2 percentage-closer filtering.
//! Finally every output pixel averages `s x s` sub-samples placed in the distorted pixel and mapped
//! back through the inverse Brown-Conrady model, bilinearly interpolated in the z-buffer grid.

use clamb_core::Vec3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::camera::Camera;
use super::frame::Mat3;
use super::mesh::Mesh;
use super::photometry::Reflectance;

/// Rendering options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderSettings {
    /// Sub-samples per pixel side (1 to 4).
    pub supersampling: usize,
    pub reflectance: Reflectance,
    /// Cast and self shadows (shadow maps); without them only `mu0 > 0` is tested.
    pub shadows: bool,
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self {
            supersampling: 2,
            reflectance: Reflectance::LunarLambert,
            shadows: true,
        }
    }
}

/// A body placed in the camera frame.
#[derive(Debug, Clone, Copy)]
pub struct PlacedBody<'a> {
    pub mesh: &'a Mesh,
    /// Body frame to camera frame.
    pub rotation: Mat3,
    /// Centre of mass in the camera frame, m.
    pub position: Vec3,
    pub albedo: f64,
}

/// What one frame renders to.
#[derive(Debug, Clone)]
pub struct Radiance {
    pub width: usize,
    pub height: usize,
    /// I/F per pixel, row-major.
    pub values: Vec<f32>,
    /// Per body (in the order given), the number of pixels where it is the nearest surface.
    pub visible_px: Vec<f64>,
}

const NO_HIT: u32 = u32::MAX;
const BAND: usize = 16;
/// Side of the square blocks of z-buffer samples the shading pass works through.
const SHADE_TILE: usize = 16;

/// A triangle projected on a raster: 2-D vertices, a value interpolated linearly across it that the
/// raster keeps the maximum of, and the owner's global triangle id.
struct ScreenTriangle {
    p: [[f64; 2]; 3],
    key: [f64; 3],
    id: u32,
}

/// A raster of the maximum key and, when asked for, the owning triangle per sample.
struct Raster {
    width: usize,
    height: usize,
    key: Vec<f32>,
    /// Empty when the raster was made without ids.
    id: Vec<u32>,
}

/// Rasterises triangles, sample centres at integer coordinates; parallel over bands of rows.
/// Without `with_ids` only the keys are kept (a shadow map needs no owners).
fn rasterize(width: usize, height: usize, triangles: &[ScreenTriangle], with_ids: bool) -> Raster {
    let bands = height.div_ceil(BAND);
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); bands];
    for (k, t) in triangles.iter().enumerate() {
        let ymin = t.p.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        let ymax = t.p.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
        let (y0, y1) = (ymin.ceil().max(0.0), ymax.floor().min(height as f64 - 1.0));
        if y0 > y1 {
            continue;
        }
        for bin in &mut bins[y0 as usize / BAND..=y1 as usize / BAND] {
            bin.push(k as u32);
        }
    }
    // Zeroed allocations map their pages lazily; each band fills its own rows, so the page faults
    // and the initialisation are spread over the threads instead of one serial memset.
    let mut key = vec![0.0f32; width * height];
    let mut id = vec![0u32; if with_ids { width * height } else { 0 }];
    let draw_band = |band: usize, key: &mut [f32], id: &mut [u32]| {
        key.fill(f32::NEG_INFINITY);
        id.fill(NO_HIT);
        let row0 = band * BAND;
        let rows = key.len() / width;
        for &k in &bins[band] {
            draw_triangle(&triangles[k as usize], width, row0, rows, key, id);
        }
    };
    let band_len = BAND * width;
    if with_ids {
        key.par_chunks_mut(band_len)
            .zip(id.par_chunks_mut(band_len))
            .enumerate()
            .for_each(|(band, (key, id))| draw_band(band, key, id));
    } else {
        key.par_chunks_mut(band_len)
            .enumerate()
            .for_each(|(band, key)| draw_band(band, key, &mut []));
    }
    Raster {
        width,
        height,
        key,
        id,
    }
}

/// Draws one triangle into the band of `rows` rows from `row0`; `id` is empty or as long as `key`.
///
/// A sample is covered when its three barycentric weights, each an edge function times the
/// inverse area, are not negative. Along a row each computed weight is a monotone function of x
/// (every rounding step is), so the covered samples of a row are one span: it is found from the
/// analytic crossings and settled with the same computed weights, so that exactly the samples the
/// plain test over the bounding box accepts are drawn, with the same keys (the test module keeps
/// that plain loop and compares), without testing the rest of the box.
fn draw_triangle(
    t: &ScreenTriangle,
    width: usize,
    row0: usize,
    rows: usize,
    key: &mut [f32],
    id: &mut [u32],
) {
    let [a, b, c] = t.p;
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    let xmin = a[0].min(b[0]).min(c[0]).ceil().max(0.0);
    let xmax = a[0].max(b[0]).max(c[0]).floor().min(width as f64 - 1.0);
    let ymin = a[1].min(b[1]).min(c[1]).ceil().max(row0 as f64);
    let ymax = a[1]
        .max(b[1])
        .max(c[1])
        .floor()
        .min((row0 + rows) as f64 - 1.0);
    if xmin > xmax || ymin > ymax {
        return;
    }
    let inv = 1.0 / area;
    // Edge function of (p, q) at (x, y): (q0 - p0)(y - p1) - (q1 - p1)(x - p0), the weights w0, w1,
    // w2 from the edges opposite a, b and c.
    let edges = [(b, c), (c, a), (a, b)];
    let (x_first, x_last) = (xmin as i64, xmax as i64);
    for y in ymin as usize..=ymax as usize {
        let yf = y as f64;
        // The first product is the row's; the weights are then evaluated in the same order.
        let row_term = edges.map(|(p, q)| (q[0] - p[0]) * (yf - p[1]));
        let weight = |e: usize, x: i64| {
            let (p, q) = edges[e];
            (row_term[e] - (q[1] - p[1]) * (x as f64 - p[0])) * inv
        };
        let (mut lo, mut hi) = (x_first, x_last);
        for (e, &(p, q)) in edges.iter().enumerate() {
            // Not negative, as the plain test reads it (a NaN weight covers).
            let covers = |x: i64| {
                let w = weight(e, x);
                w >= 0.0 || w.is_nan()
            };
            let slope = q[1] - p[1];
            if slope == 0.0 {
                // The weight is the same all along the row.
                if !covers(lo) {
                    lo = hi + 1;
                }
            } else {
                // Where the edge function crosses zero (a guess: the computed weights decide).
                let guess = (p[0] + row_term[e] / slope) as i64;
                if (slope < 0.0) == (inv > 0.0) {
                    // The weight grows with x: the covered samples start at the least x covered.
                    lo = first_covered(lo, hi, guess, covers);
                } else {
                    hi = last_covered(lo, hi, guess, covers);
                }
            }
            if lo > hi {
                break;
            }
        }
        if lo > hi {
            continue;
        }
        let line = (y - row0) * width;
        let key_row = &mut key[line..line + width];
        let mut id_row = id.get_mut(line..line + width);
        for x in lo..=hi {
            let (w0, w1, w2) = (weight(0, x), weight(1, x), weight(2, x));
            let value = (w0 * t.key[0] + w1 * t.key[1] + w2 * t.key[2]) as f32;
            let cell = x as usize;
            if value > key_row[cell] {
                key_row[cell] = value;
                if let Some(owner) = id_row.as_deref_mut() {
                    owner[cell] = t.id;
                }
            }
        }
    }
}

/// The least x in `lo..=hi` where `covers` holds (`hi + 1` if none), for a `covers` that is false
/// then true along x; the walk starts from `guess` (clamped), so a good guess costs two tests.
fn first_covered(lo: i64, hi: i64, guess: i64, covers: impl Fn(i64) -> bool) -> i64 {
    let mut x = guess.clamp(lo, hi + 1);
    while x <= hi && !covers(x) {
        x += 1;
    }
    while x > lo && covers(x - 1) {
        x -= 1;
    }
    x
}

/// The greatest x in `lo..=hi` where `covers` holds (`lo - 1` if none), for a `covers` that is
/// true then false along x; the walk starts from `guess` (clamped).
fn last_covered(lo: i64, hi: i64, guess: i64, covers: impl Fn(i64) -> bool) -> i64 {
    let mut x = guess.clamp(lo - 1, hi);
    while x >= lo && !covers(x) {
        x -= 1;
    }
    while x < hi && covers(x + 1) {
        x += 1;
    }
    x
}

/// The bodies with their vertices and normals moved into the camera frame.
struct CameraScene {
    vertices: Vec<Vec<Vec3>>,
    normals: Vec<Vec<Vec3>>,
    /// Global id of each body's first triangle.
    offsets: Vec<u32>,
}

impl CameraScene {
    fn new(bodies: &[PlacedBody]) -> Self {
        let mut offsets = Vec::new();
        let mut total = 0u32;
        for b in bodies {
            offsets.push(total);
            total += b.mesh.triangles.len() as u32;
        }
        let vertices = bodies
            .iter()
            .map(|b| {
                b.mesh
                    .vertices
                    .par_iter()
                    .map(|&v| b.rotation.apply(v) + b.position)
                    .collect()
            })
            .collect();
        let normals = bodies
            .iter()
            .map(|b| {
                b.mesh
                    .normals
                    .par_iter()
                    .map(|&n| b.rotation.apply(n))
                    .collect()
            })
            .collect();
        Self {
            vertices,
            normals,
            offsets,
        }
    }

    /// (body, local triangle) of a global id.
    fn locate(&self, id: u32) -> (usize, usize) {
        let body = self.offsets.partition_point(|&o| o <= id) - 1;
        (body, (id - self.offsets[body]) as usize)
    }

    fn corners(&self, bodies: &[PlacedBody], body: usize, tri: usize) -> [Vec3; 3] {
        bodies[body].mesh.triangles[tri].map(|i| self.vertices[body][i as usize])
    }
}

/// The region of undistorted pixel space the z-buffer covers, and the map from output sub-samples
/// into it. Depends only on the camera and the supersampling, so it is made once and reused.
pub struct Renderer {
    camera: Camera,
    settings: RenderSettings,
    /// Undistorted pixel coordinate of grid column/row 0's pixel.
    origin: [i64; 2],
    grid: [usize; 2],
    /// Per output sub-sample, its position in grid coordinates (empty without distortion).
    lookup: Vec<[f32; 2]>,
}

impl Renderer {
    /// Panics if `settings.supersampling` is not in 1..=4 (validated by the scene configuration).
    pub fn new(camera: Camera, settings: RenderSettings) -> Self {
        let s = settings.supersampling;
        assert!((1..=4).contains(&s), "supersampling {s} outside 1..=4");
        let (lo, hi) = camera.undistorted_bounds();
        let origin = [
            (lo[0] + 0.5).floor() as i64 - 1,
            (lo[1] + 0.5).floor() as i64 - 1,
        ];
        let grid = [
            ((hi[0] + 0.5).ceil() as i64 + 1 - origin[0]) as usize * s,
            ((hi[1] + 0.5).ceil() as i64 + 1 - origin[1]) as usize * s,
        ];
        let mut renderer = Self {
            camera,
            settings,
            origin,
            grid,
            lookup: Vec::new(),
        };
        if !camera.distortion.is_identity() {
            let sf = s as f64;
            renderer.lookup = (0..camera.height * s)
                .into_par_iter()
                .flat_map_iter(|row| {
                    let renderer = &renderer;
                    (0..camera.width * s).map(move |col| {
                        let q = [
                            (col / s) as f64 - 0.5 + ((col % s) as f64 + 0.5) / sf,
                            (row / s) as f64 - 0.5 + ((row % s) as f64 + 0.5) / sf,
                        ];
                        let g = renderer.to_grid(renderer.camera.undistort_px(q));
                        [g[0] as f32, g[1] as f32]
                    })
                })
                .collect();
        }
        renderer
    }

    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    pub fn settings(&self) -> &RenderSettings {
        &self.settings
    }

    /// Undistorted pixel coordinates to z-buffer grid coordinates.
    fn to_grid(&self, u: [f64; 2]) -> [f64; 2] {
        let s = self.settings.supersampling as f64;
        [
            (u[0] - self.origin[0] as f64 + 0.5) * s - 0.5,
            (u[1] - self.origin[1] as f64 + 0.5) * s - 0.5,
        ]
    }

    /// Grid coordinates to undistorted pixel coordinates.
    fn grid_to_pixel(&self, g: [f64; 2]) -> [f64; 2] {
        let s = self.settings.supersampling as f64;
        [
            (g[0] + 0.5) / s - 0.5 + self.origin[0] as f64,
            (g[1] + 0.5) / s - 0.5 + self.origin[1] as f64,
        ]
    }

    /// Renders the bodies lit from `sun` (unit vector towards the Sun, camera frame).
    pub fn render(&self, bodies: &[PlacedBody], sun: Vec3) -> Radiance {
        let scene = CameraScene::new(bodies);
        let cam = &self.camera;
        // Camera pass: key = 1/z (linear in screen space), front faces only.
        // (Collected in parallel; the order, which settles ties in the raster, stays the mesh's.)
        let mut screen = Vec::new();
        for (b, body) in bodies.iter().enumerate() {
            let verts = &scene.vertices[b];
            screen.par_extend(
                body.mesh
                    .triangles
                    .par_iter()
                    .enumerate()
                    .filter_map(|(k, t)| {
                        let [p0, p1, p2] = t.map(|i| verts[i as usize]);
                        if p0.z <= 1e-3 || p1.z <= 1e-3 || p2.z <= 1e-3 {
                            return None;
                        }
                        if p0.dot((p1 - p0).cross(p2 - p0)) >= 0.0 {
                            return None;
                        }
                        let project = |p: Vec3| {
                            self.to_grid([
                                cam.cx + cam.focal_px * p.x / p.z,
                                cam.cy + cam.focal_px * p.y / p.z,
                            ])
                        };
                        Some(ScreenTriangle {
                            p: [project(p0), project(p1), project(p2)],
                            key: [1.0 / p0.z, 1.0 / p1.z, 1.0 / p2.z],
                            id: scene.offsets[b] + k as u32,
                        })
                    }),
            );
        }
        let zbuf = rasterize(self.grid[0], self.grid[1], &screen, true);
        drop(screen);
        let shadow_maps: Vec<Option<ShadowMap>> = bodies
            .iter()
            .enumerate()
            .map(|(b, body)| {
                (self.settings.shadows && body.position.z > 0.0).then(|| {
                    // Texels about half a sub-sample at the body's distance, within limits.
                    let footprint =
                        body.position.norm() / (cam.focal_px * self.settings.supersampling as f64);
                    ShadowMap::new(bodies, &scene, b, sun, footprint)
                })
            })
            .collect();
        // Shading pass.
        let (gw, gh) = (zbuf.width, zbuf.height);
        // A sample's pixel ray has one component from its column and one from its row.
        let ray_x: Vec<f64> = (0..gw)
            .map(|col| (self.grid_to_pixel([col as f64, 0.0])[0] - cam.cx) / cam.focal_px)
            .collect();
        let mut shade = vec![0.0f32; gw * gh];
        // Square tiles rather than whole rows: neighbouring samples look up neighbouring shadow
        // map texels, which then stay in cache.
        shade
            .par_chunks_mut(SHADE_TILE * gw)
            .enumerate()
            .for_each(|(band, out)| {
                let rows = out.len() / gw;
                // Neighbouring samples mostly belong to the same triangle: its data is kept.
                let mut facet: Option<Facet> = None;
                for col0 in (0..gw).step_by(SHADE_TILE) {
                    for r in 0..rows {
                        let row = band * SHADE_TILE + r;
                        let ray_y =
                            (self.grid_to_pixel([0.0, row as f64])[1] - cam.cy) / cam.focal_px;
                        for col in col0..(col0 + SHADE_TILE).min(gw) {
                            let id = zbuf.id[row * gw + col];
                            if id == NO_HIT {
                                continue;
                            }
                            let facet = match facet.take() {
                                Some(f) if f.id == id => facet.insert(f),
                                _ => facet.insert(Facet::new(bodies, &scene, id)),
                            };
                            let ray = Vec3::new(ray_x[col], ray_y, 1.0);
                            out[r * gw + col] =
                                self.shade_sample(bodies, &shadow_maps, facet, ray, sun);
                        }
                    }
                }
            });
        // Pixel integration through the distortion.
        let s = self.settings.supersampling;
        let (w, h) = (cam.width, cam.height);
        let inv = 1.0 / (s * s) as f32;
        // Grid offset of output pixel (0, 0) when there is no distortion (the grid then starts
        // one pixel before the frame).
        let off = [
            (-self.origin[0]).max(0) as usize * s,
            (-self.origin[1]).max(0) as usize * s,
        ];
        let mut values = vec![0.0f32; w * h];
        let row_visible: Vec<Vec<f64>> = values
            .par_chunks_mut(w)
            .enumerate()
            .map(|(y, line)| {
                let mut visible = vec![0.0f64; bodies.len()];
                for (x, out) in line.iter_mut().enumerate() {
                    let mut sum = 0.0f32;
                    for sy in 0..s {
                        for sx in 0..s {
                            let (col, row) = (x * s + sx, y * s + sy);
                            let cell = if self.lookup.is_empty() {
                                // Without distortion the sub-samples are grid samples.
                                let cell = (row + off[1]) * gw + col + off[0];
                                sum += shade[cell];
                                cell
                            } else {
                                let g = self.lookup[row * w * s + col];
                                sum += bilinear(&shade, gw, gh, g);
                                let (nx, ny) = (g[0].round(), g[1].round());
                                if nx < 0.0 || ny < 0.0 || nx as usize >= gw || ny as usize >= gh {
                                    continue;
                                }
                                ny as usize * gw + nx as usize
                            };
                            let id = zbuf.id[cell];
                            if id != NO_HIT {
                                visible[scene.locate(id).0] += inv as f64;
                            }
                        }
                    }
                    *out = sum * inv;
                }
                visible
            })
            .collect();
        // Summed row by row in order, so the counts do not depend on the thread count.
        let mut visible_px = vec![0.0; bodies.len()];
        for visible in row_visible {
            for (acc, v) in visible_px.iter_mut().zip(visible) {
                *acc += v;
            }
        }
        Radiance {
            width: w,
            height: h,
            values,
            visible_px,
        }
    }

    /// The I/F of the sample of `facet` on `ray` (a pixel ray, z = 1).
    fn shade_sample(
        &self,
        bodies: &[PlacedBody],
        shadow_maps: &[Option<ShadowMap>],
        facet: &Facet,
        ray: Vec3,
        sun: Vec3,
    ) -> f32 {
        let Facet {
            corners: [a, bb, c],
            normal: ng,
            ..
        } = *facet;
        let denom = ng.dot(ray);
        if denom == 0.0 {
            return 0.0;
        }
        let hit = ray.scale(facet.normal_dot_a / denom);
        // Barycentric weights of the hit (areas of the sub-triangles against the normal).
        let area = facet.normal_square;
        let w0 = ng.dot((bb - hit).cross(c - hit)) / area;
        let w1 = ng.dot((c - hit).cross(a - hit)) / area;
        let w2 = 1.0 - w0 - w1;
        let [n0, n1, n2] = facet.vertex_normals;
        let n = n0.scale(w0) + n1.scale(w1) + n2.scale(w2);
        let Some(n) = n.normalized() else {
            return 0.0;
        };
        let Some(view) = (-hit).normalized() else {
            return 0.0;
        };
        let mu0 = n.dot(sun);
        let mu = n.dot(view).max(1e-3);
        if mu0 <= 0.0 {
            return 0.0;
        }
        let b = facet.body;
        let lit = match &shadow_maps[b] {
            Some(map) => map.lit_fraction(hit, facet.unit_normal.unwrap_or(n), sun),
            None => 1.0,
        };
        if lit <= 0.0 {
            return 0.0;
        }
        let phase = sun.dot(view).clamp(-1.0, 1.0).acos();
        (bodies[b].albedo * self.settings.reflectance.factor(mu0, mu, phase) * lit) as f32
    }
}

/// What shading needs of the triangle that owns a sample, worked out once for all its samples.
struct Facet {
    /// Global triangle id.
    id: u32,
    body: usize,
    /// Corners in the camera frame.
    corners: [Vec3; 3],
    /// The geometric normal `(b - a) x (c - a)` (twice the area long), its square length, its
    /// product with the first corner, and its direction (`None` for a degenerate triangle).
    normal: Vec3,
    normal_square: f64,
    normal_dot_a: f64,
    unit_normal: Option<Vec3>,
    /// The smooth-shading normals at the corners.
    vertex_normals: [Vec3; 3],
}

impl Facet {
    fn new(bodies: &[PlacedBody], scene: &CameraScene, id: u32) -> Self {
        let (body, tri) = scene.locate(id);
        let corners @ [a, b, c] = scene.corners(bodies, body, tri);
        let normal = (b - a).cross(c - a);
        let normals = &scene.normals[body];
        Self {
            id,
            body,
            corners,
            normal,
            normal_square: normal.dot(normal),
            normal_dot_a: normal.dot(a),
            unit_normal: normal.normalized(),
            vertex_normals: bodies[body].mesh.triangles[tri].map(|i| normals[i as usize]),
        }
    }
}

fn bilinear(values: &[f32], w: usize, h: usize, g: [f32; 2]) -> f32 {
    let (x0, y0) = (g[0].floor(), g[1].floor());
    let (fx, fy) = (g[0] - x0, g[1] - y0);
    let at = |x: f32, y: f32| {
        if x < 0.0 || y < 0.0 || x as usize >= w || y as usize >= h {
            0.0
        } else {
            values[y as usize * w + x as usize]
        }
    };
    if fx == 0.0 && fy == 0.0 {
        return at(x0, y0);
    }
    (1.0 - fy) * ((1.0 - fx) * at(x0, y0) + fx * at(x0 + 1.0, y0))
        + fy * ((1.0 - fx) * at(x0, y0 + 1.0) + fx * at(x0 + 1.0, y0 + 1.0))
}

/// An orthographic depth map along the sun direction, covering one receiving body.
struct ShadowMap {
    centre: Vec3,
    e1: Vec3,
    e2: Vec3,
    half: f64,
    texel: f64,
    raster: Raster,
}

impl ShadowMap {
    const MAX_SIDE: usize = 4096;

    fn new(
        bodies: &[PlacedBody],
        scene: &CameraScene,
        receiver: usize,
        sun: Vec3,
        footprint: f64,
    ) -> Self {
        let helper = if sun.x.abs() < 0.9 {
            Vec3::new(1.0, 0.0, 0.0)
        } else {
            Vec3::new(0.0, 1.0, 0.0)
        };
        let e1 = sun.cross(helper).normalized().unwrap_or(helper);
        let e2 = sun.cross(e1);
        let centre = bodies[receiver].position;
        let half = bodies[receiver].mesh.bounding_radius * 1.05;
        let side = ((2.0 * half / footprint.max(1e-6)).ceil() as usize).clamp(64, Self::MAX_SIDE);
        let texel = 2.0 * half / side as f64;
        let to_map = |p: Vec3| {
            let d = p - centre;
            [
                (d.dot(e1) + half) / texel - 0.5,
                (d.dot(e2) + half) / texel - 0.5,
            ]
        };
        let mut triangles = Vec::new();
        for (b, body) in bodies.iter().enumerate() {
            // Bodies whose bounding disc misses this map's cannot shadow the receiver.
            let d = body.position - centre;
            let lateral = (d - sun.scale(d.dot(sun))).norm();
            if lateral > half + body.mesh.bounding_radius {
                continue;
            }
            let verts = &scene.vertices[b];
            triangles.par_extend(body.mesh.triangles.par_iter().enumerate().filter_map(
                |(k, t)| {
                    let [p0, p1, p2] = t.map(|i| verts[i as usize]);
                    // Only the faces turned to the sun can be the first surface along a sun ray.
                    if sun.dot((p1 - p0).cross(p2 - p0)) <= 0.0 {
                        return None;
                    }
                    Some(ScreenTriangle {
                        p: [to_map(p0), to_map(p1), to_map(p2)],
                        key: [p0.dot(sun), p1.dot(sun), p2.dot(sun)].map(|k| k - centre.dot(sun)),
                        id: scene.offsets[b] + k as u32,
                    })
                },
            ));
        }
        let raster = rasterize(side, side, &triangles, false);
        Self {
            centre,
            e1,
            e2,
            half,
            texel,
            raster,
        }
    }

    /// The lit fraction (0 to 1) at `p` with geometric normal `n`.
    fn lit_fraction(&self, p: Vec3, n: Vec3, sun: Vec3) -> f64 {
        // Move off the surface by 1.5 texels along the normal, and allow a texel of depth slack,
        // so that a surface does not shadow itself through rasterisation round-off.
        let q = p + n.scale(1.5 * self.texel) - self.centre;
        let depth = q.dot(sun) + self.texel;
        let gx = (q.dot(self.e1) + self.half) / self.texel - 0.5;
        let gy = (q.dot(self.e2) + self.half) / self.texel - 0.5;
        let (x0, y0) = (gx.floor(), gy.floor());
        let (fx, fy) = (gx - x0, gy - y0);
        let width = self.raster.width;
        let side = width as f64;
        let lit = |occluder: f32| if occluder as f64 > depth { 0.0 } else { 1.0 };
        let [l00, l10, l01, l11] = if x0 >= 0.0 && y0 >= 0.0 && x0 + 1.0 < side && y0 + 1.0 < side {
            // The whole 2 x 2 block is on the map (the usual case): one index.
            let i = y0 as usize * width + x0 as usize;
            let key = &self.raster.key[i..i + width + 2];
            [key[0], key[1], key[width], key[width + 1]].map(lit)
        } else {
            // Off the map is lit.
            let lit_at = |x: f64, y: f64| -> f64 {
                if x < 0.0 || y < 0.0 || x >= side || y >= side {
                    return 1.0;
                }
                lit(self.raster.key[y as usize * width + x as usize])
            };
            [
                lit_at(x0, y0),
                lit_at(x0 + 1.0, y0),
                lit_at(x0, y0 + 1.0),
                lit_at(x0 + 1.0, y0 + 1.0),
            ]
        };
        (1.0 - fy) * ((1.0 - fx) * l00 + fx * l10) + fy * ((1.0 - fx) * l01 + fx * l11)
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

    /// The plain rasteriser the span walk must reproduce: every sample of the bounding box tested.
    fn draw_triangle_plainly(
        t: &ScreenTriangle,
        width: usize,
        row0: usize,
        rows: usize,
        key: &mut [f32],
        id: &mut [u32],
    ) {
        let [a, b, c] = t.p;
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if area == 0.0 || !area.is_finite() {
            return;
        }
        let xmin = a[0].min(b[0]).min(c[0]).ceil().max(0.0);
        let xmax = a[0].max(b[0]).max(c[0]).floor().min(width as f64 - 1.0);
        let ymin = a[1].min(b[1]).min(c[1]).ceil().max(row0 as f64);
        let ymax = a[1]
            .max(b[1])
            .max(c[1])
            .floor()
            .min((row0 + rows) as f64 - 1.0);
        if xmin > xmax || ymin > ymax {
            return;
        }
        let inv = 1.0 / area;
        let edge = |p: [f64; 2], q: [f64; 2], x: f64, y: f64| {
            (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0])
        };
        for y in ymin as usize..=ymax as usize {
            let yf = y as f64;
            let line = (y - row0) * width;
            for x in xmin as usize..=xmax as usize {
                let xf = x as f64;
                let w0 = edge(b, c, xf, yf) * inv;
                let w1 = edge(c, a, xf, yf) * inv;
                let w2 = edge(a, b, xf, yf) * inv;
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let value = (w0 * t.key[0] + w1 * t.key[1] + w2 * t.key[2]) as f32;
                let cell = line + x;
                if value > key[cell] {
                    key[cell] = value;
                    if let Some(owner) = id.get_mut(cell) {
                        *owner = t.id;
                    }
                }
            }
        }
    }

    /// Triangles of every awkward kind on a `w x h` raster: tiny, large, slivers, edges a hair off
    /// horizontal or vertical, vertices on sample centres, both windings, partly or far off the
    /// raster.
    fn awkward_triangles(rng: &mut ChaCha8Rng, n: usize, w: f64, h: f64) -> Vec<ScreenTriangle> {
        (0..n)
            .map(|k| {
                let centre = [rng.gen_range(-8.0..w + 8.0), rng.gen_range(-8.0..h + 8.0)];
                let size = [0.7, 2.5, 6.0, 40.0, 3000.0][k % 5];
                let mut p = [[0.0f64; 2]; 3];
                for v in &mut p {
                    *v = [
                        centre[0] + rng.gen_range(-size..size),
                        centre[1] + rng.gen_range(-size..size),
                    ];
                }
                match k % 7 {
                    // On sample centres, so edges pass exactly through samples.
                    0 => p.iter_mut().for_each(|v| *v = v.map(f64::round)),
                    // A hair off horizontal and off vertical.
                    1 => p[1][1] = p[0][1] + 1e-13,
                    2 => p[2][0] = p[0][0] - 1e-12,
                    // A sliver.
                    3 => p[2] = [p[0][0] + 1e-9, p[0][1] + 2e-9],
                    _ => {}
                }
                ScreenTriangle {
                    p,
                    key: [rng.r#gen(), rng.r#gen(), rng.r#gen()],
                    id: k as u32,
                }
            })
            .collect()
    }

    #[test]
    fn span_ends_are_found_from_any_guess() {
        let (lo, hi) = (3i64, 12i64);
        // Every threshold, including none and all covered, from every guess in and out of range.
        for threshold in lo - 2..=hi + 2 {
            for guess in [i64::MIN, lo - 5, hi + 5, i64::MAX]
                .into_iter()
                .chain(lo - 1..=hi + 1)
            {
                let rising = first_covered(lo, hi, guess, |x| x >= threshold);
                assert_eq!(rising, threshold.clamp(lo, hi + 1), "{threshold} {guess}");
                let falling = last_covered(lo, hi, guess, |x| x <= threshold);
                assert_eq!(falling, threshold.clamp(lo - 1, hi), "{threshold} {guess}");
            }
        }
    }

    #[test]
    fn the_span_walk_draws_exactly_what_the_plain_test_draws() {
        let (w, rows) = (61, 37);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let triangles = awkward_triangles(&mut rng, 20_000, w as f64, 2.0 * rows as f64);
        let mut drawn = 0usize;
        // Two bands: rows 0-36 and 37-73 of the same triangles.
        for row0 in [0, rows] {
            let mut key = vec![f32::NEG_INFINITY; w * rows];
            let mut id = vec![NO_HIT; w * rows];
            let mut plain_key = key.clone();
            let mut plain_id = id.clone();
            for t in &triangles {
                draw_triangle(t, w, row0, rows, &mut key, &mut id);
                draw_triangle_plainly(t, w, row0, rows, &mut plain_key, &mut plain_id);
                // Without ids as well (a shadow map).
                let (mut k1, mut k2) = (
                    vec![f32::NEG_INFINITY; w * rows],
                    vec![f32::NEG_INFINITY; w * rows],
                );
                draw_triangle(t, w, row0, rows, &mut k1, &mut []);
                draw_triangle_plainly(t, w, row0, rows, &mut k2, &mut []);
                assert_eq!(
                    k1.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    k2.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    "triangle {}",
                    t.id
                );
                drawn += k2.iter().filter(|v| v.is_finite()).count();
            }
            assert_eq!(
                key.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                plain_key.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
            );
            assert_eq!(id, plain_id);
        }
        // The triangles did cover samples, edges through sample centres among them.
        assert!(drawn > 100_000, "{drawn}");
    }
}
